#include "experiments/sweep_result.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <map>

namespace finlab {

namespace {

bool same(double x, double y) { return std::abs(x - y) < 1e-6; }

struct LineFit {
    double slope = 0.0;
    double r = 0.0;  // Pearson correlation
};

// Least-squares line through (x, y): a handful of points, so the two-pass textbook form.
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y)
{
    const double n = static_cast<double>(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) { mx += x[i] / n; my += y[i] / n; }
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    LineFit fit;
    fit.slope = sxx > 0 ? sxy / sxx : 0.0;
    fit.r = sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
    return fit;
}

// Standard error of a test's forward mean. The sample sd includes the periodic ripple, which
// whole-cycle averaging removes exactly, so this overstates the noise: a tolerant yardstick.
double standardError(const TestResult& r)
{
    return r.samples > 1 ? r.forward_sd_N / std::sqrt(static_cast<double>(r.samples)) : 0.0;
}

}  // namespace

QJsonObject TestResult::toJson() const
{
    return {{"test", static_cast<qint64>(index)}, {"a_deg", waveform.a_deg}, {"b_deg", waveform.b_deg},
            {"f_Hz", waveform.f_hz}, {"forward_N", forward_N}, {"lateral_N", lateral_N},
            {"forward_sd_N", forward_sd_N}, {"lateral_sd_N", lateral_sd_N}, {"magnitude_N", magnitude_N},
            {"angle_deg", angle_deg}, {"cycles", cycles}, {"samples", static_cast<qint64>(samples)},
            {"duration_s", duration_s}};
}

bool TestResult::fromJson(const QJsonObject& o, TestResult* r)
{
    for (const char* key : {"test", "a_deg", "b_deg", "f_Hz", "forward_N", "lateral_N", "forward_sd_N",
                            "lateral_sd_N", "magnitude_N", "angle_deg", "cycles", "samples", "duration_s"})
        if (!o.value(key).isDouble())
            return false;
    r->index = static_cast<quint64>(o.value("test").toInteger());
    r->waveform = {o.value("a_deg").toDouble(), o.value("b_deg").toDouble(), o.value("f_Hz").toDouble()};
    r->forward_N = o.value("forward_N").toDouble();
    r->lateral_N = o.value("lateral_N").toDouble();
    r->forward_sd_N = o.value("forward_sd_N").toDouble();
    r->lateral_sd_N = o.value("lateral_sd_N").toDouble();
    r->magnitude_N = o.value("magnitude_N").toDouble();
    r->angle_deg = o.value("angle_deg").toDouble();
    r->cycles = o.value("cycles").toInt();
    r->samples = static_cast<quint64>(o.value("samples").toInteger());
    r->duration_s = o.value("duration_s").toDouble();
    return true;
}

QStringList resultCsvColumns()
{
    return {"test", "a_deg", "b_deg", "f_Hz", "forward_N", "lateral_N", "forward_sd_N", "lateral_sd_N",
            "magnitude_N", "angle_deg", "cycles", "samples"};
}

std::vector<double> resultCsvRow(const TestResult& r)
{
    return {static_cast<double>(r.index), r.waveform.a_deg, r.waveform.b_deg, r.waveform.f_hz, r.forward_N,
            r.lateral_N, r.forward_sd_N, r.lateral_sd_N, r.magnitude_N, r.angle_deg,
            static_cast<double>(r.cycles), static_cast<double>(r.samples)};
}

