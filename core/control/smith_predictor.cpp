#include "control/smith_predictor.h"

#include <cmath>

namespace finlab {

void SmithPredictor::start(double t, double u)
{
    // At rest with u held: the model output sits at K u, before and after the delay alike.
    u_ = u;
    x_ = m_.K * u;
    t_ = t;
    delay_.reset(x_);
    delay_.push(t, x_);
    started_ = true;
}

double SmithPredictor::advance(double t)
{
    if (!started_)
        start(t, u_);
    const double h = t - t_;
    if (h > 0.0) {
        x_ += (1.0 - std::exp(-h / m_.tau_s)) * (m_.K * u_ - x_);  // exact for u held over h
        t_ = t;
        delay_.push(t, x_);
    }
    return x_ - delay_.delayedAt(t);
}

}  // namespace finlab
