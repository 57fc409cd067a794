#pragma once
// Mean of a signal over the last whole flapping cycle(s), updated at every sample.
//
// The window is defined in phase, not in samples: it spans exactly `cycles` cycles of the
// commanded oscillator, so it stays one flapping cycle long when f changes, and a cycle that is
// not a whole number of sample periods (1.4 Hz at 100 Hz) is still averaged over exactly one
// period. The signal is integrated as piecewise linear (trapezoids) and the left edge of the
// window is interpolated, so the mean is exact for piecewise-linear signals and constant cost
// per sample (each sample enters and leaves the window once).
#include <cstddef>
#include <deque>

namespace finlab {

class CycleAverager {
public:
    explicit CycleAverager(double cycles = 1.0, double fallback_window_s = 1.0);

    // t: sample time; phase_cycles: the commanded oscillator's phase at t (non-decreasing).
    void add(double t_s, double phase_cycles, double x);
    void reset();

    // True once the window holds `cycles` whole cycles (or the fallback window when the phase
    // does not advance, i.e. the tail is not flapping).
    bool valid() const { return valid_; }
    double mean() const { return mean_; }
    std::size_t windowSize() const { return points_.size(); }

private:
    struct Point {
        double t, phase, x, integral;  // integral of x dt from the first point ever kept
    };
    double cycles_;
    double fallback_s_;
    std::deque<Point> points_;
    bool valid_ = false;
    double mean_ = 0.0;
};

}  // namespace finlab
