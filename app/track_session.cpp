#include "track_session.h"

#include <QDir>
#include <QElapsedTimer>

#include "command_line.h"
#include "command_rig.h"
#include "control/tracking_job.h"
#include "io/csv_writer.h"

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
    if (const int failed = device.open(req.tare_s); failed != kOk)
        return failed;
    Rig& rig = device.rig();
    AcquisitionLoop& loop = device.loop();

    const TrackingConfig& c = req.config;
    const PidGains& g = c.pid.gains;
    const QString form = "parallel, seconds: a = ff + Kp (b r - y) + Ki integral(r - y) dt + Kd s/(Tf s + 1) (c r - y), "
                         "bounded to [0, a_max(b, f)]";
    CsvWriter csv;
    const QString csv_path = QDir(dir).filePath("track.csv");
    if (!csv.open(csv_path, &message))
        return device.abort(message);
    const QJsonObject rig_meta = rig.metadata();
    for (auto it = rig_meta.begin(); it != rig_meta.end(); ++it)
        csv.writeMeta(it.key(), it.value().toVariant().toString());
    csv.writeMeta("controller", req.controller.name);
    csv.writeMeta("gains", QStringLiteral("Kp %1 deg/N, Ki %2 deg/(N s), Kd %3 deg s/N (%4)")
                               .arg(g.Kp).arg(g.Ki).arg(g.Kd).arg(req.gains_source));
    csv.writeMeta("form", form);
    csv.writeMeta("reference", c.reference.spec());
    csv.writeMeta("estimator", thrustEstimateName(c.estimate));
    if (c.feedforward)
        csv.writeMeta("feedforward", QStringLiteral("%1, preview %2 s, lag %3 s").arg(c.feedforward->description()).arg(c.preview_s).arg(c.ff_lag_s));
    if (c.smith)
        csv.writeMeta("smith_predictor", QStringLiteral("K %1, tau %2 s, L %3 s").arg(c.smith->K).arg(c.smith->tau_s).arg(c.smith->L_s));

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

    QJsonObject json = metricsJson(m);
    json.insert("controller", req.controller.name);
    json.insert("gains", gainsJson(g));
    json.insert("gains_source", req.gains_source);
    json.insert("form", form);
    json.insert("reference", c.reference.spec());
    json.insert("duration_s", c.duration_s);
    json.insert("b_deg", c.b_deg);
    json.insert("f_Hz", c.f_hz);
    json.insert("estimator", thrustEstimateName(c.estimate));
    json.insert("preview_s", c.preview_s);
    json.insert("ff_lag_s", c.ff_lag_s);
    json.insert("pre_roll_s", req.pre_roll_s);
    json.insert("rig", rig_meta);
    json.insert("completed", run.completed);
    if (!writeJsonFile(QDir(dir).filePath("metrics.json"), json, &message))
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
