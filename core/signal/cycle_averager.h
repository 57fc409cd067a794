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
#include <array>
#include <cstddef>
#include <vector>

namespace finlab {

template <std::size_t N>
class CycleMeans {
public:
    explicit CycleMeans(double cycles = 1.0, double fallback_window_s = 1.0)
        : cycles_(cycles), fallback_s_(fallback_window_s), ring_(64)
    {
    }

    // t: sample time; phase_cycles: the commanded oscillator's phase at t (non-decreasing).
    void add(double t, double phase, const std::array<double, N>& x);
    void reset()
    {
        head_ = size_ = 0;
        valid_ = false;
    }

    // True once the window holds `cycles` whole cycles (or the fallback time window when the
    // phase does not advance, i.e. the tail is not flapping).
    bool valid() const { return valid_; }
    double mean(std::size_t channel = 0) const { return mean_[channel]; }
    std::size_t windowSize() const { return size_; }

private:
    struct Point {
        double t, phase;
        std::array<double, N> x, integral;  // integral of x dt since the oldest point ever kept
    };
    // A ring buffer rather than std::deque: no per-block allocation and one mask per access.
    const Point& at(std::size_t i) const { return ring_[(head_ + i) & (ring_.size() - 1)]; }
    void grow();

    double cycles_;
    double fallback_s_;
    std::vector<Point> ring_;  // size is a power of two
    std::size_t head_ = 0, size_ = 0;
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
void CycleMeans<N>::grow()
{
    std::vector<Point> bigger(ring_.size() * 2);
    for (std::size_t i = 0; i < size_; ++i)
        bigger[i] = at(i);
    ring_.swap(bigger);
    head_ = 0;
}

template <std::size_t N>
void CycleMeans<N>::add(double t, double phase, const std::array<double, N>& x)
{
    // Runs for every sample of every stream: indices and the ring's base are kept in locals so
    // the compiler does not reload them through the vector after each store.
    if (size_ == 0) {
        ring_[head_] = Point{t, phase, x, {}};
        size_ = 1;
        valid_ = false;
        return;
    }
    std::size_t mask = ring_.size() - 1;
    if (t <= ring_[(head_ + size_ - 1) & mask].t)  // a repeated or out-of-order time carries no width: ignore it
        return;
    if (size_ == ring_.size()) {
        grow();
        mask = ring_.size() - 1;
    }
    Point* const ring = ring_.data();
    std::size_t head = head_;
    std::size_t size = size_;
    const Point& prev = ring[(head + size - 1) & mask];
    Point& newest = ring[(head + size) & mask];
    const double half_dt = 0.5 * (t - prev.t);
    for (std::size_t c = 0; c < N; ++c)
        newest.integral[c] = prev.integral[c] + (prev.x[c] + x[c]) * half_dt;
    newest.t = t;
    newest.phase = phase;
    newest.x = x;
    ++size;

    // Left edge: in phase when the tail flaps, in time otherwise. The front point is kept as long
    // as the second one is still inside the window, so the edge always lies in [front, second).
    const bool by_phase = phase > ring[head].phase;
    const double edge = by_phase ? phase - cycles_ : t - fallback_s_;
    if (by_phase) {
        while (size > 2 && ring[(head + 1) & mask].phase <= edge) {
            head = (head + 1) & mask;
            --size;
        }
    } else {
        while (size > 2 && ring[(head + 1) & mask].t <= edge) {
            head = (head + 1) & mask;
            --size;
        }
    }
    head_ = head;
    size_ = size;
    const Point& p0 = ring[head];
    const Point& p1 = ring[(head + 1) & mask];
    const double c0 = by_phase ? p0.phase : p0.t;
    const double c1 = by_phase ? p1.phase : p1.t;
    if (c0 > edge) {
        valid_ = false;
        return;
    }
    const double u = c1 > c0 ? (edge - c0) / (c1 - c0) : 0.0;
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
