#pragma once
// The adaptive sweep: a coarse grid, then refinement where the coarse grid points.
//
//   1. Frequency scan: b = 0 (the grid offset closest to it), the largest allowed grid amplitude,
//      every k-th grid frequency (k = coarse_f_step / f step). Thrust is largest at the largest
//      stroke, so the scan finds the resonance band at one test per frequency.
//   2. Amplitude sweep: every grid amplitude at b = 0 for the grid frequencies within
//      refine_half_width of the scan's best frequency. This gives the best regime and, at each of
//      those frequencies, the amplitude range of the controllable subspace.
//   3. Offset checks at the best frequency: offsets -20, -10, 10, 20 (every other grid step) at
//      the lowest, middle and highest amplitude of the controllable range that allow them (does
//      the side force follow b?), and the best point's neighbours in b (is b = 0 the best?).
//
// Every test is a point of the plan's grid, so the results read exactly like a grid sweep's.
// On the simulated rig this takes about 120 tests instead of the paper grid's 2174.
#include "experiments/test_design.h"

namespace finlab {

class AdaptiveDesign final : public TestDesign {
public:
    explicit AdaptiveDesign(const SweepPlan& plan);
    DesignOutlook outlook(const std::vector<TestResult>& done) const override;

    std::vector<TailWaveform> frequencyScan() const { return scan_; }
    std::vector<TailWaveform> amplitudeSweep(const std::vector<TestResult>& done) const;
    std::vector<TailWaveform> offsetChecks(const std::vector<TestResult>& done) const;

private:
    double offsetNearestZero() const;
    double largestAmplitude(double b, double f, double at_most) const;
    std::size_t amplitudeSweepUpper() const;
    std::size_t offsetChecksUpper() const;

    SweepPlan plan_;
    std::vector<double> as_, bs_, fs_;
    std::vector<TailWaveform> scan_;
};

}  // namespace finlab
