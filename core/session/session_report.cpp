#include "session/session_report.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <algorithm>
#include <cmath>
#include <map>

#include "experiments/sweep_session.h"
#include "io/csv_table.h"
#include "plot/decimation.h"
#include "rig/sim/fin_preset.h"
#include "signal/running_stats.h"

namespace finlab {

namespace {

QString num(double v, int decimals = 4)
{
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

QString jsonText(const QJsonValue& v)
{
    if (v.isObject())
        return QString::fromUtf8(QJsonDocument(v.toObject()).toJson(QJsonDocument::Compact));
    if (v.isArray())
        return QString::fromUtf8(QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact));
    if (v.isDouble())
        return QString::number(v.toDouble());
    if (v.isBool())
        return v.toBool() ? QStringLiteral("yes") : QStringLiteral("no");
    return v.toString();
}

QString durationText(double s)
{
    if (!std::isfinite(s))
        return QStringLiteral("–");
    if (s < 120.0)
        return QStringLiteral("%1 s").arg(s, 0, 'f', 1);
    const long whole = std::lround(s);
    return QStringLiteral("%1:%2:%3 (%4 s)")
        .arg(whole / 3600)
        .arg((whole / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(whole % 60, 2, 10, QLatin1Char('0'))
        .arg(s, 0, 'f', 0);
}

void addFacts(const SessionInfo& info, SessionReport* r)
{
    const FinPreset* preset = findFinPreset(info.fin);
    r->facts = {{"Kind", sessionKindName(info.kind)},
                {"Status", sessionStatusName(info.status)},
                {"Started (UTC)", info.started.isValid() ? info.started.toUTC().toString("yyyy-MM-dd HH:mm:ss") : "–"},
                {"Rig", info.rig},
                {"Fin", preset ? QStringLiteral("%1 (%2)").arg(preset->label, info.fin) : info.fin},
                {"Folder", info.dir}};
    if (info.kind == SessionKind::Sweep)
        r->facts.push_back({"Tests", info.planned_tests > 0 ? QStringLiteral("%1 of %2").arg(info.tests).arg(info.planned_tests)
                                                            : QString::number(info.tests)});
    else
        r->facts.push_back({"Duration", durationText(info.duration_s)});
    for (auto it = info.rig_metadata.begin(); it != info.rig_metadata.end(); ++it)
        if (it.key() != QLatin1String("rig") && it.key() != QLatin1String("fin"))
            r->facts.push_back({"rig." + it.key(), jsonText(it.value())});
    if (info.kind != SessionKind::Tracking)
        for (auto it = info.parameters.begin(); it != info.parameters.end(); ++it)
            r->facts.push_back({(info.kind == SessionKind::Sweep ? "plan." : "parameters.") + it.key(), jsonText(it.value())});
}

ChartSeries trace(const CsvTable& t, const QString& column, const QString& label)
{
    const auto& x = t.values("t_s");
    const auto& y = t.values(column);
    const double x0 = x.empty() ? 0.0 : x.front();
    const double x1 = x.empty() ? 1.0 : x.back();
    ChartSeries s{label, {}, {}, {}};
    // No line across a tare or an outage the recording went through.
    for (const QList<QPointF>& run : decimateInRuns(x, y, 0, x.size(), x0, x1, kReportTraceColumns, kSampleGapS)) {
        if (!s.x.empty())
            s.run_starts.push_back(s.x.size());
        for (const QPointF& p : run) {
            s.x.push_back(p.x());
            s.y.push_back(p.y());
        }
    }
    return s;
}

// A line chart of the given columns over t_s; nothing when none of them is in the table.
void addTraceChart(const CsvTable& t, const QString& title, const QString& y_title,
                   const std::vector<std::pair<QString, QString>>& columns, SessionReport* r)
{
    ChartData c;
    c.title = title;
    c.x_title = "t (s)";
    c.y_title = y_title;
    for (const auto& [column, label] : columns)
        if (t.column(column) >= 0)
            c.series.push_back(trace(t, column, label));
    if (!c.series.empty())
        r->charts.push_back(c);
}

void addStatsTable(const CsvTable& t, const QString& title, SessionReport* r)
{
    ReportTable table{title, {"signal", "mean", "sd", "min", "max", "samples"}, {}};
    for (const QString& column : t.columns) {
        if (column == QLatin1String("t_s"))
            continue;
        RunningStats s;
        for (double v : t.values(column))
            if (std::isfinite(v))
                s.add(v);
        if (s.count() > 0)
            table.rows.push_back({column, num(s.mean()), num(s.sd()), num(s.min()), num(s.max()), QString::number(s.count())});
    }
    r->tables.push_back(table);
}

bool addSamples(const SessionInfo& info, SessionReport* r, QString* error)
{
    CsvTable t;
    if (!CsvTable::read(info.dataPath(), &t, error))
        return false;
    if (t.column("t_s") < 0) {
        *error = QStringLiteral("%1: no t_s column").arg(info.dataPath());
        return false;
    }
    addTraceChart(t, "Forward and lateral force", "force (N)",
                  {{"forward_N", "forward"}, {"lateral_N", "lateral"}, {"forward_cycle_N", "forward, cycle mean"},
                   {"lateral_cycle_N", "lateral, cycle mean"}},
                  r);
    addTraceChart(t, "Force magnitude (cycle mean)", "force (N)", {{"magnitude_cycle_N", "magnitude"}}, r);
    addTraceChart(t, "Force angle (cycle mean)", "angle (deg)", {{"angle_cycle_deg", "angle"}}, r);
    addTraceChart(t, "Tail", "deg", {{"a_deg", "a"}, {"b_deg", "b"}}, r);
    addStatsTable(t, "Signals", r);
    return true;
}

bool addSweep(const SessionInfo& info, SessionReport* r, QString* error)
{
    std::vector<TestResult> results;
    if (info.tests > 0 && !SweepSession::readJournal(QDir(info.dir).filePath("journal.jsonl"), &results, error))
        return false;
    if (results.empty()) {
        r->tables.push_back({"Tests", {"note"}, {{"no test completed"}}});
        return true;
    }
    const SweepSummary s = analyseSweep(results);
    const TestResult& b = s.best;
    r->tables.push_back({"Best regime",
                         {"a (deg)", "b (deg)", "f (Hz)", "forward (N)", "lateral (N)", "magnitude (N)", "angle (deg)"},
                         {{num(b.waveform.a_deg, 1), num(b.waveform.b_deg, 1), num(b.waveform.f_hz, 2), num(b.forward_N),
                           num(b.lateral_N), num(b.magnitude_N), num(b.angle_deg, 1)}}});
    ReportTable summary{"Summary", {"item", "value"}, {}};
    summary.rows.push_back({"tests", QString::number(s.tests)});
    summary.rows.push_back({"share of regimes pushing backwards", QStringLiteral("%1 %").arg(100.0 * s.negative_share, 0, 'f', 1)});
    if (s.controllable) {
        const ControllableRange& c = *s.controllable;
        summary.rows.push_back({"controllable at f (Hz)", num(c.f_hz, 2)});
        summary.rows.push_back({"controllable a (deg)", QStringLiteral("%1 … %2").arg(num(c.a_min_deg, 1), num(c.a_max_deg, 1))});
        summary.rows.push_back({"forward slope (N/deg)", num(c.slope_N_per_deg, 5)});
        summary.rows.push_back({"side force follows b", c.side_follows_b ? (*c.side_follows_b ? "yes" : "no") : "not tested"});
        summary.rows.push_back({"controllable band f (Hz)", QStringLiteral("%1 … %2").arg(num(s.band_f_min_hz, 2), num(s.band_f_max_hz, 2))});
    } else {
        summary.rows.push_back({"controllable range", "none found"});
    }
    r->tables.push_back(summary);

    // Forward force against f, one line per amplitude, at the offset of the best regime.
    std::map<double, std::vector<std::pair<double, double>>> by_a;
    for (const TestResult& t : results)
        if (std::abs(t.waveform.b_deg - b.waveform.b_deg) < 1e-6)
            by_a[t.waveform.a_deg].push_back({t.waveform.f_hz, t.forward_N});
    ChartData c;
    c.title = QStringLiteral("Mean forward force against f at b = %1 deg").arg(b.waveform.b_deg);
    c.x_title = "f (Hz)";
    c.y_title = "forward force (N)";
    c.markers = true;
    for (auto& [a, points] : by_a) {
        std::sort(points.begin(), points.end());
        ChartSeries series{QStringLiteral("a = %1°").arg(a), {}, {}, {}};
        for (const auto& [f, force] : points) {
            series.x.push_back(f);
            series.y.push_back(force);
        }
        c.series.push_back(series);
    }
    r->charts.push_back(c);

    ReportTable tests{"Tests", {"#", "a (deg)", "b (deg)", "f (Hz)", "forward (N)", "lateral (N)", "forward sd", "lateral sd", "cycles"}, {}};
    for (const TestResult& t : results)
        tests.rows.push_back({QString::number(t.index + 1), num(t.waveform.a_deg, 1), num(t.waveform.b_deg, 1),
                              num(t.waveform.f_hz, 2), num(t.forward_N), num(t.lateral_N), num(t.forward_sd_N),
                              num(t.lateral_sd_N), QString::number(t.cycles)});
    r->tables.push_back(tests);
    return true;
}

bool addTracking(const SessionInfo& info, SessionReport* r, QString* error)
{
    ReportTable metrics{"Tracking", {"item", "value"}, {}};
    for (auto it = info.parameters.begin(); it != info.parameters.end(); ++it)
        if (it.key() != QLatin1String("rig"))
            metrics.rows.push_back({it.key(), jsonText(it.value())});
    r->tables.push_back(metrics);
    CsvTable t;
    if (!CsvTable::read(info.dataPath(), &t, error))
        return false;
    addTraceChart(t, "Reference and measured force", "force (N)",
                  {{"reference_N", "reference"}, {"forward_cycle_N", "measured (cycle mean)"}, {"estimate_N", "estimate"}}, r);
    addTraceChart(t, "Commanded amplitude", "deg", {{"a_deg", "a"}, {"ff_deg", "feedforward"}, {"fb_deg", "feedback"}}, r);
    return true;
}

}  // namespace

bool buildSessionReport(const SessionInfo& info, SessionReport* report, QString* error)
{
    *report = SessionReport{};
    const FinPreset* preset = findFinPreset(info.fin);
    report->title = QStringLiteral("FinLab %1 session — %2").arg(sessionKindName(info.kind), preset ? preset->label : info.fin);
    addFacts(info, report);
    report->notes = info.notes;
    switch (info.kind) {
    case SessionKind::Sweep: return addSweep(info, report, error);
    case SessionKind::Tracking: return addTracking(info, report, error);
    default: return addSamples(info, report, error);
    }
}

}  // namespace finlab
