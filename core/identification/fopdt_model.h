#pragma once
// First order plus dead time, K e^(-L s) / (tau s + 1), as a plain value: what `finlab fit-step`
// writes ("kind": "fopdt") and what a tuner reads back.
#include <QJsonObject>
#include <QString>
#include <vector>

namespace finlab {

struct FopdtModel {
    double K = 0.0;      // output units per input unit
    double tau_s = 0.0;  // time constant
    double L_s = 0.0;    // dead time
    // Standard errors from the fit's Jacobian, s^2 (J^T J)^-1; NaN when unknown.
    double K_se = 0.0, tau_se = 0.0, L_se = 0.0;
    double fit_percent = 0.0;  // 100 (1 - |y - y_model| / |y - mean y|)
    QString input, output;     // the CSV columns it was fitted on

    QJsonObject toJson() const;
    // Refuses an object whose "kind" is not "fopdt", or without finite K, tau_s > 0, L_s >= 0.
    static bool fromJson(const QJsonObject& o, FopdtModel* out, QString* error);
    static bool load(const QString& path, FopdtModel* out, QString* error);
};

// The unit-gain response z(t) of e^(-L s) / (tau s + 1) to u - u[0], at the times t, starting
// at rest (u held at u[0] before t[0]). The input is taken as linear between its samples, the
// delayed input t -> u(t - L) is split at its own breakpoints t_j + L, and each piece is
// integrated exactly: no rounding of L to the sample time, and t may be uneven.
std::vector<double> fopdtUnitResponse(const std::vector<double>& t, const std::vector<double>& u, double tau_s,
                                      double L_s);

}  // namespace finlab
