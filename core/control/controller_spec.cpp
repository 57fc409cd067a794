#include "control/controller_spec.h"

#include <cmath>

namespace finlab {

namespace {
struct Preset {
    const char* name;
    ControllerType type;
    bool ff;
    PidGains gains;
};
const Preset kPresets[] = {
    {"paper-p100", ControllerType::P, false, {100.0, 0.0, 0.0}},
    {"paper-p109", ControllerType::P, false, {109.0, 0.0, 0.0}},
    {"paper-p120", ControllerType::P, false, {120.0, 0.0, 0.0}},
    {"paper-pi", ControllerType::PI, false, {80.0, 0.12, 0.0}},
    {"paper-ff-p", ControllerType::P, true, {10.9, 0.0, 0.0}},
    {"paper-ff-pi", ControllerType::PI, true, {9.0, 0.05, 0.0}},
};
}  // namespace

QStringList controllerSpecNames()
{
    QStringList names{"p", "pi", "pid", "ff-p", "ff-pi", "ff-pid", "smith-p", "smith-pi", "smith-pid",
                      "smith-ff-p", "smith-ff-pi", "smith-ff-pid"};
    for (const Preset& p : kPresets)
        names << QLatin1String(p.name);
    return names;
}

bool parseControllerSpec(const QString& name, ControllerSpec* out, QString* error)
{
    ControllerSpec s;
    s.name = name;
    for (const Preset& p : kPresets)
        if (name == QLatin1String(p.name)) {
            s.type = p.type;
            s.feedforward = p.ff;
            s.preset = p.gains;
            *out = s;
            return true;
        }
    QString rest = name;
    if (rest.startsWith("smith-")) {
        s.smith = true;
        rest = rest.mid(6);
    }
    if (rest.startsWith("ff-")) {
        s.feedforward = true;
        rest = rest.mid(3);
    }
    if (!parseControllerType(rest, &s.type)) {
        *error = QStringLiteral("--controller: unknown controller '%1' (one of: %2)").arg(name, controllerSpecNames().join(", "));
        return false;
    }
    *out = s;
    return true;
}

std::optional<PidGains> paperGainsFor(const ControllerSpec& s)
{
    if (s.preset)
        return s.preset;
    if (s.smith)
        return std::nullopt;
    if (s.type == ControllerType::P)
        return s.feedforward ? PidGains{10.9, 0.0, 0.0} : PidGains{100.0, 0.0, 0.0};
    if (s.type == ControllerType::PI)
        return s.feedforward ? PidGains{9.0, 0.05, 0.0} : PidGains{80.0, 0.12, 0.0};
    return std::nullopt;
}

PidGains smithGains(const FopdtPlant& m, ControllerType type, double lambda)
{
    const double l = lambda > 0.0 ? lambda : (m.L_s > 0.0 ? m.L_s : 0.5 * m.tau_s);
    const double Kp = m.tau_s / (m.K * l);
    switch (type) {
    case ControllerType::P: return {Kp, 0.0, 0.0};
    case ControllerType::PI: return {Kp, Kp / m.tau_s, 0.0};
    case ControllerType::PID: return {Kp, Kp / m.tau_s, 0.0};  // a first-order model leaves nothing for D
    }
    return {};
}

QJsonValue jsonNumber(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonObject gainsJson(const PidGains& g)
{
    return {{"Kp", g.Kp}, {"Ki", g.Ki}, {"Kd", g.Kd}};
}

QJsonObject figuresJson(const LoopFigures& f)
{
    return {{"phase_margin_deg", jsonNumber(f.phase_margin_deg)},
            {"gain_margin", jsonNumber(f.gain_margin)},
            {"Ms", jsonNumber(f.Ms)},
            {"crossover_rad_s", jsonNumber(f.crossover_rad_s)},
            {"phase_crossover_rad_s", jsonNumber(f.phase_crossover_rad_s)},
            {"stable", f.stable}};
}

QJsonObject metricsJson(const TrackingMetrics& m)
{
    return {{"rmse_N", jsonNumber(m.rmse_N)},
            {"iae_Ns", jsonNumber(m.iae_Ns)},
            {"max_abs_error_N", jsonNumber(m.max_abs_error_N)},
            {"rmse_after_first_cycle_N", jsonNumber(m.rmse_after_first_cycle_N)},
            {"saturated_s", m.saturated_s},
            {"samples", static_cast<qint64>(m.samples)}};
}

}  // namespace finlab
