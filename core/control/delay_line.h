#pragma once
// A transport delay: values pushed with their times, read back at any earlier time by linear
// interpolation, so a dead time that is not a whole number of steps is still exact to first order.
#include <deque>

namespace finlab {

class DelayLine {
public:
    explicit DelayLine(double delay_s = 0.0, double initial = 0.0) : delay_s_(delay_s), initial_(initial) {}

    double delay() const { return delay_s_; }
    // Times must not decrease.
    void push(double t_s, double value);
    // The value pushed at t_s - delay (the initial value before the first push).
    double delayedAt(double t_s);
    void reset(double initial);

private:
    struct Point {
        double t, v;
    };
    double delay_s_;
    double initial_;
    std::deque<Point> points_;
    bool read_past_start_ = false;
};

}  // namespace finlab
