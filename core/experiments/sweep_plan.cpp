#include "experiments/sweep_plan.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <cmath>

#include "experiments/builtin_plans.h"
#include "io/json_file.h"

namespace finlab {

namespace {

constexpr double kEps = 1e-9;

double tidy(double v) { return std::round(v * 1e9) / 1e9; }

// Reads JSON fields one by one, remembering the first problem with the field's dotted name.
class FieldReader {
public:
    FieldReader(const QJsonObject& o, QString prefix) : o_(o), prefix_(std::move(prefix)) {}

    bool allowOnly(const QStringList& keys, QString* error) const
    {
        for (auto it = o_.begin(); it != o_.end(); ++it)
            if (!keys.contains(it.key())) {
                *error = QStringLiteral("%1: unknown key (expected one of: %2)").arg(name(it.key()), keys.join(", "));
                return false;
            }
        return true;
    }
    bool number(const QString& key, double* v, QString* error, bool required = false) const
    {
        if (!o_.contains(key))
            return missing(key, required, error);
        if (!o_.value(key).isDouble() || !std::isfinite(o_.value(key).toDouble())) {
            *error = QStringLiteral("%1: must be a number").arg(name(key));
            return false;
        }
        *v = o_.value(key).toDouble();
        return true;
    }
    bool integer(const QString& key, int* v, QString* error) const
    {
        double d = *v;
        if (!number(key, &d, error))
            return false;
        if (d != std::floor(d) || std::abs(d) > 1e6) {
            *error = QStringLiteral("%1: must be a whole number").arg(name(key));
            return false;
        }
        *v = static_cast<int>(d);
        return true;
    }
    bool text(const QString& key, QString* v, QString* error) const
    {
        if (!o_.contains(key))
            return true;
        if (!o_.value(key).isString()) {
            *error = QStringLiteral("%1: must be a string").arg(name(key));
            return false;
        }
        *v = o_.value(key).toString();
        return true;
    }
    bool object(const QString& key, QJsonObject* v, QString* error, bool required = false) const
    {
        if (!o_.contains(key))
            return missing(key, required, error);
        if (!o_.value(key).isObject()) {
            *error = QStringLiteral("%1: must be an object").arg(name(key));
            return false;
        }
        *v = o_.value(key).toObject();
        return true;
    }
    QString name(const QString& key) const { return prefix_.isEmpty() ? key : prefix_ + "." + key; }

private:
    bool missing(const QString& key, bool required, QString* error) const
    {
        if (required)
            *error = QStringLiteral("%1: missing").arg(name(key));
        return !required;
    }
    const QJsonObject& o_;
    QString prefix_;
};

bool readRange(const FieldReader& parent, const QString& key, ParameterRange* r, QString* error)
{
    QJsonObject o;
    if (!parent.object(key, &o, error, true))
        return false;
    FieldReader fields(o, parent.name(key));
    if (!fields.allowOnly({"from", "to", "step"}, error) || !fields.number("from", &r->from, error, true)
        || !fields.number("to", &r->to, error, true) || !fields.number("step", &r->step, error, true))
        return false;
    if (r->step <= 0.0) {
        *error = QStringLiteral("%1: must be greater than 0").arg(fields.name("step"));
        return false;
    }
    if (r->from > r->to + kEps) {
        *error = QStringLiteral("%1: empty range (from %2 > to %3)").arg(parent.name(key)).arg(r->from).arg(r->to);
        return false;
    }
    if (r->values().size() > 10000) {
        *error = QStringLiteral("%1: more than 10000 steps").arg(parent.name(key));
        return false;
    }
    return true;
}

// The ranges themselves must lie inside the limits; the coupled limits (a + |b|, a * f) then
// leave out the grid points they forbid, as the paper's constrained space does.
bool checkRanges(const SweepPlan& p, QString* error)
{
    const RigLimits& l = p.limits;
    auto outside = [&](const QString& field, double v, const QString& limit) {
        *error = QStringLiteral("%1: %2 is outside the limit %3").arg(field).arg(v).arg(limit);
        return false;
    };
    if (p.b.from < -l.b_max_deg - kEps)
        return outside("b_deg.from", p.b.from, QStringLiteral("|b| <= %1 deg").arg(l.b_max_deg));
    if (p.b.to > l.b_max_deg + kEps)
        return outside("b_deg.to", p.b.to, QStringLiteral("|b| <= %1 deg").arg(l.b_max_deg));
    if (p.a.from <= 0.0)
        return outside("a_deg.from", p.a.from, "a > 0 deg");
    if (p.a.to > l.amplitude_sum_max_deg + kEps)
        return outside("a_deg.to", p.a.to, QStringLiteral("a <= %1 deg").arg(l.amplitude_sum_max_deg));
    if (p.f.from <= 0.0)
        return outside("f_Hz.from", p.f.from, "f > 0 Hz");
    if (p.f.to > l.f_max_hz + kEps)
        return outside("f_Hz.to", p.f.to, QStringLiteral("f <= %1 Hz").arg(l.f_max_hz));
    // Three ranges of up to 10000 values each would be 10^12 combinations: enumerating them
    // would hang the reader. 10^5 tests of a few seconds each are already days of tank time.
    const double combinations = static_cast<double>(p.a.values().size()) * static_cast<double>(p.b.values().size())
        * static_cast<double>(p.f.values().size());
    if (combinations > 1e5) {
        *error = QStringLiteral("a_deg, b_deg, f_Hz: %1 combinations of a, b and f, more than 100000 (use larger steps)")
                     .arg(combinations, 0, 'g', 3);
        return false;
    }
    if (p.gridPoints().empty()) {
        *error = QStringLiteral("a_deg, b_deg, f_Hz: no grid point satisfies a <= %1 - |b| and a * f <= %2 deg*Hz")
                     .arg(l.amplitude_sum_max_deg).arg(l.speed_limit_deg_hz);
        return false;
    }
    return true;
}

bool readLimits(const FieldReader& top, const RigLimits& rig, RigLimits* out, QString* error)
{
    *out = rig;
    QJsonObject o;
    if (!top.object("limits", &o, error))
        return false;
    FieldReader fields(o, "limits");
    if (!fields.allowOnly({"b_max_deg", "amplitude_sum_max_deg", "speed_limit_deg_Hz", "f_max_Hz"}, error)
        || !fields.number("b_max_deg", &out->b_max_deg, error)
        || !fields.number("amplitude_sum_max_deg", &out->amplitude_sum_max_deg, error)
        || !fields.number("speed_limit_deg_Hz", &out->speed_limit_deg_hz, error)
        || !fields.number("f_max_Hz", &out->f_max_hz, error))
        return false;
    // A plan may be stricter than the rig, never looser: the rig would refuse its points.
    struct Check { const char* key; double plan, rig; };
    for (const Check& c : {Check{"b_max_deg", out->b_max_deg, rig.b_max_deg},
                           Check{"amplitude_sum_max_deg", out->amplitude_sum_max_deg, rig.amplitude_sum_max_deg},
                           Check{"speed_limit_deg_Hz", out->speed_limit_deg_hz, rig.speed_limit_deg_hz},
                           Check{"f_max_Hz", out->f_max_hz, rig.f_max_hz}}) {
        if (c.plan <= 0.0 || c.plan > c.rig * (1.0 + kEps)) {
            *error = QStringLiteral("limits.%1: %2 is outside the rig's limit (0, %3]").arg(c.key).arg(c.plan).arg(c.rig);
            return false;
        }
    }
    return true;
}

QJsonObject rangeJson(const ParameterRange& r) { return {{"from", r.from}, {"to", r.to}, {"step", r.step}}; }

}  // namespace

std::vector<double> ParameterRange::values() const
{
    std::vector<double> v;
    if (step <= 0.0 || from > to + kEps)
        return v;
    // A huge span or a tiny step makes the count exceed any long, and converting such a double
    // is undefined behaviour: cap it (at most 100001 values are produced anyway).
    const double steps = std::floor((to - from) / step + 1e-7);
    if (!(steps >= 0.0))
        return v;
    const long n = steps < 100000.0 ? static_cast<long>(steps) : 100000;
    for (long i = 0; i <= n; ++i)
        v.push_back(tidy(from + i * step));
    return v;
}

QString strategyName(SweepPlan::Strategy s) { return s == SweepPlan::Strategy::Grid ? "grid" : "adaptive"; }

std::vector<TailWaveform> SweepPlan::gridPoints() const
{
    std::vector<TailWaveform> points;
    const std::vector<double> as = a.values(), bs = b.values(), fs = f.values();
    bool a_up = true, f_up = true;
    for (double bv : bs) {
        std::vector<double> a_order = as;
        if (!a_up)
            std::reverse(a_order.begin(), a_order.end());
        for (double av : a_order) {
            std::vector<double> f_order = fs;
            if (!f_up)
                std::reverse(f_order.begin(), f_order.end());
            bool any = false;
            for (double fv : f_order) {
                const TailWaveform w{av, bv, fv};
                if (limits.allows(w)) {
                    points.push_back(w);
                    any = true;
                }
            }
            if (any && ordering == Ordering::Serpentine)
                f_up = !f_up;
        }
        if (ordering == Ordering::Serpentine)
            a_up = !a_up;
    }
    return points;
}

int SweepPlan::settlingCyclesAt(double f_hz) const
{
    return std::max(settling_cycles, static_cast<int>(std::ceil(min_settling_s * f_hz - 1e-9)));
}

double SweepPlan::testDurationS(const TailWaveform& w) const
{
    if (w.f_hz <= 0.0)
        return 0.0;
    return (settlingCyclesAt(w.f_hz) + cycles_per_test + 0.5) / w.f_hz;
}

QJsonObject SweepPlan::toJson() const
{
    QJsonObject o{{"name", name},
                  {"strategy", strategyName(strategy)},
                  {"a_deg", rangeJson(a)},
                  {"b_deg", rangeJson(b)},
                  {"f_Hz", rangeJson(f)},
                  {"cycles_per_test", cycles_per_test},
                  {"settling_cycles", settling_cycles},
                  {"min_settling_s", min_settling_s},
                  {"ordering", ordering == Ordering::Serpentine ? "serpentine" : "raster"},
                  {"limits", QJsonObject{{"b_max_deg", limits.b_max_deg},
                                         {"amplitude_sum_max_deg", limits.amplitude_sum_max_deg},
                                         {"speed_limit_deg_Hz", limits.speed_limit_deg_hz},
                                         {"f_max_Hz", limits.f_max_hz}}}};
    if (!description.isEmpty())
        o["description"] = description;
    if (strategy == Strategy::Adaptive)
        o["adaptive"] = QJsonObject{{"coarse_f_step_Hz", adaptive.coarse_f_step_hz},
                                    {"refine_half_width_Hz", adaptive.refine_half_width_hz}};
    return o;
}

bool SweepPlan::fromJson(const QJsonObject& json, const RigLimits& rig_limits, SweepPlan* plan, QString* error)
{
    SweepPlan p;
    FieldReader top(json, {});
    if (!top.allowOnly({"name", "description", "strategy", "a_deg", "b_deg", "f_Hz", "cycles_per_test",
                        "settling_cycles", "min_settling_s", "ordering", "limits", "adaptive"},
                       error))
        return false;
    QString strategy = "grid", ordering = "serpentine";
    if (!top.text("name", &p.name, error) || !top.text("description", &p.description, error)
        || !top.text("strategy", &strategy, error) || !top.text("ordering", &ordering, error))
        return false;
    if (strategy != "grid" && strategy != "adaptive") {
        *error = QStringLiteral("strategy: '%1' is neither grid nor adaptive").arg(strategy);
        return false;
    }
    p.strategy = strategy == "grid" ? Strategy::Grid : Strategy::Adaptive;
    if (ordering != "serpentine" && ordering != "raster") {
        *error = QStringLiteral("ordering: '%1' is neither serpentine nor raster").arg(ordering);
        return false;
    }
    p.ordering = ordering == "serpentine" ? Ordering::Serpentine : Ordering::Raster;
    if (!readRange(top, "a_deg", &p.a, error) || !readRange(top, "b_deg", &p.b, error)
        || !readRange(top, "f_Hz", &p.f, error))
        return false;
    if (!top.integer("cycles_per_test", &p.cycles_per_test, error) || !top.integer("settling_cycles", &p.settling_cycles, error)
        || !top.number("min_settling_s", &p.min_settling_s, error))
        return false;
    if (p.cycles_per_test < 1) {
        *error = "cycles_per_test: must be at least 1";
        return false;
    }
    if (p.settling_cycles < 0 || p.min_settling_s < 0.0 || p.min_settling_s > 600.0) {
        *error = p.settling_cycles < 0 ? "settling_cycles: must not be negative" : "min_settling_s: must be in [0, 600] s";
        return false;
    }
    QJsonObject adaptive;
    if (!top.object("adaptive", &adaptive, error))
        return false;
    FieldReader ad(adaptive, "adaptive");
    if (!ad.allowOnly({"coarse_f_step_Hz", "refine_half_width_Hz"}, error)
        || !ad.number("coarse_f_step_Hz", &p.adaptive.coarse_f_step_hz, error)
        || !ad.number("refine_half_width_Hz", &p.adaptive.refine_half_width_hz, error))
        return false;
    if (p.adaptive.coarse_f_step_hz <= 0.0 || p.adaptive.refine_half_width_hz < 0.0) {
        *error = p.adaptive.coarse_f_step_hz <= 0.0 ? QStringLiteral("adaptive.coarse_f_step_Hz: must be greater than 0")
                                                    : QStringLiteral("adaptive.refine_half_width_Hz: must not be negative");
        return false;
    }
    if (!readLimits(top, rig_limits, &p.limits, error) || !checkRanges(p, error))
        return false;
    *plan = p;
    return true;
}

bool SweepPlan::load(const QString& path, const RigLimits& rig_limits, SweepPlan* plan, QString* error)
{
    QJsonObject o;
    if (!loadJsonFile(path, &o, error))
        return false;
    QString why;
    if (!fromJson(o, rig_limits, plan, &why)) {
        *error = path + ": " + why;
        return false;
    }
    return true;
}

bool SweepPlan::save(const QString& path, QString* error) const
{
    return saveJsonFile(path, toJson(), error);
}

QStringList SweepPlan::presetNames() { return {"paper", "adaptive"}; }

bool SweepPlan::preset(const QString& name, const RigLimits& rig_limits, SweepPlan* plan, QString* error)
{
    const char* text = name == "paper" ? builtin_plans::paper : name == "adaptive" ? builtin_plans::adaptive : nullptr;
    if (!text) {
        *error = QStringLiteral("unknown preset '%1' (one of: %2)").arg(name, presetNames().join(", "));
        return false;
    }
    const QJsonObject o = QJsonDocument::fromJson(QByteArray(text)).object();
    QString why;
    if (!fromJson(o, rig_limits, plan, &why)) {
        *error = QStringLiteral("preset %1: %2").arg(name, why);
        return false;
    }
    return true;
}

}  // namespace finlab
