// core/control's FOPDT reader (FopdtPlant, the tuners' plant), fed the same bytes as
// core/identification's readers.
#include <QString>
#include <cmath>
#include <cstdlib>

#include "control/fopdt_plant.h"

void fuzzControlFopdtReader(const QString& path)
{
    finlab::FopdtPlant m;
    QString error;
    if (finlab::FopdtPlant::readJson(path, &m, &error)) {
        if (!m.check().isEmpty() || !std::isfinite(m.K) || m.K == 0.0 || !(m.tau_s > 0) || !(m.L_s >= 0))
            std::abort();
    } else if (!error.contains(path)) {
        std::abort();
    }
}
