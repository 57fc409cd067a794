#include "signal/cycle_averager.h"

namespace finlab {

CycleAverager::CycleAverager(double cycles, double fallback_window_s)
    : cycles_(cycles), fallback_s_(fallback_window_s)
{
}

void CycleAverager::reset()
{
    points_.clear();
    valid_ = false;
    mean_ = 0.0;
}

void CycleAverager::add(double t, double phase, double x)
{
    double integral = 0.0;
    if (!points_.empty()) {
        const Point& last = points_.back();
        if (t <= last.t)  // a repeated or out-of-order time carries no width: ignore it
            return;
        integral = last.integral + 0.5 * (last.x + x) * (t - last.t);
    }
    points_.push_back({t, phase, x, integral});

    // Left edge: in phase when the tail flaps, in time otherwise. The front point is kept as long
    // as the second one is still inside the window, so the edge always lies in [front, second).
    const bool by_phase = phase > points_.front().phase || (points_.size() > 1 && phase > points_[1].phase);
    auto coord = [by_phase](const Point& p) { return by_phase ? p.phase : p.t; };
    const double edge = by_phase ? phase - cycles_ : t - fallback_s_;

    // Drop points whose successor is still at or left of the edge (never the newest point).
    while (points_.size() > 2 && coord(points_[1]) <= edge)
        points_.pop_front();

    const Point& p0 = points_.front();
    if (points_.size() < 2 || coord(p0) > edge) {
        valid_ = false;
        return;
    }
    const Point& p1 = points_[1];
    const double span = coord(p1) - coord(p0);
    const double u = span > 0.0 ? (edge - coord(p0)) / span : 0.0;
    const double t_edge = p0.t + u * (p1.t - p0.t);
    const double x_edge = p0.x + u * (p1.x - p0.x);
    const double integral_edge = p0.integral + 0.5 * (p0.x + x_edge) * (t_edge - p0.t);
    const double width = t - t_edge;
    if (width <= 0.0) {
        valid_ = false;
        return;
    }
    mean_ = (integral - integral_edge) / width;
    valid_ = true;
}

}  // namespace finlab
