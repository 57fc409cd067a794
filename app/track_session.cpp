#include "track_session.h"

#include <QDir>
#include <QElapsedTimer>

#include "command_line.h"
#include "command_rig.h"
#include "control/tracking_files.h"
#include "io/csv_writer.h"
#include "io/json_file.h"

namespace finlab::cli {

bool prepareTrack(TrackRequest* req, QString* message)
{
    TrackingConfig& c = req->config;
    const ControllerSpec& spec = req->controller;
    const std::shared_ptr<const Feedforward> model_ff = c.feedforward;
    if (spec.feedforward && !model_ff) {
        *message = QStringLiteral("--controller %1 needs the static model for its feedforward: give --model STATIC.json").arg(spec.name);
        return false;
    }
    if (!spec.feedforward)
        c.feedforward.reset();
    if (spec.smith && !req->fopdt) {
        *message = QStringLiteral("--controller %1 needs the FOPDT model for its predictor: give --fopdt FOPDT.json").arg(spec.name);
        return false;
    }
    if (spec.smith)
        c.smith = req->fopdt;

    PidGains g;
    if (req->gains) {
        g = *req->gains;
        req->gains_source = "--gains";
    } else if (spec.preset) {
        g = *spec.preset;
        req->gains_source = "paper";
    } else if (req->fopdt && spec.smith) {
        g = smithGains(*req->fopdt, spec.type, -1.0);
        req->gains_source = "imc on the delay-free FOPDT";
    } else if (req->fopdt) {
        TuningResult r;
        if (!tune(*req->fopdt, req->rule, spec.type, {}, &r, message)) {
            *message = "--fopdt: " + *message;
            return false;
        }
        g = r.gains;
        c.pid.Tf_s = r.Tf_s;
        req->gains_source = tuningRuleName(req->rule) + " on the FOPDT";
    } else if (const auto paper = paperGainsFor(spec)) {
        g = *paper;
        req->gains_source = "paper";
    } else {
        *message = QStringLiteral("--gains: give Kp,Ki,Kd for %1, or --fopdt to tune them").arg(spec.name);
        return false;
    }
    if (spec.type == ControllerType::P && (g.Ki != 0.0 || g.Kd != 0.0)) {
        *message = QStringLiteral("--gains: a %1 controller takes Kp only (Ki = %2, Kd = %3)").arg(spec.name).arg(g.Ki).arg(g.Kd);
        return false;
    }
    if (spec.type == ControllerType::PI && g.Kd != 0.0) {
        *message = QStringLiteral("--gains: a %1 controller has no D term (Kd = %2)").arg(spec.name).arg(g.Kd);
        return false;
    }
    c.pid.gains = g;

    const QString why = referenceOutOfReach(c, model_ff.get(), req->fopdt ? &*req->fopdt : nullptr);
    if (!why.isEmpty()) {
        *message = "--" + why;
        return false;
    }
    return true;
}

int runTrackSession(const TrackRequest& req, const QString& dir, TrackOutcome* outcome, bool quiet)
{
    const QString cmd = "track";
    QString message;
    if (!QDir().mkpath(dir))
        return fail(cmd, QStringLiteral("%1: cannot create the folder").arg(dir), kRuntimeFailure);
    CommandRig device(cmd, req.rig);
    // A device lost in the tare is waited out; one lost while tracking ends the run.
    const OutageHandling tare_wait = tareOutageWait(cmd);
    if (const int failed = device.open(req.tare_s, &tare_wait); failed != kOk)
        return failed;
    Rig& rig = device.rig();
    AcquisitionLoop& loop = device.loop();

    const TrackingConfig& c = req.config;
    const PidGains& g = c.pid.gains;
    const TrackingRunInfo info{rig.metadata(), req.controller.name, req.gains_source, req.pre_roll_s};
    CsvWriter csv;
    const QString csv_path = QDir(dir).filePath("track.csv");
    if (!csv.open(csv_path, &message))
        return device.abort(message);
    writeTrackingCsvMeta(csv, info, c);

    QElapsedTimer wall;
    wall.start();
    TrackingJobResult run;
    runTracking(rig, loop, c, req.pre_roll_s, &csv, [] { return stopRequested().load(); }, &run);
    if (req.pre_roll_s > 0.0 && c.feedforward && !run.pre_roll_done && !run.interrupted)
        return device.abort(run.error);
    const bool ok = run.device_ok;
    const bool interrupted = run.interrupted;
    message = run.error;
    rig.close();
    QString csv_error;
    const bool csv_ok = csv.close(&csv_error);
    const TrackingMetrics m = run.metrics;
    outcome->metrics = m;

    if (!saveJsonFile(QDir(dir).filePath("metrics.json"), trackingMetricsJson(info, c, m, run.completed), &message))
        return fail(cmd, message, kRuntimeFailure);
    if (!csv_ok)
        return fail(cmd, csv_error, kRuntimeFailure);
    if (!ok)
        return fail(cmd, message + QStringLiteral(" (the samples so far are in %1)").arg(csv_path), kRuntimeFailure);
    if (run.runner_failed)
        return fail(cmd, run.error, kRuntimeFailure);
    if (interrupted)
        return fail(cmd, QStringLiteral("interrupted; the tail is centred and the samples so far are in %1").arg(csv_path),
                    kRuntimeFailure);
    outcome->completed = true;
    if (!quiet) {
        out() << req.controller.name << " (Kp " << g.Kp << ", Ki " << g.Ki << ", Kd " << g.Kd << "; " << req.gains_source
              << ") on " << c.reference.spec() << " for " << c.duration_s << " s in " << wall.elapsed() << " ms" << Qt::endl;
        out() << "rmse " << QString::number(m.rmse_N, 'f', 4) << " N, iae " << QString::number(m.iae_Ns, 'f', 4)
              << " N s, max |error| after the first cycle " << QString::number(m.max_abs_error_N, 'f', 4)
              << " N, saturated " << QString::number(m.saturated_s, 'f', 2) << " s" << Qt::endl;
        out() << "wrote " << csv_path << " and " << QDir(dir).filePath("metrics.json") << Qt::endl;
    }
    return kOk;
}

}  // namespace finlab::cli
