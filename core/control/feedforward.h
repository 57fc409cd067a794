#pragma once
// Feedforward: the tail amplitude expected to give a wanted mean forward force, from an inverse
// static model. The controllers take any implementation; StaticModelFeedforward uses
// core/identification's static model (the JSON `finlab fit` writes) and its inverse, so the
// feedforward inverts exactly the model the identification reports.
#include <QString>
#include <memory>

#include "identification/static_inverse.h"
#include "identification/static_model.h"
#include "rig/rig_limits.h"

namespace finlab {

class Feedforward {
public:
    virtual ~Feedforward() = default;
    // Amplitude (deg) within the allowed range at b, f for the force; the nearer end of that
    // range when the force is out of reach.
    virtual double amplitudeFor(double force_N, double b_deg, double f_hz) const = 0;
    // Largest force the model gives within the rig's limits at b, f.
    virtual double maxForce(double b_deg, double f_hz) const = 0;
    virtual QString description() const = 0;
};

class StaticModelFeedforward final : public Feedforward {
public:
    // The inverse stays inside the amplitudes the model was fitted on (beyond them a polynomial
    // basket extrapolates) and inside the rig's limits.
    StaticModelFeedforward(StaticModel model, RigLimits limits, QString source = {});
    // Reads `finlab fit` output ("kind": "static", or "static_comparison" for its recommended
    // basket); false with *error naming the file and field.
    static std::shared_ptr<StaticModelFeedforward> load(const QString& path, RigLimits limits, QString* error);

    // False with *why when the force is out of reach (or b, f outside the limits).
    bool invert(double force_N, double b_deg, double f_hz, double* a_deg, QString* why) const;

    double amplitudeFor(double force_N, double b_deg, double f_hz) const override;
    double maxForce(double b_deg, double f_hz) const override;
    QString description() const override;
    const StaticModel& model() const { return inverse_.model(); }

private:
    StaticModelInverse inverse_;
    QString source_;
};

}  // namespace finlab
