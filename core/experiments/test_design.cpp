#include "experiments/test_design.h"

#include "experiments/adaptive_design.h"

namespace finlab {

std::optional<TailWaveform> TestDesign::next(const std::vector<TestResult>& done) const
{
    const DesignOutlook o = outlook(done);
    if (o.known.empty())
        return std::nullopt;
    return o.known.front();
}

DesignOutlook GridDesign::outlook(const std::vector<TestResult>& done) const
{
    DesignOutlook o;
    if (done.size() < points_.size())
        o.known.assign(points_.begin() + static_cast<std::ptrdiff_t>(done.size()), points_.end());
    return o;
}

std::unique_ptr<TestDesign> makeDesign(const SweepPlan& plan)
{
    if (plan.strategy == SweepPlan::Strategy::Adaptive)
        return std::make_unique<AdaptiveDesign>(plan);
    return std::make_unique<GridDesign>(plan);
}

double estimatedTimeLeftS(const SweepPlan& plan, const DesignOutlook& outlook)
{
    double known = 0.0;
    for (const TailWaveform& w : outlook.known)
        known += plan.testDurationS(w);
    const double per_test = outlook.known.empty() ? 0.0 : known / static_cast<double>(outlook.known.size());
    return known + per_test * static_cast<double>(outlook.unknown_upper);
}

}  // namespace finlab
