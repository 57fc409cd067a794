#include "control/pid_controller.h"

#include <algorithm>
#include <cmath>

namespace finlab {

QString PidGains::check() const
{
    for (auto [name, v] : {std::pair{"Kp", Kp}, std::pair{"Ki", Ki}, std::pair{"Kd", Kd}}) {
        if (!std::isfinite(v))
            return QStringLiteral("%1 = %2 is not a finite number").arg(QLatin1String(name)).arg(v);
        if (v < 0.0)
            return QStringLiteral("%1 = %2 must not be negative").arg(QLatin1String(name)).arg(v);
    }
    return {};
}

double PidSettings::filterTime() const
{
    if (Tf_s > 0.0)
        return Tf_s;
    return gains.Kd > 0.0 && gains.Kp > 0.0 && N > 0.0 ? gains.Kd / (gains.Kp * N) : 0.0;
}

double PidSettings::trackingTime() const
{
    if (Tt_s > 0.0)
        return Tt_s;
    const double Ti = gains.Ti(), Td = gains.Td();
    if (Ti <= 0.0)
        return 0.0;
    return Td > 0.0 ? std::sqrt(Ti * Td) : Ti;
}

void PidController::reset()
{
    I_ = D_ = prev_d_signal_ = 0.0;
    started_ = false;
}

void PidController::start(double u_now, double r, double y, double ff)
{
    reset();
    prev_d_signal_ = s_.setpoint_weight_c * r - y;
    if (s_.gains.Ki > 0.0) {
        const double u = std::clamp(u_now, s_.u_min, s_.u_max);
        I_ = u - ff - s_.gains.Kp * (s_.setpoint_weight_b * r - y);
    }
    started_ = true;
}

PidOutput PidController::update(double r, double y, double h, double ff)
{
    const PidGains& g = s_.gains;
    const double d_signal = s_.setpoint_weight_c * r - y;
    if (!started_) {  // first step: no history for the derivative, no time for the integral
        prev_d_signal_ = d_signal;
        started_ = true;
        h = 0.0;
    }
    if (g.Kd > 0.0 && h > 0.0) {
        const double Tf = s_.filterTime();
        D_ = (Tf * D_ + g.Kd * (d_signal - prev_d_signal_)) / (Tf + h);
    }
    prev_d_signal_ = d_signal;

    const double e = r - y;
    PidOutput out;
    out.unbounded = ff + g.Kp * (s_.setpoint_weight_b * r - y) + I_ + D_;
    out.u = std::clamp(out.unbounded, s_.u_min, s_.u_max);
    out.saturated = out.u != out.unbounded;
    out.fb = out.u - ff;

    if (g.Ki > 0.0 && h > 0.0) {
        if (s_.anti_windup == AntiWindup::BackCalculation) {
            const double Tt = s_.trackingTime();
            // The correction is bounded by the step: with h >= Tt it resets onto the bound exactly.
            I_ += g.Ki * h * e + std::min(h / Tt, 1.0) * (out.u - out.unbounded);
        } else {
            const bool pushing_out = (out.unbounded > s_.u_max && e > 0.0) || (out.unbounded < s_.u_min && e < 0.0);
            if (!pushing_out)
                I_ += g.Ki * h * e;
        }
    }
    return out;
}

}  // namespace finlab
