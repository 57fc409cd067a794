#include "control/thrust_estimator.h"

#include <limits>

namespace finlab {

bool parseThrustEstimate(const QString& name, ThrustEstimate* out)
{
    if (name == QLatin1String("cycle")) *out = ThrustEstimate::FullCycle;
    else if (name == QLatin1String("half-cycle")) *out = ThrustEstimate::HalfCycle;
    else return false;
    return true;
}

QString thrustEstimateName(ThrustEstimate e)
{
    return e == ThrustEstimate::FullCycle ? QStringLiteral("cycle") : QStringLiteral("half-cycle");
}

ThrustEstimator::ThrustEstimator(ThrustEstimate kind) : kind_(kind), half_(0.5, 0.5) {}

double ThrustEstimator::add(const ProcessedSample& s)
{
    if (kind_ == ThrustEstimate::FullCycle)
        return s.forward_cycle_N;
    half_.add(s.raw.t_s, s.raw.phase_cycles, s.forward_N);
    return half_.valid() ? half_.mean() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace finlab
