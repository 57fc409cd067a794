#include "control/delay_line.h"

#include <algorithm>
#include <cmath>

namespace finlab {

void DelayLine::push(double t, double v)
{
    if (!points_.empty() && t <= points_.back().t) {
        points_.back().v = v;  // same instant: the newer value wins
        return;
    }
    points_.push_back({t, v});
}

void DelayLine::reset(double initial)
{
    initial_ = initial;
    points_.clear();
    read_past_start_ = false;
}

double DelayLine::delayedAt(double t)
{
    const double when = t - delay_s_;
    // Keep one point at or before `when` so the next query can still interpolate.
    while (points_.size() > 1 && points_[1].t <= when)
        points_.pop_front();
    // t - L computed from another t may fall a rounding error before a pushed time: within a
    // nanosecond-relative tolerance (or once read past the start) that point is the answer.
    const double eps = 1e-9 * std::max(1.0, std::abs(t));
    if (points_.empty() || (when < points_.front().t - eps && !read_past_start_))
        return initial_;  // before anything was pushed: the state the line started in
    if (when < points_.front().t)
        return points_.front().v;
    read_past_start_ = true;
    if (points_.size() == 1)
        return points_.front().v;
    const Point& a = points_[0];
    const Point& b = points_[1];
    return a.v + (b.v - a.v) * (when - a.t) / (b.t - a.t);
}

}  // namespace finlab
