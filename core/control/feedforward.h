#pragma once
// Feedforward: the tail amplitude expected to give a wanted mean forward force, from an inverse
// static model. The controllers take any implementation; StaticModelFeedforward inverts the
// least-squares static model that `finlab fit-static` writes
// ({"kind":"static","terms":[…],"coefficients":{"1":…,"a":…,"b":…,"a2":…},…}).
// When core/identification provides its own model type and inversion, this reader should give
// way to it; until then it reads the same file format.
#include <QMap>
#include <QString>
#include <QStringList>

#include "rig/rig_limits.h"

namespace finlab {

class Feedforward {
public:
    virtual ~Feedforward() = default;
    // Amplitude (deg) in [0, the rig's maximum at b, f] for the force; the bound when out of reach.
    virtual double amplitudeFor(double force_N, double b_deg, double f_hz) const = 0;
    // Largest force the model gives within the rig's limits at b, f.
    virtual double maxForce(double b_deg, double f_hz) const = 0;
    virtual QString description() const = 0;
};

// A linear-in-the-parameters model of the mean forward force: F = Σ c_i m_i(a, b), each m_i a
// product of powers of a and b ("1", "a", "b", "a2", "b3", "a*b", "a2*b", …). Derivative terms
// ("da", "ddb", …) are zero for a held command and drop out of the static inverse.
class StaticForceModel {
public:
    static bool readJson(const QString& path, StaticForceModel* out, QString* error);
    // From term names and coefficients; false with *error naming an unknown term.
    static bool fromTerms(const QMap<QString, double>& coefficients, StaticForceModel* out, QString* error);

    double force(double a_deg, double b_deg) const;
    QStringList terms() const;
    const QString& source() const { return source_; }

private:
    struct Monomial {
        QString name;
        double c = 0.0;
        int pa = 0, pb = 0;
    };
    std::vector<Monomial> terms_;
    QString source_;
};

class StaticModelFeedforward final : public Feedforward {
public:
    StaticModelFeedforward(StaticForceModel model, RigLimits limits) : model_(std::move(model)), limits_(limits) {}

    // The smallest amplitude in [0, a_max] whose modelled force is `force_N` (bisection on the
    // first sign change of a fine scan, so a model that is not monotone still inverts to the
    // first branch). False with *why when the force is above what the model reaches there.
    bool invert(double force_N, double b_deg, double f_hz, double* a_deg, QString* why) const;

    double amplitudeFor(double force_N, double b_deg, double f_hz) const override;
    double maxForce(double b_deg, double f_hz) const override;
    QString description() const override;
    const StaticForceModel& model() const { return model_; }

private:
    StaticForceModel model_;
    RigLimits limits_;
};

}  // namespace finlab
