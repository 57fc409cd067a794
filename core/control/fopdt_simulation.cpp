#include "control/fopdt_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/delay_line.h"
#include "control/smith_predictor.h"

namespace finlab {

SimulatedResponse simulateClosedLoop(const FopdtPlant& plant, PidSettings settings,
                                     const std::function<double(double)>& reference, double duration, double dt,
                                     const std::function<double(double)>& feedforward,
                                     const std::optional<FopdtPlant>& predictor)
{
    SimulatedResponse out;
    PidController pid(settings);
    std::optional<SmithPredictor> smith;
    if (predictor)
        smith.emplace(*predictor);
    DelayLine delay(plant.L_s, 0.0);
    // Exact discretisation of the lag for an input held over the step.
    const double alpha = 1.0 - std::exp(-dt / plant.tau_s);
    double x = 0.0;
    const auto steps = static_cast<std::size_t>(std::llround(duration / dt));
    out.t_s.reserve(steps + 1);
    for (std::size_t k = 0; k <= steps; ++k) {
        const double t = k * dt;
        const double r = reference(t);
        const double ff = feedforward ? feedforward(t) : 0.0;
        const double measured = smith ? x + smith->advance(t) : x;
        const PidOutput u = pid.update(r, measured, k == 0 ? 0.0 : dt, ff);
        if (smith)
            smith->setCommand(u.u);
        if (u.saturated)
            out.saturated_s += dt;
        out.t_s.push_back(t);
        out.reference.push_back(r);
        out.output.push_back(x);
        out.command.push_back(u.u);
        delay.push(t, u.u);
        // The plant sees the command L seconds late; average the two ends of the step.
        const double ud = 0.5 * (delay.delayedAt(t) + delay.delayedAt(t + dt));
        x += alpha * (plant.K * ud - x);
    }
    return out;
}

ResponseMetrics responseMetrics(const SimulatedResponse& r, double skip, double step_to)
{
    ResponseMetrics m;
    double sq = 0.0, iae = 0.0;
    std::size_t n = 0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
        if (r.t_s[i] < skip - 1e-12)
            continue;
        const double e = r.reference[i] - r.output[i];
        sq += e * e;
        ++n;
        if (i > 0)
            iae += std::abs(e) * (r.t_s[i] - r.t_s[i - 1]);
        m.max_abs_error = std::max(m.max_abs_error, std::abs(e));
    }
    m.rmse = n ? std::sqrt(sq / n) : nan;
    m.iae = iae;
    if (step_to > 0.0) {
        double peak = -std::numeric_limits<double>::infinity(), t10 = nan, t90 = nan, settle = 0.0;
        for (std::size_t i = 0; i < r.t_s.size(); ++i) {
            const double y = r.output[i];
            peak = std::max(peak, y);
            if (std::isnan(t10) && y >= 0.1 * step_to) t10 = r.t_s[i];
            if (std::isnan(t90) && y >= 0.9 * step_to) t90 = r.t_s[i];
            if (std::abs(y - step_to) > 0.02 * step_to)
                settle = i + 1 < r.t_s.size() ? r.t_s[i + 1] : nan;
        }
        m.overshoot_percent = std::max(0.0, 100.0 * (peak - step_to) / step_to);
        m.rise_time_s = t90 - t10;
        m.settling_time_s = settle;
    }
    return m;
}

}  // namespace finlab
