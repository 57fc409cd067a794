#include "rig/force_mapping.h"

namespace finlab {

double ForceMapping::forward(const Wrench& w) const
{
    return source == Source::Torque ? -w[My] / bar_length_m : w[Fx];
}

double ForceMapping::lateral(const Wrench& w) const
{
    return source == Source::Torque ? w[Mx] / bar_length_m : w[Fy];
}

QString ForceMapping::sourceName(Source s) { return s == Source::Torque ? QStringLiteral("torque") : QStringLiteral("force"); }

bool ForceMapping::parseSource(const QString& name, Source* out)
{
    if (name == QLatin1String("torque")) *out = Source::Torque;
    else if (name == QLatin1String("force")) *out = Source::Force;
    else return false;
    return true;
}

Wrench TareOffsets::apply(const Wrench& w) const
{
    Wrench out = w;
    if (valid)
        for (int i = 0; i < 6; ++i)
            out[i] -= offset[i];
    return out;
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
