#pragma once
// What every rig hands out, simulated or hardware: one sensor reading with the command in force.
#include <array>
#include <limits>

#include "signal/waveform.h"

namespace finlab {

// Channel order of the FT300 and of every CSV: Fx Fy Fz [N], Mx My Mz [N*m], sensor frame.
using Wrench = std::array<double, 6>;
enum WrenchChannel { Fx = 0, Fy, Fz, Mx, My, Mz };

struct Sample {
    double t_s = 0.0;
    Wrench wrench{};            // as read from the sensor, before tare
    double theta_deg = 0.0;     // commanded tail angle at t
    TailWaveform waveform;      // commanded a, b, f at t
    double phase_cycles = 0.0;  // commanded oscillator phase at t, in cycles since the rig started
};

// A sample after tare, force mapping and cycle averaging. Cycle means are NaN until the
// averager holds a whole cycle.
struct ProcessedSample {
    Sample raw;
    double forward_N = 0.0;
    double lateral_N = 0.0;
    double forward_cycle_N = std::numeric_limits<double>::quiet_NaN();
    double lateral_cycle_N = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace finlab
