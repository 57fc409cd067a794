#pragma once
// What the plots read off the history: statistics of the visible window (Welford, via
// RunningStats), the value under a cursor, and the cycle-mean force as a vector.
#include <cstddef>
#include <vector>

#include "signal/running_stats.h"

namespace finlab {

// Statistics of y over rows [first, last), NaN cells left out.
RunningStats windowStats(const std::vector<double>& y, std::size_t first, std::size_t last);

// y at x_at, linearly interpolated between the neighbouring rows; NaN outside the data.
double valueAt(const std::vector<double>& x, const std::vector<double>& y, double x_at);

// The cycle-mean force as magnitude and direction: 0 deg straight ahead (forward), +90 deg
// towards +lateral.
struct ForceVector {
    double magnitude_N = 0.0;
    double angle_deg = 0.0;
};
ForceVector forceVector(double forward_N, double lateral_N);

}  // namespace finlab
