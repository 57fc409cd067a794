// finlab track: closed-loop force tracking on a rig (feedforward + P/PI/PID, optionally a Smith
// predictor), recording the reference, the cycle-averaged force and the command.
#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonObject>
#include <cmath>

#include "command_line.h"
#include "commands.h"
#include "control/controller_spec.h"
#include "output_claim.h"
#include "rig/acquisition.h"
#include "rig/pipeline.h"
#include "rig_options.h"
#include "track_session.h"

namespace finlab::cli {

namespace {
bool parseGains(const QString& text, PidGains* g, QString* message)
{
    const QStringList parts = text.split(',');
    if (parts.isEmpty() || parts.size() > 3) {
        *message = QStringLiteral("--gains: give Kp[,Ki[,Kd]], not '%1'").arg(text);
        return false;
    }
    double v[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < parts.size(); ++i) {
        bool ok = false;
        v[i] = parts[i].trimmed().toDouble(&ok);
        if (!ok) {
            *message = QStringLiteral("--gains: '%1' is not a number").arg(parts[i]);
            return false;
        }
    }
    *g = {v[0], v[1], v[2]};
    const QString why = g->check();
    if (!why.isEmpty()) {
        *message = "--gains: " + why;
        return false;
    }
    return true;
}
}  // namespace

int runTrack(const QStringList& args)
{
    const QString cmd = "track";
    QCommandLineParser p;
    RigOptions::addTo(p);
    p.addOption({"controller", "Controller: " + controllerSpecNames().join(", ") + " (default ff-pi).", "NAME", "ff-pi"});
    p.addOption({"gains", "Kp,Ki,Kd in deg/N, deg/(N s), deg s/N (parallel form). Default: tuned from --fopdt with "
                          "--rule, else the paper's gains for p, pi, ff-p, ff-pi.", "KP,KI,KD"});
    p.addOption({"model", "Static model JSON (finlab fit) for the feedforward of ff-* controllers.", "STATIC.json"});
    p.addOption({"fopdt", "FOPDT JSON (finlab fit-step): tunes gains, drives smith-*, bounds the reference.", "FOPDT.json"});
    p.addOption({"rule", "Tuning rule when gains come from --fopdt: " + tuningRuleNames().join(", ") + " (default simc).",
                 "RULE", "simc"});
    p.addOption({"reference", "half-sine:min=N,max=N,period=S | step:to=N[,from=N,at=S] | ramp:from=N,to=N,duration=S[,at=S] | csv:FILE.",
                 "SPEC"});
    p.addOption({"duration", "Tracking time in s.", "S"});
    p.addOption({"out", "Output folder: track.csv and metrics.json.", "DIR"});
    p.addOption({"b", "Tail offset b in deg (default 0).", "DEG"});
    p.addOption({"f", "Flapping frequency in Hz (default 1.4).", "HZ"});
    p.addOption({"period", "Control period in s (default 0: every sample).", "S"});
    p.addOption({"estimator", "Thrust the loop closes on: cycle (the full-cycle mean, default) or half-cycle.", "NAME"});
    p.addOption({"preview", "Feedforward looks this far ahead on the reference, s, or 'fopdt' for L (default 0).", "S"});
    p.addOption({"ff-lag", "Lag inverted by the feedforward, s, or 'fopdt' for tau (default 0).", "S"});
    p.addOption({"anti-windup", "back-calculation (default) or clamping.", "NAME"});
    p.addOption({"tt", "Back-calculation tracking time in s (default Ti, sqrt(Ti Td) with D).", "S"});
    p.addOption({"weights", "Setpoint weights b,c on the P and D terms (default 1,0).", "B,C"});
    p.addOption({"tare", "Seconds of still tail for the tare before tracking (default 2).", "S"});
    p.addOption({"pre-roll", "Seconds of flapping at the feedforward's amplitude for r(0) before tracking (default 0).", "S"});
    p.addOption({"auto", "Simulated rig only: identify the models, tune, track with the best candidate and with the "
                         "paper's FF-PI; DIR/auto, DIR/paper_ff_pi, DIR/comparison.json."});
    int code = 0;
    if (!parseOrExit(p, args, cmd,
                     "Track a forward-force reference in closed loop: the tail amplitude a is the command, b and f\n"
                     "are held. PID in parallel form, seconds: u = ff + Kp (b r - y) + Ki integral(r - y) dt + Kd d/dt(c r - y).",
                     &code))
        return code;

    RigOptions rig_options;
    QString message = rig_options.readFrom(p);
    if (!message.isEmpty())
        return fail(cmd, message, kBadInput);
    TrackRequest req;
    req.rig = rig_options;
    if (!numberOption(p, "duration", &req.config.duration_s, &message) || !numberOption(p, "b", &req.config.b_deg, &message)
        || !numberOption(p, "f", &req.config.f_hz, &message) || !numberOption(p, "period", &req.config.control_period_s, &message)
        || !numberOption(p, "tt", &req.config.pid.Tt_s, &message) || !numberOption(p, "tare", &req.tare_s, &message)
        || !numberOption(p, "pre-roll", &req.pre_roll_s, &message))
        return fail(cmd, message, kBadInput);
    if (!p.isSet("reference"))
        return fail(cmd, "--reference: give the force reference (e.g. half-sine:min=0.2,max=0.45,period=10)", kBadInput);
    if (!p.isSet("duration") || req.config.duration_s <= 0.0 || req.config.duration_s > kMaxRunSeconds)
        return fail(cmd, QStringLiteral("--duration: give a tracking time greater than 0 s and at most %1 s (a week)")
                             .arg(kMaxRunSeconds), kBadInput);
    if (!p.isSet("out"))
        return fail(cmd, "--out: give the output folder", kBadInput);
    // Checked here first so that a used folder is named before the other options; checked
    // again, under the folder's lock, just before the run.
    if (const QString in_use = sessionFolderInUse(p.value("out")); !in_use.isEmpty())
        return fail(cmd, in_use, kBadInput);
    if (req.config.control_period_s < 0.0 || req.config.pid.Tt_s < 0.0 || req.tare_s < 0.0 || req.pre_roll_s < 0.0)
        return fail(cmd, "--period, --tt, --tare and --pre-roll must not be negative", kBadInput);
    if (req.tare_s > kMaxTareSeconds || req.pre_roll_s > kMaxRunSeconds)
        return fail(cmd, QStringLiteral("--tare: give at most %1 s; --pre-roll at most %2 s").arg(kMaxTareSeconds).arg(kMaxRunSeconds),
                    kBadInput);
    req.config.limits = rig_options.limits();
    if (req.config.f_hz <= 0.0)
        return fail(cmd, QStringLiteral("--f: %1 Hz must be greater than 0").arg(req.config.f_hz), kBadInput);
    message = req.config.limits.check({0.0, req.config.b_deg, req.config.f_hz});
    if (!message.isEmpty())
        return fail(cmd, message, kBadInput);
    if (!ForceReference::parse(p.value("reference"), &req.config.reference, &message))
        return fail(cmd, message, kBadInput);
    if (p.isSet("estimator") && !parseThrustEstimate(p.value("estimator"), &req.config.estimate))
        return fail(cmd, QStringLiteral("--estimator: '%1' is neither cycle nor half-cycle").arg(p.value("estimator")), kBadInput);
    if (p.isSet("anti-windup")) {
        const QString aw = p.value("anti-windup");
        if (aw == "back-calculation") req.config.pid.anti_windup = AntiWindup::BackCalculation;
        else if (aw == "clamping") req.config.pid.anti_windup = AntiWindup::Clamping;
        else return fail(cmd, QStringLiteral("--anti-windup: '%1' is neither back-calculation nor clamping").arg(aw), kBadInput);
    }
    if (p.isSet("weights")) {
        const QStringList w = p.value("weights").split(',');
        bool ok1 = false, ok2 = w.size() == 2;
        req.config.pid.setpoint_weight_b = w.value(0).toDouble(&ok1);
        if (ok2) req.config.pid.setpoint_weight_c = w.value(1).toDouble(&ok2);
        if (!ok1 || !ok2 || !std::isfinite(req.config.pid.setpoint_weight_b) || !std::isfinite(req.config.pid.setpoint_weight_c))
            return fail(cmd, QStringLiteral("--weights: give b,c as two numbers, not '%1'").arg(p.value("weights")), kBadInput);
    }
    if (!parseTuningRule(p.value("rule"), &req.rule))
        return fail(cmd, QStringLiteral("--rule: unknown rule '%1' (one of: %2)").arg(p.value("rule"), tuningRuleNames().join(", ")), kBadInput);

    if (p.isSet("auto")) {
        if (!rig_options.spec.simulated)
            return fail(cmd, "--auto runs on the simulated rig only (--rig sim)", kBadInput);
        if (req.config.reference.minOver(req.config.duration_s) < 0.0)
            return fail(cmd, "--reference goes below 0 N: the loop pushes forward", kBadInput);
        OutputLock out_lock;  // DIR.lock, held to the end of the run
        if (const QString why = claimSessionFolder(p.value("out"), &out_lock, &code); !why.isEmpty())
            return fail(cmd, why, code);
        return runTrackAuto(req, p.value("out"));
    }
    if (!rig_options.spec.drivesTail())
        return fail(cmd, "--rig: tracking drives the tail: add servo:PORT", kBadInput);
    if (!parseControllerSpec(p.value("controller"), &req.controller, &message))
        return fail(cmd, message, kBadInput);
    if (p.isSet("fopdt")) {
        FopdtPlant m;
        if (!FopdtPlant::readJson(p.value("fopdt"), &m, &message))
            return fail(cmd, "--fopdt: " + message, kBadInput);
        req.fopdt = m;
    }
    if (p.isSet("model")) {
        auto ff = StaticModelFeedforward::load(p.value("model"), req.config.limits, &message);
        if (!ff)
            return fail(cmd, "--model: " + message, kBadInput);
        req.config.feedforward = ff;
    }
    if (p.isSet("gains") && !parseGains(p.value("gains"), &req.gains.emplace(), &message))
        return fail(cmd, message, kBadInput);
    for (auto [name, field, fallback] : {std::tuple{"preview", &req.config.preview_s, 0}, std::tuple{"ff-lag", &req.config.ff_lag_s, 1}}) {
        if (!p.isSet(name))
            continue;
        if (p.value(name) == "fopdt") {
            if (!req.fopdt)
                return fail(cmd, QStringLiteral("--%1 fopdt: give the model with --fopdt").arg(QLatin1String(name)), kBadInput);
            *field = fallback == 0 ? req.fopdt->L_s : req.fopdt->tau_s;
        } else if (!numberOption(p, name, field, &message)) {
            return fail(cmd, message, kBadInput);
        } else if (*field < 0.0) {
            return fail(cmd, QStringLiteral("--%1: must not be negative").arg(QLatin1String(name)), kBadInput);
        }
    }
    if (!prepareTrack(&req, &message))
        return fail(cmd, message, kBadInput);
    OutputLock out_lock;  // DIR.lock, held to the end of the run
    if (const QString why = claimSessionFolder(p.value("out"), &out_lock, &code); !why.isEmpty())
        return fail(cmd, why, code);
    TrackOutcome outcome;
    code = runTrackSession(req, p.value("out"), &outcome);
    return code;
}

}  // namespace finlab::cli
