#pragma once
// Towing the rig through the tank at a constant speed, to simulate a current (the paper's UR5).
// Velocities are in the tow's frame: on the hardware rig the UR5's base frame, set up so that x
// is the fish's heading; the simulator takes x as forward and y as the side of the sensor.
#include <QString>
#include <array>

namespace finlab {

struct TowCommand {
    std::array<double, 3> velocity_m_s{};
    double duration_s = 0.0;  // the speed is held this long, then the tow stops

    double speed() const;  // |velocity|
    double travel_m() const { return speed() * duration_s; }
};

struct TowLimits {
    // The tank is 0.3048 m long: a faster tow is a mistake, and a longer one drives the fish
    // into a wall. The speed limit is the UR5 client's own; the travel is the tank's length.
    double max_speed_m_s = 0.25;
    double max_duration_s = 600.0;
    double max_travel_m = 0.3048;

    // Empty when the tow is allowed; otherwise one sentence naming what is outside the limits.
    QString check(const TowCommand& tow) const;
};

}  // namespace finlab
