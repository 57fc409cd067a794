#include "rig/rig_limits.h"

#include <algorithm>
#include <cmath>

namespace finlab {

QString RigLimits::check(const TailWaveform& w) const
{
    const double tol = tolerance * std::max(1.0, amplitude_sum_max_deg);
    if (!std::isfinite(w.a_deg) || !std::isfinite(w.b_deg) || !std::isfinite(w.f_hz))
        return QStringLiteral("a, b and f must be finite numbers");
    if (std::abs(w.b_deg) > b_max_deg + tol)
        return QStringLiteral("b = %1 deg is outside the limit |b| <= %2 deg").arg(w.b_deg).arg(b_max_deg);
    if (w.a_deg < 0.0)
        return QStringLiteral("a = %1 deg must not be negative").arg(w.a_deg);
    if (w.a_deg + std::abs(w.b_deg) > amplitude_sum_max_deg + tol)
        return QStringLiteral("a = %1 deg is outside the limit a <= %2 - |b| = %3 deg")
            .arg(w.a_deg).arg(amplitude_sum_max_deg).arg(amplitude_sum_max_deg - std::abs(w.b_deg));
    if (w.f_hz < 0.0 || (w.a_deg > 0.0 && w.f_hz <= 0.0))
        return QStringLiteral("f = %1 Hz must be greater than 0").arg(w.f_hz);
    if (w.f_hz > f_max_hz + tolerance)
        return QStringLiteral("f = %1 Hz is above the limit %2 Hz").arg(w.f_hz).arg(f_max_hz);
    if (w.a_deg * w.f_hz > speed_limit_deg_hz * (1.0 + tolerance))
        return QStringLiteral("a * f = %1 deg*Hz is above the servo speed limit %2 deg*Hz (f <= %3 Hz at a = %4 deg)")
            .arg(w.a_deg * w.f_hz).arg(speed_limit_deg_hz).arg(speed_limit_deg_hz / w.a_deg).arg(w.a_deg);
    return {};
}

QString RigLimits::checkAngle(double theta_deg) const
{
    if (!std::isfinite(theta_deg) || std::abs(theta_deg) > amplitude_sum_max_deg + tolerance)
        return QStringLiteral("theta = %1 deg is outside the limit |theta| <= %2 deg").arg(theta_deg).arg(amplitude_sum_max_deg);
    return {};
}

double RigLimits::maxAmplitude(double b_deg, double f_hz) const
{
    double a = amplitude_sum_max_deg - std::abs(b_deg);
    if (f_hz > 0.0)
        a = std::min(a, speed_limit_deg_hz / f_hz);
    return std::max(0.0, a);
}

}  // namespace finlab
