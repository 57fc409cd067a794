#include "control/loop_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace finlab {

namespace {
constexpr double kPi = std::numbers::pi;

// Bisection on a sign change of f between a and b (f(a), f(b) of opposite signs), in log ω.
template <class F>
double refine(F f, double a, double b)
{
    double fa = f(a);
    for (int i = 0; i < 80; ++i) {
        const double m = std::sqrt(a * b);
        const double fm = f(m);
        if ((fm < 0) == (fa < 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return std::sqrt(a * b);
}

std::vector<double> frequencyGrid(const FopdtPlant& m, double Tf, int points)
{
    double fast = std::min(m.tau_s, m.L_s > 0.0 ? m.L_s : m.tau_s);
    if (Tf > 0.0)
        fast = std::min(fast, Tf);
    const double lo = 1e-4 / (m.tau_s + m.L_s), hi = 1e4 / fast;
    std::vector<double> w(points);
    for (int i = 0; i < points; ++i)
        w[i] = lo * std::pow(hi / lo, double(i) / (points - 1));
    return w;
}
}  // namespace

std::complex<double> plantResponse(const FopdtPlant& m, double w)
{
    return m.K * std::polar(1.0, -w * m.L_s) / std::complex<double>(1.0, w * m.tau_s);
}

std::complex<double> controllerResponse(const PidGains& g, double Tf, double w)
{
    const std::complex<double> s(0.0, w);
    return g.Kp + g.Ki / s + g.Kd * s / (Tf * s + 1.0);
}

double loopPhase(const FopdtPlant& m, const PidGains& g, double Tf, double w)
{
    // arg C is in (-90°, 90°) for non-negative gains (its real part is positive), so the
    // principal value is already continuous; the plant's phase is written out unwrapped.
    return std::arg(controllerResponse(g, Tf, w)) - std::atan(w * m.tau_s) - w * m.L_s;
}

std::complex<double> predictorDenominator(const FopdtPlant& p, const PidGains& g, double Tf, double w)
{
    const std::complex<double> delay_free = p.K / std::complex<double>(1.0, w * p.tau_s);
    return 1.0 + controllerResponse(g, Tf, w) * delay_free * (1.0 - std::polar(1.0, -w * p.L_s));
}

LoopFigures analyseLoop(const FopdtPlant& m, const PidGains& g, double Tf, int grid_points,
                        const std::optional<FopdtPlant>& predictor)
{
    // The predictor's share of the loop: its value, and its phase continued from `near` (the
    // unwrapped phase at a neighbouring frequency), the branch within π of it.
    auto denominator = [&](double w) { return predictor ? predictorDenominator(*predictor, g, Tf, w) : 1.0; };
    auto predictorPhase = [&](double w, double near) {
        if (!predictor)
            return 0.0;
        const double a = std::arg(denominator(w));
        return a + 2.0 * kPi * std::round((near - a) / (2.0 * kPi));
    };
    auto gain = [&](double w) { return std::abs(controllerResponse(g, Tf, w) * plantResponse(m, w) / denominator(w)); };
    auto phase = [&](double w, double near) { return loopPhase(m, g, Tf, w) - predictorPhase(w, near); };
    // Index of the -180° - k 360° band the phase is in: changes at each phase crossover.
    auto band = [&](double w, double near) { return std::floor((phase(w, near) + kPi) / (2.0 * kPi)); };

    LoopFigures f;
    f.phase_margin_deg = std::numeric_limits<double>::infinity();
    f.gain_margin = std::numeric_limits<double>::infinity();
    const std::vector<double> w = frequencyGrid(m, Tf, std::max(grid_points, 100));
    // At ω → 0 the predictor's denominator tends to a positive real (1 + Ki K Lm with integral
    // action, 1 without): its phase starts on the principal branch.
    double prev_pred = predictor ? std::arg(denominator(w[0])) : 0.0;
    double prev_gain = gain(w[0]), prev_band = band(w[0], prev_pred);
    double ms = 0.0;
    std::size_t ms_at = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        const std::complex<double> C = controllerResponse(g, Tf, w[i]);
        const std::complex<double> D = denominator(w[i]);
        const std::complex<double> L = C * plantResponse(m, w[i]) / D;
        const double s = 1.0 / std::abs(1.0 + L);
        if (s > ms) {
            ms = s;
            ms_at = i;
        }
        if (i == 0)
            continue;
        const double gi = std::abs(L);
        const double pred_i = predictor ? predictorPhase(w[i], prev_pred) : 0.0;
        const double ph = std::arg(C) - std::atan(w[i] * m.tau_s) - w[i] * m.L_s - pred_i;  // as phase(), C reused
        const double bi = std::floor((ph + kPi) / (2.0 * kPi));
        const double near = prev_pred;  // for the bisections inside this grid step
        if ((gi - 1.0 < 0) != (prev_gain - 1.0 < 0)) {
            const double wc = refine([&](double x) { return std::log(gain(x)); }, w[i - 1], w[i]);
            double pm = 180.0 + phase(wc, near) * 180.0 / kPi;
            pm -= 360.0 * std::floor((pm + 180.0) / 360.0);  // into [-180, 180)
            if (pm < f.phase_margin_deg) {
                f.phase_margin_deg = pm;
                f.crossover_rad_s = wc;
            }
        }
        if (bi != prev_band) {
            const double target = -kPi + 2.0 * kPi * std::max(bi, prev_band);
            const double wp = refine([&](double x) { return phase(x, near) - target; }, w[i - 1], w[i]);
            const double gm = 1.0 / gain(wp);
            if (gm < f.gain_margin) {
                f.gain_margin = gm;
                f.phase_crossover_rad_s = wp;
            }
        }
        prev_gain = gi;
        prev_band = bi;
        prev_pred = pred_i;
    }
    // Golden-section search for the peak of the sensitivity between the neighbours of the grid maximum.
    double a = w[ms_at > 0 ? ms_at - 1 : 0], b = w[std::min(ms_at + 1, w.size() - 1)];
    auto sens = [&](double x) {
        return 1.0 / std::abs(1.0 + controllerResponse(g, Tf, x) * plantResponse(m, x) / denominator(x));
    };
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 100 && b - a > 1e-12 * b; ++i) {
        const double c = b - r * (b - a), d = a + r * (b - a);
        if (sens(c) > sens(d))
            b = d;
        else
            a = c;
    }
    f.Ms = std::max(ms, sens(0.5 * (a + b)));
    if (!std::isfinite(f.phase_margin_deg) && prev_gain >= 1.0)  // |L| never falls below 1
        f.phase_margin_deg = -std::numeric_limits<double>::infinity();
    // else no gain crossover at all (|L| < 1 everywhere, e.g. P with Kp K < 1): the margin stays inf.
    f.stable = f.phase_margin_deg > 0.0 && f.gain_margin > 1.0;
    return f;
}

UltimatePoint ultimatePoint(const FopdtPlant& m)
{
    UltimatePoint u;
    if (m.L_s <= 0.0 || m.K <= 0.0) {
        u.Ku = std::numeric_limits<double>::infinity();
        return u;
    }
    // atan(ωτ) + ωL rises monotonically from 0: the first ω where it reaches π.
    auto excess = [&](double w) { return std::atan(w * m.tau_s) + w * m.L_s - kPi; };
    double lo = 1e-9, hi = kPi / m.L_s;  // at hi the delay alone gives π
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (excess(mid) < 0 ? lo : hi) = mid;
    }
    u.omega_rad_s = 0.5 * (lo + hi);
    u.Ku = std::hypot(1.0, u.omega_rad_s * m.tau_s) / m.K;
    u.Pu_s = 2.0 * kPi / u.omega_rad_s;
    return u;
}

}  // namespace finlab
