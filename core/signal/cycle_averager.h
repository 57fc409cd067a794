#pragma once
// Means of N signals over the last whole flapping cycle(s), updated at every sample.
//
// The window is defined in phase, not in samples: it spans exactly `cycles` cycles of the
// commanded oscillator, so it stays one flapping cycle long when f changes, and a cycle that is
// not a whole number of sample periods (1.4 Hz at 100 Hz) is still averaged over exactly one
// period. Signals are integrated as piecewise linear (trapezoids) and the left edge of the window
// is interpolated, so the mean is exact for piecewise-linear signals, at constant cost per sample
// (each sample enters and leaves the window once). Channels sampled together share one window,
// so the pipeline's forward and lateral means cost one edge search, not two.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace finlab {

template <std::size_t N>
class CycleMeans {
public:
    explicit CycleMeans(double cycles = 1.0, double fallback_window_s = 1.0)
        : cycles_(cycles), fallback_s_(fallback_window_s), points_(256)
    {
    }

    // t: sample time; phase_cycles: the commanded oscillator's phase at t (non-decreasing).
    void add(double t, double phase, const std::array<double, N>& x);
    void reset()
    {
        head_ = end_ = 0;
        valid_ = false;
    }

    // True once the window holds `cycles` whole cycles (or the fallback time window when the
    // phase does not advance, i.e. the tail is not flapping).
    bool valid() const { return valid_; }
    double mean(std::size_t channel = 0) const { return mean_[channel]; }
    std::size_t windowSize() const { return end_ - head_; }

private:
    struct Point {
        double t, phase;
        double inv_phase_step;  // 1 / (next point's phase - phase); 0 if it does not advance, or no next yet
        std::array<double, N> x, integral;  // integral of x dt since the oldest point ever kept
    };
    void makeRoom();

    double cycles_;
    double fallback_s_;
    // The window is points_[head_, end_): a straight run, not a ring, so the hot path indexes
    // without wrapping. When the run reaches the end it is moved back to the front (makeRoom),
    // which costs one window's copy every (capacity - window) samples.
    std::vector<Point> points_;
    std::size_t capacity_ = 256;  // points_.size(), kept apart: the division by sizeof(Point) is not free
    std::size_t head_ = 0, end_ = 0;
    bool valid_ = false;
    std::array<double, N> mean_{};
};

// One signal.
class CycleAverager {
public:
    explicit CycleAverager(double cycles = 1.0, double fallback_window_s = 1.0) : means_(cycles, fallback_window_s) {}
    void add(double t_s, double phase_cycles, double x) { means_.add(t_s, phase_cycles, {x}); }
    void reset() { means_.reset(); }
    bool valid() const { return means_.valid(); }
    double mean() const { return means_.mean(0); }
    std::size_t windowSize() const { return means_.windowSize(); }

private:
    CycleMeans<1> means_;
};

template <std::size_t N>
void CycleMeans<N>::makeRoom()
{
    const std::size_t size = end_ - head_;
    // Keep at least as much room as the window holds, so the copy stays amortised O(1).
    if (2 * size > points_.size()) {
        points_.resize(points_.size() * 2);
        capacity_ = points_.size();
    }
    if (head_ > 0)  // (a window that fills the whole buffer is already at the front)
        std::copy(points_.begin() + static_cast<std::ptrdiff_t>(head_), points_.begin() + static_cast<std::ptrdiff_t>(end_),
                  points_.begin());
    head_ = 0;
    end_ = size;
}

template <std::size_t N>
inline void CycleMeans<N>::add(double t, double phase, const std::array<double, N>& x)
{
    // Runs for every sample of every stream: the window's bounds are kept in locals so the
    // compiler does not reload them after each store, and the only division on the way to the
    // mean is 1/width: the interpolation's 1/(phase step) is taken when the step's right point
    // arrives, about a cycle before the edge reaches it.
    if (end_ == head_) {
        head_ = 0;
        points_[0] = Point{t, phase, 0.0, x, {}};
        end_ = 1;
        valid_ = false;
        return;
    }
    if (t <= points_[end_ - 1].t)  // a repeated or out-of-order time carries no width: ignore it
        return;
    if (end_ == capacity_)
        makeRoom();
    Point* const pts = points_.data();
    std::size_t head = head_;
    const std::size_t end = end_ + 1;
    Point& prev = pts[end - 2];
    Point& newest = pts[end - 1];
    const double half_dt = 0.5 * (t - prev.t);
    for (std::size_t c = 0; c < N; ++c)
        newest.integral[c] = prev.integral[c] + (prev.x[c] + x[c]) * half_dt;
    newest.t = t;
    newest.phase = phase;
    newest.inv_phase_step = 0.0;
    newest.x = x;
    prev.inv_phase_step = phase > prev.phase ? 1.0 / (phase - prev.phase) : 0.0;
    end_ = end;

    // Left edge: in phase while the tail flaps (the phase advanced since the last sample), in
    // time otherwise: once the tail stops, the window becomes the last fallback_s of samples
    // rather than everything since one cycle before the stop. The front point is kept as long
    // as the second one is still inside the window, so the edge always lies in [front, second).
    const bool by_phase = phase > prev.phase;
    const double edge = by_phase ? phase - cycles_ : t - fallback_s_;
    const std::size_t last_front = end - 2;  // the window keeps at least two points
    if (by_phase) {
        while (head < last_front && pts[head + 1].phase <= edge)
            ++head;
    } else {
        while (head < last_front && pts[head + 1].t <= edge)
            ++head;
    }
    head_ = head;
    const Point& p0 = pts[head];
    const Point& p1 = pts[head + 1];
    double u;
    if (by_phase) {
        if (p0.phase > edge) {
            valid_ = false;
            return;
        }
        u = (edge - p0.phase) * p0.inv_phase_step;
    } else {
        if (p0.t > edge) {
            valid_ = false;
            return;
        }
        u = (edge - p0.t) / (p1.t - p0.t);  // the tail is still: off the fast path
    }
    const double dt_edge = u * (p1.t - p0.t);
    const double width = t - (p0.t + dt_edge);
    if (width <= 0.0) {
        valid_ = false;
        return;
    }
    const double inv_width = 1.0 / width;
    for (std::size_t c = 0; c < N; ++c) {
        const double x_edge = p0.x[c] + u * (p1.x[c] - p0.x[c]);
        const double integral_edge = p0.integral[c] + 0.5 * (p0.x[c] + x_edge) * dt_edge;
        mean_[c] = (newest.integral[c] - integral_edge) * inv_width;
    }
    valid_ = true;
}

}  // namespace finlab
