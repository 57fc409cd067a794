#pragma once
// Robustness figures of a PID loop on a FOPDT plant, with the dead time exact:
//   L(jω) = C(jω) · K e^{-jωL} / (τ jω + 1),  C(jω) = Kp + Ki / (jω) + Kd jω / (Tf jω + 1).
// Evaluated on a dense log-spaced frequency grid, every crossing refined by bisection. The phase
// is unwrapped analytically (the delay's -ωL is added, never wrapped), so crossings at -180° and
// -540° are both seen.
//
// With a Smith predictor on a model M (delay-free part M0, M = M0 e^{-jωLm}), the controller is
// fed y + (M0 - M) u, so the loop the plant closes is
//   L(jω) = C G / (1 + C (M0 - M)),
// whose margins are the ones that count when the model is off. The denominator's phase has no
// closed form: it is followed along the grid (and into each bisection) from its value at ω → 0.
#include <complex>
#include <optional>

#include "control/fopdt_plant.h"
#include "control/pid_controller.h"

namespace finlab {

struct LoopFigures {
    double phase_margin_deg = 0.0;     // smallest over the gain crossovers (inf: |L| < 1 everywhere)
    double gain_margin = 0.0;          // smallest 1 / |L| over the phase crossovers (inf: none)
    double Ms = 0.0;                   // max |1 / (1 + L)|
    double crossover_rad_s = 0.0;      // gain crossover (the one with the smallest margin; 0: none)
    double phase_crossover_rad_s = 0.0;
    bool stable = false;               // PM > 0 and GM > 1 (Nyquist, for this open-loop stable class)
};

struct UltimatePoint {
    double Ku = 0.0;        // P gain that puts the loop on the stability limit
    double Pu_s = 0.0;      // period of the oscillation there
    double omega_rad_s = 0.0;
};

std::complex<double> plantResponse(const FopdtPlant& m, double w);
std::complex<double> controllerResponse(const PidGains& g, double Tf_s, double w);
// Unwrapped phase of the loop in radians.
double loopPhase(const FopdtPlant& m, const PidGains& g, double Tf_s, double w);

// grid_points: log-spaced frequencies over 8 decades around the model's time constants; every
// crossing found on it is refined by bisection, so a coarser grid only risks missing two
// crossings closer than one grid step.
LoopFigures analyseLoop(const FopdtPlant& m, const PidGains& g, double Tf_s, int grid_points = 20000,
                        const std::optional<FopdtPlant>& predictor = std::nullopt);
// 1 + C (M0 - M) of a Smith predictor on `predictor` (1 without one).
std::complex<double> predictorDenominator(const FopdtPlant& predictor, const PidGains& g, double Tf_s, double w);
// Of the plant alone (K > 0). Ku = inf when L = 0 (no finite stability limit).
UltimatePoint ultimatePoint(const FopdtPlant& m);

}  // namespace finlab
