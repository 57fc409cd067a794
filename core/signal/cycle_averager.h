#pragma once
// Means of N signals (N = 1 or 2) over the last whole flapping cycle(s), updated at every sample.
//
// The window is defined in phase, not in samples: it spans exactly `cycles` cycles of the
// commanded oscillator, so it stays one flapping cycle long when f changes, and a cycle that is
// not a whole number of sample periods (1.4 Hz at 100 Hz) is still averaged over exactly one
// period. Signals are integrated as piecewise linear (trapezoids) and the left edge of the window
// is interpolated, so the mean is exact for piecewise-linear signals, at constant cost per sample
// (each sample enters and leaves the window once). Channels sampled together share one window,
// so the pipeline's forward and lateral means cost one edge search, not two. `cycles` must be
// positive: with cycles <= 0, or a phase that is not finite, the window is the time window.
//
// The window is kept in a buffer of max_points points, mapped once and backed only as far as
// windows reach: a window of more than max_points - 1 points (with the default, a cycle of more
// than about 10.9 min at 100 Hz) never holds a whole cycle, and its means stay NaN. Close to
// that length the window is moved back at almost every sample.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "signal/mapped_array.h"

namespace finlab {

// The N channels of one sample as one value. Two channels are a pair in one SSE2 (or NEON)
// register through the GCC/Clang vector extension, so both means cost the instructions of one;
// element-wise arithmetic is IEEE per lane, the same results as channel by channel.
template <std::size_t N>
struct CycleLanes;
template <>
struct CycleLanes<1> {
    using type = double;
    static double get(double v, std::size_t) { return v; }
};
template <>
struct CycleLanes<2> {
    typedef double type __attribute__((vector_size(16)));
    static double get(type v, std::size_t c) { return v[c]; }
};

template <std::size_t N>
class CycleMeans {
    static_assert(N == 1 || N == 2, "CycleLanes holds one channel or a pair");

public:
    using Lanes = typename CycleLanes<N>::type;

    // For a pair of channels (64-byte points) 4 MB of address space, of which a window of one
    // 1.4 Hz cycle at 100 Hz uses 64 kB; for one channel (48-byte points) 3 MB and 48 kB.
    static constexpr std::size_t kDefaultMaxPoints = (std::size_t{1} << 16) - 1;

    explicit CycleMeans(double cycles = 1.0, double fallback_window_s = 1.0, std::size_t max_points = kDefaultMaxPoints)
        : cycles_(cycles), fallback_s_(fallback_window_s), points_(1 + std::max<std::size_t>(max_points, 4))
    {
        points_[0].t = kNaN;  // the sentinel before the window: no time is after it
        reset();
    }
    // The window is held by pointers into points_: a copy points into its own buffer.
    CycleMeans(const CycleMeans& other) : points_(other.capacity())
    {
        points_[0].t = kNaN;
        *this = other;
    }
    CycleMeans& operator=(const CycleMeans& other)
    {
        if (this != &other) {
            if (capacity() != other.capacity()) {
                MappedArray<Point> points(other.capacity());  // may throw: nothing is changed yet
                points[0].t = kNaN;
                points_ = std::move(points);
            }
            cycles_ = other.cycles_;
            fallback_s_ = other.fallback_s_;
            const Point* const base = other.points_.get();
            std::copy(other.head_, other.end_, points_.get() + (other.head_ - base));
            head_ = points_.get() + (other.head_ - base);
            end_ = points_.get() + (other.end_ - base);
            room_end_ = points_.get() + (other.room_end_ - base);
            valid_ = other.valid_;
            mean_ = other.mean_;
        }
        return *this;
    }

    // t: sample time; phase: the commanded oscillator's phase at t (non-decreasing). Always
    // inlined, with everything it calls, into the caller's per-sample loop, at -O2 too (the
    // compiler could otherwise call insert() there): that loop keeps the averager's values in
    // registers, and the acquisition loop's AVX2 copy (rig/per_sample_loop.h) holds the
    // averager's code only so.
    [[gnu::always_inline]] void add(double t, double phase, Lanes x)
    {
        insert(t, phase, x);
        // Room for the next sample is made after this one, when no value of the hot path is
        // still needed.
        if (end_ == room_end_) [[unlikely]]
            makeRoom();
    }
    void reset()
    {
        head_ = end_ = points_.get() + 1;
        room_end_ = head_ + std::min<std::size_t>(kRun, capacity() - 1);
        invalidate();
    }