std::optional<ControllableRange> controllableAt(const std::vector<TestResult>& results, double f_hz)
{
    std::vector<const TestResult*> at_f;
    for (const TestResult& r : results)
        if (same(r.waveform.f_hz, f_hz))
            at_f.push_back(&r);
    if (at_f.empty())
        return std::nullopt;
    // The amplitude sweep at the offset closest to 0 (the best-thrust direction).
    double b0 = at_f.front()->waveform.b_deg;
    for (const TestResult* r : at_f)
        if (std::abs(r->waveform.b_deg) < std::abs(b0))
            b0 = r->waveform.b_deg;
    std::map<double, const TestResult*> by_a;
    for (const TestResult* r : at_f)
        if (same(r->waveform.b_deg, b0))
            by_a[r->waveform.a_deg] = r;
    if (by_a.size() < 3)
        return std::nullopt;
    std::vector<const TestResult*> line;
    for (const auto& [a, r] : by_a)
        line.push_back(r);
    std::size_t top = 0;
    for (std::size_t i = 1; i < line.size(); ++i)
        if (line[i]->forward_N > line[top]->forward_N)
            top = i;
    const double top_force = line[top]->forward_N;
    if (top_force <= 0.0)
        return std::nullopt;
    // Walk down from the top while the force stays positive, clear of the onset, and rising
    // (within two standard errors of the difference: noise must not cut the range).
    std::size_t low = top;
    while (low > 0) {
        const TestResult& lo = *line[low - 1];
        const TestResult& hi = *line[low];
        const double tolerance = 2.0 * std::hypot(standardError(lo), standardError(hi));
        if (lo.forward_N <= 0.0 || lo.forward_N < kOnsetShare * top_force || lo.forward_N > hi.forward_N + tolerance)
            break;
        --low;
    }
    if (top - low + 1 < 3)
        return std::nullopt;

    ControllableRange c;
    c.f_hz = line[top]->waveform.f_hz;
    c.a_min_deg = line[low]->waveform.a_deg;
    c.a_max_deg = line[top]->waveform.a_deg;
    c.forward_at_max_N = top_force;
    std::vector<double> xs, ys;
    for (std::size_t i = low; i <= top; ++i) {
        xs.push_back(line[i]->waveform.a_deg);
        ys.push_back(line[i]->forward_N);
    }
    const LineFit fit = fitLine(xs, ys);
    c.slope_N_per_deg = fit.slope;
    if (fit.slope <= 0.0)
        return std::nullopt;

    // Side force follows b: at each amplitude of the range with three or more offsets, the
    // correlation of lateral force with b; all of one sign and strong on average.
    std::map<double, std::pair<std::vector<double>, std::vector<double>>> by_a_b;
    for (const TestResult* r : at_f)
        if (r->waveform.a_deg >= c.a_min_deg - 1e-6 && r->waveform.a_deg <= c.a_max_deg + 1e-6) {
            by_a_b[r->waveform.a_deg].first.push_back(r->waveform.b_deg);
            by_a_b[r->waveform.a_deg].second.push_back(r->lateral_N);
        }
    double sum = 0.0;
    int groups = 0, positive = 0;
    for (const auto& [a, xy] : by_a_b) {
        if (xy.first.size() < 3)
            continue;
        const double r = fitLine(xy.first, xy.second).r;
        sum += r;
        positive += r > 0 ? 1 : 0;
        ++groups;
    }
    if (groups > 0) {
        c.side_correlation = sum / groups;
        c.side_follows_b = (positive == 0 || positive == groups) && std::abs(c.side_correlation) >= kSideCorrelationMin;
        if (!*c.side_follows_b)
            return std::nullopt;
    }
    return c;
}

SweepSummary analyseSweep(const std::vector<TestResult>& results)
{
    SweepSummary s;
    s.tests = results.size();
    if (results.empty())
        return s;
    std::size_t negative = 0;
    s.best = results.front();
    std::vector<double> fs;
    for (const TestResult& r : results) {
        s.experiment_time_s += r.duration_s;
        if (r.forward_N < 0.0)
            ++negative;
        if (r.forward_N > s.best.forward_N)
            s.best = r;
        if (std::none_of(fs.begin(), fs.end(), [&](double f) { return same(f, r.waveform.f_hz); }))
            fs.push_back(r.waveform.f_hz);
    }
    s.negative_share = static_cast<double>(negative) / static_cast<double>(results.size());
    std::sort(fs.begin(), fs.end());
    std::vector<std::optional<ControllableRange>> per_f;
    for (double f : fs) {
        per_f.push_back(controllableAt(results, f));
        if (per_f.back())
            s.ranges.push_back(*per_f.back());
    }
    std::size_t best = fs.size();
    for (std::size_t i = 0; i < fs.size(); ++i)
        if (per_f[i] && (best == fs.size() || per_f[i]->forward_at_max_N > per_f[best]->forward_at_max_N))
            best = i;
    if (best < fs.size()) {
        s.controllable = per_f[best];
        // The band: the qualifying frequencies next to the best one among those tested.
        std::size_t lo = best, hi = best;
        while (lo > 0 && per_f[lo - 1]) --lo;
        while (hi + 1 < fs.size() && per_f[hi + 1]) ++hi;
        s.band_f_min_hz = fs[lo];
        s.band_f_max_hz = fs[hi];
    }
    return s;
}

QJsonObject SweepSummary::toJson() const
{
    QJsonObject o{{"tests", static_cast<qint64>(tests)},
                  {"best", QJsonObject{{"a_deg", best.waveform.a_deg}, {"b_deg", best.waveform.b_deg},
                                       {"f_Hz", best.waveform.f_hz}, {"forward_N", best.forward_N},
                                       {"lateral_N", best.lateral_N}, {"test", static_cast<qint64>(best.index)}}},
                  {"negative_share", negative_share},
                  {"experiment_time_s", experiment_time_s}};
    if (controllable) {
        QJsonObject c{{"f_Hz", controllable->f_hz}, {"a_min_deg", controllable->a_min_deg},
                      {"a_max_deg", controllable->a_max_deg}, {"slope_N_per_deg", controllable->slope_N_per_deg},
                      {"band_f_min_Hz", band_f_min_hz}, {"band_f_max_Hz", band_f_max_hz}};
        if (controllable->side_follows_b) {
            c["side_follows_b"] = *controllable->side_follows_b;
            c["side_correlation"] = controllable->side_correlation;
        }
        o["controllable"] = c;
    } else {
        o["controllable"] = QJsonValue::Null;
    }
    QJsonArray ranges;
    for (const ControllableRange& r : this->ranges)
        ranges.append(QJsonObject{{"f_Hz", r.f_hz}, {"a_min_deg", r.a_min_deg}, {"a_max_deg", r.a_max_deg},
                                  {"forward_at_max_N", r.forward_at_max_N}});
    o["controllable_ranges"] = ranges;
    return o;
}

}  // namespace finlab
