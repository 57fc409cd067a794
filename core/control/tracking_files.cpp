#include "control/tracking_files.h"

#include <QDir>
#include <vector>

#include "control/controller_spec.h"
#include "io/csv_writer.h"
#include "io/json_file.h"

namespace finlab {

QString trackingControlLaw()
{
    return QStringLiteral("parallel, seconds: a = ff + Kp (b r - y) + Ki integral(r - y) dt + Kd s/(Tf s + 1) (c r - y), "
                          "bounded to [0, a_max(b, f)]");
}

void writeTrackingCsvMeta(CsvWriter& csv, const TrackingRunInfo& info, const TrackingConfig& c)
{
    for (auto it = info.rig.begin(); it != info.rig.end(); ++it)
        csv.writeMeta(it.key(), it.value().toVariant().toString());
    const PidGains& g = c.pid.gains;
    csv.writeMeta("controller", info.controller);
    csv.writeMeta("gains", QStringLiteral("Kp %1 deg/N, Ki %2 deg/(N s), Kd %3 deg s/N (%4)")
                               .arg(g.Kp).arg(g.Ki).arg(g.Kd).arg(info.gains_source));
    csv.writeMeta("form", trackingControlLaw());
    csv.writeMeta("reference", c.reference.spec());
    csv.writeMeta("estimator", thrustEstimateName(c.estimate));
    if (c.feedforward)
        csv.writeMeta("feedforward", QStringLiteral("%1, preview %2 s, lag %3 s")
                                         .arg(c.feedforward->description()).arg(c.preview_s).arg(c.ff_lag_s));
    if (c.smith)
        csv.writeMeta("smith_predictor",
                      QStringLiteral("K %1, tau %2 s, L %3 s").arg(c.smith->K).arg(c.smith->tau_s).arg(c.smith->L_s));
}

QString trackingPreRollNote(double pre_roll_s, double a_deg)
{
    return QStringLiteral("%1 s at a = %2 deg before t = 0").arg(pre_roll_s).arg(a_deg);
}

QJsonObject trackingMetricsJson(const TrackingRunInfo& info, const TrackingConfig& c, const TrackingMetrics& m,
                                bool completed)
{
    QJsonObject json = metricsJson(m);
    json.insert("controller", info.controller);
    json.insert("gains", gainsJson(c.pid.gains));
    json.insert("gains_source", info.gains_source);
    json.insert("form", trackingControlLaw());
    json.insert("reference", c.reference.spec());
    json.insert("duration_s", c.duration_s);
    json.insert("b_deg", c.b_deg);
    json.insert("f_Hz", c.f_hz);
    json.insert("estimator", thrustEstimateName(c.estimate));
    json.insert("preview_s", c.preview_s);
    json.insert("ff_lag_s", c.ff_lag_s);
    json.insert("pre_roll_s", info.pre_roll_s);
    json.insert("rig", info.rig);
    json.insert("completed", completed);
    return json;
}

bool saveTrackingRun(const QString& dir, const TrackingRunInfo& info, const TrackingConfig& c,
                     const TrackingJobResult& run, QString* error)
{
    if (!QDir().mkpath(dir)) {
        *error = QStringLiteral("%1: cannot create the folder").arg(dir);
        return false;
    }
    CsvWriter csv;
    if (!csv.open(QDir(dir).filePath("track.csv"), error))
        return false;
    writeTrackingCsvMeta(csv, info, c);
    if (info.pre_roll_s > 0.0 && run.pre_roll_done)
        csv.writeMeta("pre_roll", trackingPreRollNote(info.pre_roll_s, run.pre_roll_a_deg));
    csv.writeHeader(trackingCsvColumns());
    std::vector<double> values;
    for (const TrackingRow& row : run.rows) {
        trackingCsvRow(row, &values);
        csv.writeRow(values);
    }
    if (!csv.close(error))
        return false;
    return saveJsonFile(QDir(dir).filePath("metrics.json"), trackingMetricsJson(info, c, run.metrics, run.completed),
                         error);
}

}  // namespace finlab
