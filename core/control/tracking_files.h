#pragma once
// The files of one tracking run: DIR/track.csv (metadata lines, the column header, one row per
// sample) and DIR/metrics.json. `finlab track --out DIR` writes them as it runs; the tuning
// panel saves a run it kept. The Sessions browser and `finlab report` read them as a tracking
// session, whichever wrote them.
#include <QJsonObject>
#include <QString>

#include "control/tracking_job.h"

namespace finlab {

class CsvWriter;

// What the files say about a run besides its rows and its TrackingConfig.
struct TrackingRunInfo {
    QJsonObject rig;       // Rig::metadata() of the rig it ran on
    QString controller;    // "pi", "ff-pi", "smith-pi", ...
    QString gains_source;  // "simc on the FOPDT", "paper", "--gains", "set by hand", ...
    double pre_roll_s = 0.0;
};

// The control law the gains are given for.
QString trackingControlLaw();
// track.csv's metadata lines, before the rows (TrackingRunner::setCsv writes the header).
void writeTrackingCsvMeta(CsvWriter& csv, const TrackingRunInfo& info, const TrackingConfig& c);
// The "pre_roll" metadata line's value, written after a pre-roll at `a_deg`.
QString trackingPreRollNote(double pre_roll_s, double a_deg);
// metrics.json's content.
QJsonObject trackingMetricsJson(const TrackingRunInfo& info, const TrackingConfig& c, const TrackingMetrics& m,
                                bool completed);

// Both files of a run that has ended, into `dir` (created if needed; files of the same names in
// it are replaced). A run that was stopped is saved as such ("completed": false).
bool saveTrackingRun(const QString& dir, const TrackingRunInfo& info, const TrackingConfig& c,
                     const TrackingJobResult& run, QString* error);

}  // namespace finlab
