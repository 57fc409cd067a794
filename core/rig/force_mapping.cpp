#include "rig/force_mapping.h"

namespace finlab {

QString ForceMapping::sourceName(Source s) { return s == Source::Torque ? QStringLiteral("torque") : QStringLiteral("force"); }

bool ForceMapping::parseSource(const QString& name, Source* out)
{
    if (name == QLatin1String("torque")) *out = Source::Torque;
    else if (name == QLatin1String("force")) *out = Source::Force;
    else return false;
    return true;
}

void TareEstimator::add(const Wrench& w)
{
    for (int i = 0; i < 6; ++i)
        stats_[i].add(w[i]);
}

TareOffsets TareEstimator::result() const
{
    TareOffsets t;
    if (count() == 0)
        return t;
    for (int i = 0; i < 6; ++i)
        t.offset[i] = stats_[i].mean();
    t.valid = true;
    return t;
}

}  // namespace finlab
