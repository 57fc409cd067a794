#pragma once
// Closed-loop responses of a PID (with optional feedforward) on a FOPDT plant, in the time
// domain with the dead time exact (a transport-delay buffer read by linear interpolation, not a
// Padé approximation), the output bounded like the rig's amplitude and the controller's
// anti-windup active. Small fixed step (1 ms by default): the controller is effectively
// continuous, as the tuning rules assume.
#include <functional>
#include <optional>
#include <vector>

#include "control/fopdt_plant.h"
#include "control/pid_controller.h"

namespace finlab {

struct SimulatedResponse {
    std::vector<double> t_s, reference, output, command;
    double saturated_s = 0.0;
};

struct ResponseMetrics {
    double rmse = 0.0;
    double iae = 0.0;
    double max_abs_error = 0.0;  // after `skip_s`
    double overshoot_percent = 0.0;  // step only
    double rise_time_s = 0.0;        // 10 % -> 90 % of the step; NaN if never reached
    double settling_time_s = 0.0;    // last exit from a 2 % band; NaN if it never settles
};

// Runs from rest (plant and controller at zero) for duration_s. `feedforward` (may be empty) maps
// the reference to a command share added before the bound. With `predictor`, a Smith predictor
// on that model corrects the measurement the controller sees, as `finlab track`'s smith-*
// controllers do on the rig (the same SmithPredictor).
SimulatedResponse simulateClosedLoop(const FopdtPlant& plant, PidSettings controller,
                                     const std::function<double(double)>& reference, double duration_s,
                                     double dt_s = 1e-3, const std::function<double(double)>& feedforward = {},
                                     const std::optional<FopdtPlant>& predictor = std::nullopt);

// Errors over t >= skip_s (rmse, iae, max); step figures when `step_to` is given (> 0).
ResponseMetrics responseMetrics(const SimulatedResponse& r, double skip_s, double step_to = 0.0);

}  // namespace finlab
