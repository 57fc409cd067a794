#include "identification/fopdt_model.h"

#include "io/json_file.h"
#include <cmath>
#include <limits>

namespace finlab {

namespace {
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }
double numberOr(const QJsonValue& v) { return v.isDouble() ? v.toDouble() : std::numeric_limits<double>::quiet_NaN(); }

// State of the unit lag after `dt` with its input going linearly from v0 to v1:
// z' = (v - z) / tau solved exactly.
double advance(double z, double v0, double v1, double dt, double tau)
{
    if (dt <= 0.0)
        return z;
    const double x = dt / tau;
    const double one_minus_alpha = -std::expm1(-x);
    // 1 - (1 - e^-x) / x, by its series where the subtraction would cancel.
    const double ramp = x < 1e-4 ? x / 2.0 - x * x / 6.0 + x * x * x / 24.0 : 1.0 - one_minus_alpha / x;
    return (1.0 - one_minus_alpha) * z + one_minus_alpha * v0 + (v1 - v0) * ramp;
}
}  // namespace

QJsonObject FopdtModel::toJson() const
{
    QJsonObject o;
    o["kind"] = "fopdt";
    o["K"] = number(K);
    o["tau_s"] = number(tau_s);
    o["L_s"] = number(L_s);
    o["K_se"] = number(K_se);
    o["tau_se"] = number(tau_se);
    o["L_se"] = number(L_se);
    o["fit_percent"] = number(fit_percent);
    o["input"] = input;
    o["output"] = output;
    o["model"] = "K exp(-L s) / (tau s + 1)";
    return o;
}

bool FopdtModel::fromJson(const QJsonObject& o, FopdtModel* out, QString* error)
{
    if (o.value("kind").toString() != QLatin1String("fopdt")) {
        *error = QStringLiteral("\"kind\" is '%1', not \"fopdt\" (an FOPDT model from finlab fit-step)")
                     .arg(o.value("kind").toString());
        return false;
    }
    FopdtModel m;
    m.K = numberOr(o.value("K"));
    m.tau_s = numberOr(o.value("tau_s"));
    m.L_s = numberOr(o.value("L_s"));
    if (!std::isfinite(m.K) || !(m.tau_s > 0) || !(m.L_s >= 0) || !std::isfinite(m.tau_s) || !std::isfinite(m.L_s)) {
        *error = QStringLiteral("K, tau_s and L_s must be numbers with tau_s > 0 and L_s >= 0");
        return false;
    }
    m.K_se = numberOr(o.value("K_se"));
    m.tau_se = numberOr(o.value("tau_se"));
    m.L_se = numberOr(o.value("L_se"));
    m.fit_percent = numberOr(o.value("fit_percent"));
    m.input = o.value("input").toString();
    m.output = o.value("output").toString();
    *out = m;
    return true;
}

bool FopdtModel::load(const QString& path, FopdtModel* out, QString* error)
{
    QJsonObject o;
    if (!loadJsonFile(path, &o, error))
        return false;
    if (!fromJson(o, out, error)) {
        *error = path + ": " + *error;
        return false;
    }
    return true;
}

std::vector<double> fopdtUnitResponse(const std::vector<double>& t, const std::vector<double>& u, double tau_s,
                                      double L_s)
{
    const std::size_t n = t.size();
    std::vector<double> z(n, 0.0);
    if (n == 0)
        return z;
    const double u0 = u[0];
    // The delayed input at time s: u(s - L) - u0, linear between the breakpoints t_j + L.
    std::size_t j = 0;  // first breakpoint t_j + L after the current time
    auto delayed = [&](double s) {
        const double w = s - L_s;
        if (j == 0)
            return 0.0;  // before t_0: held at u0
        if (j >= n)
            return u[n - 1] - u0;
        const double f = (w - t[j - 1]) / (t[j] - t[j - 1]);
        return u[j - 1] + f * (u[j] - u[j - 1]) - u0;
    };
    double now = t[0], state = 0.0;
    while (j < n && t[j] + L_s <= now) ++j;
    double v_now = delayed(now);
    for (std::size_t k = 1; k < n; ++k) {
        while (j < n && t[j] + L_s < t[k]) {
            const double s = t[j] + L_s;
            const double v = u[j] - u0;
            state = advance(state, v_now, v, s - now, tau_s);
            now = s;
            v_now = v;
            ++j;
        }
        const double v = delayed(t[k]);
        state = advance(state, v_now, v, t[k] - now, tau_s);
        now = t[k];
        v_now = v;
        z[k] = state;
    }
    return z;
}

}  // namespace finlab
