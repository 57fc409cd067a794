#include "plot/window_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace finlab {

RunningStats windowStats(const std::vector<double>& y, std::size_t first, std::size_t last)
{
    RunningStats s;
    last = std::min(last, y.size());
    for (std::size_t i = first; i < last; ++i)
        if (!std::isnan(y[i]))
            s.add(y[i]);
    return s;
}

double valueAt(const std::vector<double>& x, const std::vector<double>& y, double x_at)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (x.empty() || x_at < x.front() || x_at > x.back())
        return nan;
    const auto it = std::lower_bound(x.begin(), x.end(), x_at);
    const std::size_t i = static_cast<std::size_t>(it - x.begin());
    if (x[i] == x_at || i == 0)
        return y[i];
    const double w = (x_at - x[i - 1]) / (x[i] - x[i - 1]);
    return y[i - 1] + w * (y[i] - y[i - 1]);
}

ForceVector forceVector(double forward_N, double lateral_N)
{
    constexpr double kDegPerRad = 57.29577951308232;
    return {std::hypot(forward_N, lateral_N), std::atan2(lateral_N, forward_N) * kDegPerRad};
}

}  // namespace finlab
