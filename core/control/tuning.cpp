#include "control/tuning.h"

#include <cmath>
#include <numbers>

namespace finlab {

namespace {

struct RuleName {
    TuningRule rule;
    const char* name;
};
constexpr RuleName kRules[] = {
    {TuningRule::Simc, "simc"},         {TuningRule::Imc, "imc"},
    {TuningRule::Amigo, "amigo"},       {TuningRule::ZieglerNicholsStep, "zn"},
    {TuningRule::ZieglerNicholsUltimate, "zn-ultimate"},
    {TuningRule::CohenCoon, "cc"},      {TuningRule::PhaseMargin, "pm"},
};

// Parallel gains from Kp, Ti (0: none), Td.
PidGains parallel(double Kp, double Ti, double Td)
{
    return {Kp, Ti > 0.0 ? Kp / Ti : 0.0, Kp * Td};
}

// Series (interacting) PID Kc (1 + 1/(Ti s)) (1 + Td s) in parallel form.
PidGains fromSeries(double Kc, double Ti, double Td)
{
    return parallel(Kc * (1.0 + Td / Ti), Ti + Td, Ti * Td / (Ti + Td));
}

// The pm design's controller at crossover wc, before Kp is scaled.
PidGains shapeAt(ControllerType type, double wc)
{
    switch (type) {
    case ControllerType::P: return {1.0, 0.0, 0.0};
    case ControllerType::PI: return parallel(1.0, 1.0 / wc, 0.0);
    case ControllerType::PID: return parallel(1.0, 1.0 / wc, 0.1 / wc);
    }
    return {};
}

bool phaseMarginDesign(const FopdtPlant& m, ControllerType type, const TuningOptions& o, TuningResult* out,
                       QString* error)
{
    if (!(o.phase_margin_deg > 0.0 && o.phase_margin_deg < 90.0)) {
        *error = QStringLiteral("phase margin %1 deg must be between 0 and 90 deg").arg(o.phase_margin_deg);
        return false;
    }
    // The search runs on a coarser grid (crossings are still bisected exactly); the chosen design
    // is analysed on the full one at the end.
    auto design = [&](double wc, TuningResult* r) {
        PidGains g = shapeAt(type, wc);
        const double Tf = g.Kd > 0.0 ? g.Kd / (g.Kp * o.N) : 0.0;
        const double scale = 1.0 / std::abs(controllerResponse(g, Tf, wc) * plantResponse(m, wc));
        r->gains = {g.Kp * scale, g.Ki * scale, g.Kd * scale};
        r->Tf_s = Tf;  // Tf = Kd / (Kp N) is unchanged by the scale
        r->figures = analyseLoop(m, r->gains, Tf, 2000);
        return r->figures.stable && r->figures.phase_margin_deg >= o.phase_margin_deg
               && r->figures.gain_margin >= o.min_gain_margin;
    };
    // Scan ωc upwards on a log grid (the margin falls as ωc rises), then bisect the last step.
    const double T = m.tau_s + m.L_s;
    double lo = 0.0, hi = 0.0;
    TuningResult best;
    for (int i = 0; i <= 200; ++i) {
        const double wc = 0.01 / T * std::pow(1e4, i / 200.0);
        TuningResult r;
        if (design(wc, &r)) {
            lo = wc;
            best = r;
        } else if (lo > 0.0) {
            hi = wc;
            break;
        }
    }
    if (lo <= 0.0 || hi <= 0.0) {
        *error = QStringLiteral("no %1 controller reaches a phase margin of %2 deg with a gain margin of %3 on this model")
                     .arg(controllerTypeName(type)).arg(o.phase_margin_deg).arg(o.min_gain_margin);
        return false;
    }
    for (int i = 0; i < 40; ++i) {
        const double mid = std::sqrt(lo * hi);
        TuningResult r;
        if (design(mid, &r)) {
            lo = mid;
            best = r;
        } else {
            hi = mid;
        }
    }
    best.figures = analyseLoop(m, best.gains, best.Tf_s);
    *out = best;
    return true;
}

}  // namespace

QStringList tuningRuleNames()
{
    QStringList names;
    for (const RuleName& r : kRules)
        names << QLatin1String(r.name);
    return names;
}

bool parseTuningRule(const QString& name, TuningRule* out)
{
    for (const RuleName& r : kRules)
        if (name == QLatin1String(r.name)) {
            *out = r.rule;
            return true;
        }
    return false;
}

QString tuningRuleName(TuningRule rule)
{
    for (const RuleName& r : kRules)
        if (r.rule == rule)
            return QLatin1String(r.name);
    return {};
}

bool parseControllerType(const QString& name, ControllerType* out)
{
    if (name == QLatin1String("p")) *out = ControllerType::P;
    else if (name == QLatin1String("pi")) *out = ControllerType::PI;
    else if (name == QLatin1String("pid")) *out = ControllerType::PID;
    else return false;
    return true;
}

QString controllerTypeName(ControllerType t)
{
    switch (t) {
    case ControllerType::P: return QStringLiteral("p");
    case ControllerType::PI: return QStringLiteral("pi");
    case ControllerType::PID: return QStringLiteral("pid");
    }
    return {};
}

QString tunedGainsProblem(const QString& rule_name, const FopdtPlant& m, const PidGains& gains)
{
    // A K or an L of 1e-300 passes the model's check, but an infinite gain is no controller.
    const QString bad = gains.check();
    if (bad.isEmpty())
        return {};
    return QStringLiteral("the %1 rule gives no usable gains for K = %2, tau = %3 s, L = %4 s (%5)")
        .arg(rule_name)
        .arg(m.K)
        .arg(m.tau_s)
        .arg(m.L_s)
        .arg(bad);
}

bool tune(const FopdtPlant& m, TuningRule rule, ControllerType type, const TuningOptions& o, TuningResult* out,
          QString* error)
{
    QString why = m.check();
    if (why.isEmpty() && m.K < 0.0)
        why = QStringLiteral("K = %1 is negative: these rules need a plant whose output rises with its input").arg(m.K);
    if (why.isEmpty() && m.L_s <= 0.0 && rule != TuningRule::Simc && rule != TuningRule::Imc && rule != TuningRule::PhaseMargin)
        why = QStringLiteral("the %1 rule needs a dead time L > 0").arg(tuningRuleName(rule));
    if (!why.isEmpty()) {
        *error = why;
        return false;
    }
    const double K = m.K, tau = m.tau_s, L = m.L_s;
    TuningResult r;
    r.ultimate = ultimatePoint(m);
    switch (rule) {
    case TuningRule::Simc: {
        const double tc = o.tau_c_s >= 0.0 ? o.tau_c_s : L;
        if (tc + L <= 0.0) {
            *error = QStringLiteral("tau_c + L must be greater than 0");
            return false;
        }
        const double Kc = tau / (K * (tc + L)), Ti = std::min(tau, 4.0 * (tc + L));
        if (type == ControllerType::P) r.gains = parallel(Kc, 0.0, 0.0);
        else if (type == ControllerType::PI) r.gains = parallel(Kc, Ti, 0.0);
        else r.gains = fromSeries(Kc, Ti, L / 3.0);
        break;
    }
    case TuningRule::Imc: {
        const double lambda = o.lambda_s > 0.0 ? o.lambda_s : (type == ControllerType::PID ? 0.8 : 1.7) * L;
        if (lambda <= 0.0) {
            *error = QStringLiteral("--lambda: give a closed-loop time constant greater than 0 (L = 0 here)");
            return false;
        }
        if (type == ControllerType::PID)
            r.gains = parallel((2.0 * tau + L) / (K * (2.0 * lambda + L)), tau + L / 2.0, tau * L / (2.0 * tau + L));
        else
            r.gains = parallel(tau / (K * (lambda + L)), type == ControllerType::PI ? tau : 0.0, 0.0);
        break;
    }
    case TuningRule::Amigo:
        if (type == ControllerType::P) {
            *error = QStringLiteral("AMIGO has no P rule (use pi or pid)");
            return false;
        }
        if (type == ControllerType::PI)
            r.gains = parallel(0.15 / K + (0.35 - L * tau / ((L + tau) * (L + tau))) * tau / (K * L),
                               0.35 * L + 13.0 * L * tau * tau / (tau * tau + 12.0 * L * tau + 7.0 * L * L), 0.0);
        else
            r.gains = parallel((0.2 + 0.45 * tau / L) / K, (0.4 * L + 0.8 * tau) / (L + 0.1 * tau) * L,
                               0.5 * L * tau / (0.3 * L + tau));
        break;
    case TuningRule::ZieglerNicholsStep: {
        const double a = K * L / tau;
        if (type == ControllerType::P) r.gains = parallel(1.0 / a, 0.0, 0.0);
        else if (type == ControllerType::PI) r.gains = parallel(0.9 / a, 3.0 * L, 0.0);
        else r.gains = parallel(1.2 / a, 2.0 * L, 0.5 * L);
        break;
    }
    case TuningRule::ZieglerNicholsUltimate: {
        const double Ku = r.ultimate.Ku, Pu = r.ultimate.Pu_s;
        if (type == ControllerType::P) r.gains = parallel(0.5 * Ku, 0.0, 0.0);
        else if (type == ControllerType::PI) r.gains = parallel(0.45 * Ku, Pu / 1.2, 0.0);
        else r.gains = parallel(0.6 * Ku, Pu / 2.0, Pu / 8.0);
        break;
    }
    case TuningRule::CohenCoon: {
        const double ratio = L / tau;
        const double base = tau / (K * L);
        if (type == ControllerType::P) r.gains = parallel(base * (1.0 + ratio / 3.0), 0.0, 0.0);
        else if (type == ControllerType::PI)
            r.gains = parallel(base * (0.9 + ratio / 12.0), L * (30.0 + 3.0 * ratio) / (9.0 + 20.0 * ratio), 0.0);
        else
            r.gains = parallel(base * (4.0 / 3.0 + ratio / 4.0), L * (32.0 + 6.0 * ratio) / (13.0 + 8.0 * ratio),
                               4.0 * L / (11.0 + 2.0 * ratio));
        break;
    }
    case TuningRule::PhaseMargin: {
        const UltimatePoint u = r.ultimate;
        if (!phaseMarginDesign(m, type, o, &r, error))
            return false;
        r.ultimate = u;
        *out = r;
        return true;
    }
    }
    if (const QString bad = tunedGainsProblem(tuningRuleName(rule), m, r.gains); !bad.isEmpty()) {
        *error = bad;
        return false;
    }
    r.Tf_s = r.gains.Kd > 0.0 ? r.gains.Kd / (r.gains.Kp * o.N) : 0.0;
    r.figures = analyseLoop(m, r.gains, r.Tf_s);
    *out = r;
    return true;
}

}  // namespace finlab
