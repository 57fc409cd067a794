#include "control/tuning_responses.h"

#include <cmath>

namespace finlab {

TuningResponses simulateTuningResponses(const FopdtPlant& model, const PidSettings& controller, double a_max_deg,
                                        double duration_s, bool model_feedforward, bool smith)
{
    const std::optional<FopdtPlant> predictor = smith ? std::optional<FopdtPlant>(model) : std::nullopt;
    std::function<double(double)> feedforward;
    if (model_feedforward && model.K != 0.0)
        feedforward = [K = model.K](double r) { return r / K; };
    TuningResponses r;
    r.a_max_deg = a_max_deg;
    r.duration_s = duration_s;
    PidSettings settings = controller;
    settings.u_min = 0.0;
    settings.u_max = a_max_deg;
    const double reach = model.K * a_max_deg;
    r.step_to_N = 0.5 * reach;
    r.half_sine_min_N = 0.2 * reach;
    r.half_sine_max_N = 0.8 * reach;
    const double dt = 1e-3;
    r.step = simulateClosedLoop(model, settings, [&](double t) { return t < r.step_at_s ? 0.0 : r.step_to_N; },
                                duration_s, dt, feedforward, predictor);
    r.half_sine = simulateClosedLoop(
        model, settings,
        [&](double t) {
            return r.half_sine_min_N
                   + (r.half_sine_max_N - r.half_sine_min_N) * std::abs(std::sin(M_PI * t / r.half_sine_period_s));
        },
        duration_s, dt, feedforward, predictor);
    // Step figures from the step time on: shift the series so the step is at t = 0.
    SimulatedResponse step_after = r.step;
    const std::size_t k0 = static_cast<std::size_t>(std::llround(r.step_at_s / dt));
    for (auto* v : {&step_after.t_s, &step_after.reference, &step_after.output, &step_after.command})
        v->erase(v->begin(), v->begin() + std::min(k0, v->size()));
    for (double& t : step_after.t_s)
        t -= r.step_at_s;  // the settling time is counted from the step
    r.step_metrics = responseMetrics(step_after, 0.0, r.step_to_N);
    r.half_sine_metrics = responseMetrics(r.half_sine, r.half_sine_period_s);
    return r;
}

}  // namespace finlab
