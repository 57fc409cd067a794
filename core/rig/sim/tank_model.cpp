#include "rig/sim/tank_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace finlab {

TankModel::TankModel(TankModelParams params, const FinPreset& fin, double servo_slew_deg_s)
    : p_(params), fin_scale_(fin.best_force_N / params.reference_force_N), slew_(servo_slew_deg_s)
{
}

TankTargets TankModel::targets(const TailWaveform& w) const
{
    TankTargets t;
    if (!w.isFlapping())
        return t;
    // A servo asked to move faster than it can sweeps a smaller arc.
    const double a = std::min(w.a_deg, slew_ / (2.0 * std::numbers::pi * w.f_hz));
    const double x = (w.f_hz - p_.resonance_hz) / p_.resonance_width_hz;
    const double resonance = std::exp(-x * x);
    const double onset = 1.0 / (1.0 + std::exp(-(a - p_.onset_deg) / p_.onset_width_deg));
    const double thrust = p_.thrust_gain_N_per_deg * a * onset;

    t.thrust_N = fin_scale_ * thrust * resonance;
    t.lateral_thrust_N = fin_scale_ * thrust * (p_.lateral_floor + (1.0 - p_.lateral_floor) * resonance);
    t.angle_deg = p_.angle_gain * w.b_deg;
    t.reflection_N = fin_scale_ * (p_.reflection_N_per_deg_hz * a * w.f_hz * (1.0 - resonance)
                                   + p_.small_amplitude_reflection_N * std::min(1.0, a / p_.onset_deg) * (1.0 - onset));
    return t;
}

double TankModel::forwardMean(const TankTargets& t)
{
    return t.thrust_N * std::cos(t.angle_deg * std::numbers::pi / 180.0) - t.reflection_N;
}

double TankModel::lateralMean(const TankTargets& t)
{
    return t.lateral_thrust_N * std::sin(t.angle_deg * std::numbers::pi / 180.0);
}

}  // namespace finlab
