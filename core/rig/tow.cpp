#include "rig/tow.h"

#include <cmath>

namespace finlab {

double TowCommand::speed() const
{
    const auto& v = velocity_m_s;
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

QString TowLimits::check(const TowCommand& tow) const
{
    const double speed = tow.speed();
    if (!std::isfinite(speed))
        return QStringLiteral("the tow velocity must be finite numbers");
    if (speed > max_speed_m_s)
        return QStringLiteral("tow speed %1 m/s is above the limit %2 m/s").arg(speed).arg(max_speed_m_s);
    if (!std::isfinite(tow.duration_s) || tow.duration_s <= 0.0 || tow.duration_s > max_duration_s)
        return QStringLiteral("tow duration %1 s is outside (0, %2] s").arg(tow.duration_s).arg(max_duration_s);
    // A relative tolerance: 0.3048 m at 0.0508 m/s for 6 s is the whole tank, not more.
    if (tow.travel_m() > max_travel_m * (1.0 + 1e-9))
        return QStringLiteral("a tow at %1 m/s for %2 s travels %3 m, more than the tank's %4 m: slow it or shorten it")
            .arg(speed).arg(tow.duration_s).arg(tow.travel_m(), 0, 'f', 3).arg(max_travel_m);
    return {};
}

}  // namespace finlab
