#include "experiments/adaptive_design.h"

#include <algorithm>
#include <cmath>

namespace finlab {

namespace {

bool same(const TailWaveform& x, const TailWaveform& y)
{
    return std::abs(x.a_deg - y.a_deg) < 1e-6 && std::abs(x.b_deg - y.b_deg) < 1e-6 && std::abs(x.f_hz - y.f_hz) < 1e-6;
}

bool contains(const std::vector<TailWaveform>& list, const TailWaveform& w)
{
    return std::any_of(list.begin(), list.end(), [&](const TailWaveform& x) { return same(x, w); });
}

bool tested(const std::vector<TestResult>& done, const TailWaveform& w)
{
    return std::any_of(done.begin(), done.end(), [&](const TestResult& r) { return same(r.waveform, w); });
}

const TestResult* bestOf(const std::vector<TestResult>& done, std::size_t n)
{
    const TestResult* best = nullptr;
    for (std::size_t i = 0; i < std::min(n, done.size()); ++i)
        if (!best || done[i].forward_N > best->forward_N)
            best = &done[i];
    return best;
}

}  // namespace

AdaptiveDesign::AdaptiveDesign(const SweepPlan& plan)
    : plan_(plan), as_(plan.a.values()), bs_(plan.b.values()), fs_(plan.f.values())
{
    const std::size_t stride
        = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(plan.adaptive.coarse_f_step_hz / plan.f.step)));
    const double b0 = offsetNearestZero();
    for (std::size_t i = 0; i < fs_.size(); i += stride) {
        const double a = largestAmplitude(b0, fs_[i], 1e9);
        if (a > 0.0)
            scan_.push_back({a, b0, fs_[i]});
    }
}

double AdaptiveDesign::offsetNearestZero() const
{
    double b0 = bs_.front();
    for (double b : bs_)
        if (std::abs(b) < std::abs(b0))
            b0 = b;
    return b0;
}

double AdaptiveDesign::largestAmplitude(double b, double f, double at_most) const
{
    double best = 0.0;
    for (double a : as_)
        if (a <= at_most + 1e-9 && plan_.limits.allows({a, b, f}))
            best = std::max(best, a);
    return best;
}

std::vector<TailWaveform> AdaptiveDesign::amplitudeSweep(const std::vector<TestResult>& done) const
{
    std::vector<TailWaveform> points;
    const TestResult* best = bestOf(done, scan_.size());
    if (!best)
        return points;
    const double b0 = offsetNearestZero();
    bool up = true;
    for (double f : fs_) {
        if (std::abs(f - best->waveform.f_hz) > plan_.adaptive.refine_half_width_hz + 1e-9)
            continue;
        std::vector<double> order = as_;
        if (!up)
            std::reverse(order.begin(), order.end());
        bool any = false;
        for (double a : order) {
            const TailWaveform w{a, b0, f};
            if (plan_.limits.allows(w) && !contains(scan_, w)) {
                points.push_back(w);
                any = true;
            }
        }
        if (any && plan_.ordering == SweepPlan::Ordering::Serpentine)
            up = !up;
    }
    return points;
}

std::vector<TailWaveform> AdaptiveDesign::offsetChecks(const std::vector<TestResult>& done) const
{
    std::vector<TailWaveform> points;
    const TestResult* best = bestOf(done, done.size());
    if (!best)
        return points;
    const double f = best->waveform.f_hz;
    const double b0 = offsetNearestZero();
    std::vector<double> offsets;  // every other grid offset, without b0
    const std::size_t b0_index = static_cast<std::size_t>(std::find(bs_.begin(), bs_.end(), b0) - bs_.begin());
    for (std::size_t i = 0; i < bs_.size(); ++i)
        if (i != b0_index && (i % 2) == (b0_index % 2))
            offsets.push_back(bs_[i]);

    if (const auto range = controllableAt(done, f)) {
        std::vector<double> usable;
        for (double a : as_)
            if (a >= range->a_min_deg - 1e-9 && a <= range->a_max_deg + 1e-9
                && std::all_of(offsets.begin(), offsets.end(), [&](double b) { return plan_.limits.allows({a, b, f}); }))
                usable.push_back(a);
        std::vector<double> chosen;
        if (!usable.empty()) {
            chosen = {usable.front(), usable[usable.size() / 2], usable.back()};
            chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
        }
        bool up = true;
        for (double a : chosen) {
            std::vector<double> order = offsets;
            if (!up)
                std::reverse(order.begin(), order.end());
            for (double b : order)
                points.push_back({a, b, f});
            up = !up;
        }
    }
    // The best point's neighbours in b, at the largest amplitude they allow up to the best's.
    for (int side : {-1, 1}) {
        const long j = static_cast<long>(b0_index) + side;
        if (j < 0 || j >= static_cast<long>(bs_.size()))
            continue;
        const double b = bs_[static_cast<std::size_t>(j)];
        const double a = largestAmplitude(b, f, best->waveform.a_deg);
        if (a > 0.0)
            points.push_back({a, b, f});
    }
    std::vector<TailWaveform> fresh;
    for (const TailWaveform& w : points)
        if (!tested(done, w) && !contains(fresh, w))
            fresh.push_back(w);
    return fresh;
}

std::size_t AdaptiveDesign::amplitudeSweepUpper() const
{
    const double window = 2.0 * plan_.adaptive.refine_half_width_hz;
    return (static_cast<std::size_t>(std::floor(window / plan_.f.step + 1e-9)) + 1) * as_.size();
}

std::size_t AdaptiveDesign::offsetChecksUpper() const { return 3 * (bs_.size() / 2) + 2; }

DesignOutlook AdaptiveDesign::outlook(const std::vector<TestResult>& done) const
{
    DesignOutlook o;
    const std::size_t n = done.size();
    if (n < scan_.size()) {
        o.known.assign(scan_.begin() + static_cast<std::ptrdiff_t>(n), scan_.end());
        o.unknown_upper = amplitudeSweepUpper() + offsetChecksUpper();
        return o;
    }
    const std::vector<TestResult> scan_results(done.begin(), done.begin() + static_cast<std::ptrdiff_t>(scan_.size()));
    const std::vector<TailWaveform> sweep = amplitudeSweep(scan_results);
    const std::size_t stage3_start = scan_.size() + sweep.size();
    if (n < stage3_start) {
        o.known.assign(sweep.begin() + static_cast<std::ptrdiff_t>(n - scan_.size()), sweep.end());
        o.unknown_upper = offsetChecksUpper();
        return o;
    }
    const std::vector<TestResult> before(done.begin(), done.begin() + static_cast<std::ptrdiff_t>(stage3_start));
    const std::vector<TailWaveform> checks = offsetChecks(before);
    if (n < stage3_start + checks.size())
        o.known.assign(checks.begin() + static_cast<std::ptrdiff_t>(n - stage3_start), checks.end());
    return o;
}

}  // namespace finlab
