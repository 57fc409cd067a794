#pragma once
// The FT300's fixed-point encoding: forces in 0.01 N, torques in 0.001 N*m, signed 16-bit.
#include <array>
#include <cstdint>

#include "rig/sample.h"

namespace finlab {

using RawWrench = std::array<std::int16_t, 6>;

constexpr double kForceScale = 100.0;    // counts per N
constexpr double kTorqueScale = 1000.0;  // counts per N*m

inline double channelScale(int channel) { return channel < 3 ? kForceScale : kTorqueScale; }

// Rounds to the nearest count and saturates at the int16 range, as the sensor does at its limits.
RawWrench encodeWrench(const Wrench& w);
Wrench decodeWrench(const RawWrench& raw);

}  // namespace finlab
