#pragma once
// A surrogate (not CFD) of the mean forces of a flapping caudal fin in the paper's small tank.
// See docs/SIMULATOR.md for the model, its parameters and how they were calibrated.
#include "rig/sim/fin_preset.h"
#include "signal/waveform.h"

namespace finlab {

struct TankModelParams {
    // Thrust at the tank's resonance, per degree of amplitude, for the default fin.
    double thrust_gain_N_per_deg = 0.551 / 60.0;
    double reference_force_N = 0.551;  // default fin's force at the best regime: fins scale to theirs
    // Thrust only builds up near the frequency where the reflected waves reinforce it.
    double resonance_hz = 1.4;
    double resonance_width_hz = 0.28;
    // Below a few tens of degrees the fin sheds too little momentum to beat the reflections
    // (which vanish with the motion itself: a still tail makes no waves).
    double onset_deg = 15.0;
    double onset_width_deg = 3.0;
    // Wall reflections push back, growing with tail speed a*f away from the resonance.
    double reflection_N_per_deg_hz = 0.004;
    double small_amplitude_reflection_N = 0.03;
    // Direction of the mean force: angle = angle_gain * b.
    double angle_gain = -0.866;
    // Share of the side-force response that does not depend on the resonance.
    double lateral_floor = 0.4;
    // Periodic parts: forward ripple at 2f (share of the thrust), side swing at f (per deg/s of tail speed).
    double forward_ripple_share = 0.5;
    double lateral_swing_N_per_deg_s = 0.002;
    // Lag of the mean forces behind the command: delay, then first order.
    double magnitude_delay_s = 0.05;
    double magnitude_tau_s = 0.20;
    double angle_delay_s = 0.12;
    double angle_tau_s = 0.13;
    // A tow (a simulated current) drags the body: F = -c |v| v with c = rho C_d A / 2, for a body
    // some 5 cm across (A = 2e-3 m^2, C_d = 1) in water. It acts at once, with no lag: it is the
    // body's, not the wake's.
    double body_drag_N_per_m2_s2 = 1.0;
};

// Steady-state means for a held waveform.
struct TankTargets {
    double thrust_N = 0.0;          // along the force direction
    double lateral_thrust_N = 0.0;  // magnitude of the side response
    double angle_deg = 0.0;
    double reflection_N = 0.0;      // always opposes forward motion
};

class TankModel {
public:
    TankModel(TankModelParams params, const FinPreset& fin, double servo_slew_deg_s);

    TankTargets targets(const TailWaveform& w) const;
    static double forwardMean(const TankTargets& t);
    static double lateralMean(const TankTargets& t);
    // Convenience: the steady mean forward force of a held waveform.
    double steadyForward(const TailWaveform& w) const { return forwardMean(targets(w)); }

    const TankModelParams& params() const { return p_; }
    double finScale() const { return fin_scale_; }

private:
    TankModelParams p_;
    double fin_scale_;
    double slew_;
};

}  // namespace finlab
