#include "control/delay_line.h"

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
    if (points_.empty() || when < points_.front().t)
        // Before the first push: the state the line started in. Once read past it, a query a
        // rounding error before the kept point (t - L computed from another t) gets that point.
        return read_past_start_ && !points_.empty() ? points_.front().v : initial_;
    read_past_start_ = true;
    if (points_.size() == 1)
        return points_.front().v;
    const Point& a = points_[0];
    const Point& b = points_[1];
    return a.v + (b.v - a.v) * (when - a.t) / (b.t - a.t);
}

}  // namespace finlab