    // True once the window holds `cycles` whole cycles (or the fallback time window when the
    // phase does not advance, i.e. the tail is not flapping).
    bool valid() const { return valid_; }
    double mean(std::size_t channel = 0) const { return CycleLanes<N>::get(mean_, channel); }
    // The means, NaN while not valid().
    Lanes means() const { return mean_; }
    std::size_t windowSize() const { return static_cast<std::size_t>(end_ - head_); }

private:
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    // One sample and the segment to the next one. t and phase are not neighbours: stored as one
    // 16-byte pair, the next sample's 8-byte loads of them would have to wait for the store to
    // retire instead of being forwarded from it, which measurably slowed the loop. The
    // segment's two fields are set when the next point arrives (closeSegment).
    struct alignas(2 * sizeof(double)) Point {
        double t;
        double s_per_cycle;  // the segment's t step / phase step; 0 if the phase stays
        double phase;
        double inv_step;  // 1 / the segment's phase step; 0 if the phase stays
        // Twice the integral of x dt since the window's first point, or its front point when it
        // was last moved (makeRoom): the trapezoids' halves are taken once, with 1/width.
        Lanes x, integral;
    };
    static void closeSegment(Point* p, double dt, double inv_step)
    {
        p->inv_step = inv_step;
        p->s_per_cycle = dt * inv_step;
    }
    // Inline and without a call (no allocation, no memmove): the caller's per-sample loop
    // inlines add(), and any call in it, however rare, makes the compiler keep the loop's
    // floating-point values in memory on every sample (no xmm register survives a call in the
    // x86-64 System V convention). That cost about 8 % of the pipeline's time per sample.
    [[gnu::always_inline]] void makeRoom();
    [[gnu::always_inline]] void insert(double t, double phase, Lanes x);  // there is room for one more point
    void invalidate()
    {
        valid_ = false;
        mean_ = Lanes{} + kNaN;
    }
    void restartAt(double t, double phase, Lanes x)
    {
        head_ = points_.get() + 1;
        *head_ = Point{t, 0.0, phase, 0.0, x, Lanes{}};
        end_ = head_ + 1;
        invalidate();
    }
    [[gnu::always_inline]] void addStill(double t, const Point* prev, const Point* newest);

