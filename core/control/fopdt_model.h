#pragma once
// The plant as the tuners see it: a first-order-plus-dead-time model K e^{-L s} / (tau s + 1),
// read from the JSON `finlab fit-step` writes ({"kind":"fopdt","K":…,"tau_s":…,"L_s":…, …}).
// Units: K in N/deg (force per degree of amplitude), tau_s and L_s in seconds.
#include <QString>

namespace finlab {

struct FopdtModel {
    double K = 0.0;
    double tau_s = 0.0;
    double L_s = 0.0;
    double fit_percent = -1.0;  // as the fit reported it; -1 when absent

    // Empty when the model can be used for tuning, otherwise one sentence naming the field.
    QString check() const;

    // Reads a fit-step JSON file. Refuses (false, *error naming the file and field) a file whose
    // "kind" is not "fopdt" or whose K, tau_s, L_s are missing or not finite numbers.
    static bool readJson(const QString& path, FopdtModel* out, QString* error);
};

}  // namespace finlab
