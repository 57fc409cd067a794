// core/control's FOPDT reader, in its own translation unit: its FopdtModel shares the name of
// core/identification's.
#include <QString>
#include <cmath>
#include <cstdlib>

#include "control/fopdt_model.h"

void fuzzControlFopdtReader(const QString& path)
{
    finlab::FopdtModel m;
    QString error;
    if (finlab::FopdtModel::readJson(path, &m, &error)) {
        if (!m.check().isEmpty() || !std::isfinite(m.K) || m.K == 0.0 || !(m.tau_s > 0) || !(m.L_s >= 0))
            std::abort();
    } else if (!error.contains(path)) {
        std::abort();
    }
}