    double cycles_;
    double fallback_s_;
    // The window is [head_, end_): a straight run in points_, not a ring, so the hot path
    // indexes without wrapping. points_[0] is a sentinel whose time is NaN, so the first sample
    // needs no test of its own. When the run reaches room_end_ it is moved back to the front
    // (makeRoom) and given room for as many points again as it holds (at least kRun), as far as
    // the buffer allows: one window's copy every window (or kRun) samples, and a small window
    // moves within the first kRun points (64 kB for a pair). A shorter run (255) measured 4 %
    // slower for the copies it makes.
    static constexpr std::size_t kRun = 1023;
    std::size_t capacity() const { return points_.size(); }  // points, the sentinel included
    MappedArray<Point> points_;
    Point* head_ = nullptr;
    Point* end_ = nullptr;
    Point* room_end_ = nullptr;
    bool valid_ = false;
    Lanes mean_{};
};

// One signal.
class CycleAverager {
public:
    explicit CycleAverager(double cycles = 1.0, double fallback_window_s = 1.0,
                           std::size_t max_points = CycleMeans<1>::kDefaultMaxPoints)
        : means_(cycles, fallback_window_s, max_points)
    {
    }
    void add(double t_s, double phase_cycles, double x) { means_.add(t_s, phase_cycles, x); }
    void reset() { means_.reset(); }
    bool valid() const { return means_.valid(); }
    double mean() const { return means_.mean(0); }
    std::size_t windowSize() const { return means_.windowSize(); }

private:
    CycleMeans<1> means_;
};

template <std::size_t N>
inline void CycleMeans<N>::makeRoom()
{
    Point* const front = points_.get() + 1;
    std::size_t size = windowSize();
    if (size + 1 == capacity()) {
        // The window fills the buffer and still holds no whole cycle's edge it could let go:
        // keep its newer half. The next edge is then before the window (NaN, as the class
        // comment says) until the cycles are short enough again.
        head_ = end_ - size / 2;
        size /= 2;
    }
    // A moved window's integrals are taken from its front point (each mean is a difference of
    // two of them), so they stay as small as a window and its run: summed since the first
    // sample, they would grow with the session and round at its size (2e-12 in a mean after
    // 1e6 s). By hand: std::copy of trivially copyable points is a call to memmove (see above).
    // Forward: front is before head_, so no point is overwritten before it is copied.
    if (head_ != front) {
        const Lanes base = head_->integral;
        Point* to = front;
        for (const Point* from = head_; from != end_; ++from, ++to) {
            *to = *from;
            to->integral -= base;
        }
    }
    head_ = front;
    end_ = front + size;
    // As much room again as the window holds keeps the copies amortised O(1), for windows up to
    // half the buffer; a longer one gets what is left.
    room_end_ = front + std::min(std::max(kRun, 2 * size), capacity() - 1);
}

template <std::size_t N>
inline void CycleMeans<N>::insert(double t, double phase, Lanes x)
{
    // Runs for every sample of every stream. The chain from the window's front point to the
    // mean (the edge's time, the width, 1/width) is kept short: shortened by two operations it
    // measured about 2 % faster, with three instructions more. Each segment's time per cycle is
    // taken when its right-hand point arrives, so the edge's time offset is one product. The
    // width is (t - front) - offset and the window's integral (newest - front) - the front's
    // part: differences of close numbers first, so the width does not lose digits as times grow
    // (at t = 1e6 s a constant's mean is off by 1e-13, not by 5e-11).
    Point* const newest = end_;
    Point* const prev = newest - 1;
    if (!(t > prev->t)) [[unlikely]] {
        // Here when the window is empty (prev is the sentinel) or the time is not after the
        // last one. The first time worth keeping starts the window; a repeated, out-of-order
        // or NaN time carries no width: ignore it.
        if (end_ == head_ && t == t)
            restartAt(t, phase, x);
        return;
    }
    end_ = newest + 1;
    const double dt = t - prev->t;
    newest->t = t;
    newest->phase = phase;
    newest->x = x;
    newest->integral = prev->integral + (prev->x + x) * dt;

    // Left edge: in phase while the tail flaps (the phase advanced since the last sample), in
    // time otherwise: once the tail stops, the window becomes the last fallback_s of samples
    // rather than everything since one cycle before the stop. The front point is kept as long
    // as the second one is still inside the window, so the edge always lies in [front, second).
    const double step = phase - prev->phase;
    const double edge = phase - cycles_;
    if (!(step > 0.0)) [[unlikely]] {
        closeSegment(prev, dt, 0.0);  // no phase step: a still segment
        addStill(t, prev, newest);
        return;
    }
    // Usually the edge has moved on by one point: it lies in [front + 1, front + 2), below the
    // phase. That is tested on the phases' bits as integers: for doubles that are neither
    // negative nor NaN, the order of the bits is the order of the numbers, and a negative or NaN
    // phase or edge fails the test and goes to the search, so the test passes only where the
    // search would stop at front + 1 (the same window to the bit). Floating-point comparisons
    // there measured 4-8 % of the sample's time more (docs/BENCHMARKS.md, tenth round).
    // In order: edge in [+0, +inf] (not -0, not NaN); signed, phase > edge; unsigned, front + 1
    // in [+0, edge]; signed, front + 2 above edge (or a NaN with its sign bit clear, where the
    // search stops too). front + 2 is read only when front + 1 is not the newest point: the
    // newest's phase is this sample's, and with the first test it cannot pass both the second
    // and the third.
    using Bits = std::uint64_t;
    using SignedBits = std::int64_t;
    constexpr Bits kInfinityBits = 0x7ff0000000000000;
    const Bits edge_bits = std::bit_cast<Bits>(edge);
    Point* h = head_ + 1;
    const bool moved_one_point = edge_bits <= kInfinityBits &&
                                 std::bit_cast<SignedBits>(phase) > static_cast<SignedBits>(edge_bits) &&
                                 std::bit_cast<Bits>(h->phase) <= edge_bits &&
                                 std::bit_cast<SignedBits>(h[1].phase) > static_cast<SignedBits>(edge_bits);
    if (!moved_one_point) [[unlikely]] {
        if (!(edge < phase)) {
            closeSegment(prev, dt, 1.0 / step);
            addStill(t, prev, newest);
            return;
        }
        // newest->phase > edge, so the search stops at prev at the latest.
        h = head_;
        while (h[1].phase <= edge)
            ++h;
        if (h->phase > edge) [[unlikely]] {  // less than a whole window yet
            head_ = h;
            closeSegment(prev, dt, 1.0 / step);
            invalidate();
            return;
        }
    }
    head_ = h;
    // The edge in its segment: phase offset, time offset. In the newest segment (a window
    // shorter than a sample interval) the segment's fields are not set yet, and its time per
    // cycle is divided here (a third division, for such windows only).
    const double edge_phase = edge - h->phase;
    const double dt_edge = edge_phase * (h == prev ? dt / step : h->s_per_cycle);
    const double width = (t - h->t) - dt_edge;
    if (!(width > 0.0)) [[unlikely]] {
        closeSegment(prev, dt, 1.0 / step);
        invalidate();
        return;
    }
    // Two divisions, not one of a pair: packing and unpacking the pair lengthened the chain.
    // 0.5 / width: the integrals are doubled (scaling by 2 and by 0.5 is exact).
    const double inv_step = 1.0 / step;
    const double half_inv_width = 0.5 / width;
    closeSegment(prev, dt, inv_step);
    const double u = edge_phase * (h == prev ? inv_step : h->inv_step);
    // Twice the integral from the front point to the edge, x linear in between.
    const Lanes front_part = (h->x + h->x + u * (h[1].x - h->x)) * dt_edge;
    mean_ = ((newest->integral - h->integral) - front_part) * half_inv_width;
    valid_ = true;
}

template <std::size_t N>
inline void CycleMeans<N>::addStill(double t, const Point* prev, const Point* newest)
{
    const double edge = t - fallback_s_;
    Point* h = head_;
    while (h < prev && h[1].t <= edge)
        ++h;
    head_ = h;
    if (h->t > edge) {
        invalidate();
        return;
    }
    const double dt_edge = edge - h->t;
    const double width = (t - h->t) - dt_edge;
    if (!(width > 0.0)) {
        invalidate();
        return;
    }
    const double u = dt_edge / (h[1].t - h->t);
    const Lanes front_part = (h->x + h->x + u * (h[1].x - h->x)) * dt_edge;
    mean_ = ((newest->integral - h->integral) - front_part) * (0.5 / width);
    valid_ = true;
}

}  // namespace finlab
