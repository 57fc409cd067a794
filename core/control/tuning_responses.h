#pragma once
// The closed-loop responses `finlab tune` reports for a controller on a FOPDT model, and the
// window's tuning panel shows: from rest, the amplitude bounded to [0, a_max] with anti-windup,
//   step       0 -> half the reach K a_max at t = 1 s (figures from the step on; the settling
//              time is counted from the step)
//   half-sine  20 % -> 80 % of the reach, period 10 s (figures after the first period)
#include "control/fopdt_simulation.h"

namespace finlab {

struct TuningResponses {
    double a_max_deg = 60.0;
    double duration_s = 20.0;
    double step_at_s = 1.0, step_to_N = 0.0;
    double half_sine_min_N = 0.0, half_sine_max_N = 0.0, half_sine_period_s = 10.0;
    SimulatedResponse step, half_sine;
    ResponseMetrics step_metrics, half_sine_metrics;
};

// With `model_feedforward` the controller adds the model's own static inverse a = r / K, the
// feedforward an exact static model would give on this plant. With `smith` the measurement is
// corrected by a Smith predictor on the model itself (a perfect model).
TuningResponses simulateTuningResponses(const FopdtPlant& model, const PidSettings& controller, double a_max_deg = 60.0,
                                        double duration_s = 20.0, bool model_feedforward = false, bool smith = false);

}  // namespace finlab
