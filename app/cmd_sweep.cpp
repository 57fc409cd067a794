// finlab sweep: run a plan of (a, b, f) tests as a resumable session and summarise the map.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <cmath>

#include "command_line.h"
#include "commands.h"
#include "experiment_cli.h"
#include "experiments/session_metadata.h"
#include "experiments/sweep_job.h"
#include "experiments/sweep_plan.h"
#include "experiments/sweep_session.h"
#include "output_claim.h"
#include "rig/pipeline.h"

namespace finlab::cli {

namespace {

bool loadPlan(const QString& which, const RigLimits& limits, SweepPlan* plan, QString* error)
{
    if (SweepPlan::presetNames().contains(which))
        return SweepPlan::preset(which, limits, plan, error);
    if (!which.endsWith(".json", Qt::CaseInsensitive) && !QFileInfo::exists(which)) {
        *error = QStringLiteral("--plan: '%1' is neither a preset (%2) nor a JSON file")
                     .arg(which, SweepPlan::presetNames().join(", "));
        return false;
    }
    return SweepPlan::load(which, limits, plan, error);
}

void printSummary(const SweepSummary& s)
{
    out() << "tests: " << s.tests << ", tank time " << formatDuration(s.experiment_time_s) << Qt::endl;
    out() << "best regime: a = " << s.best.waveform.a_deg << " deg, b = " << s.best.waveform.b_deg
          << " deg, f = " << s.best.waveform.f_hz << " Hz: forward " << QString::number(s.best.forward_N, 'f', 4)
          << " N" << Qt::endl;
    out() << "negative forward force: " << QString::number(100.0 * s.negative_share, 'f', 1) << " % of the regimes"
          << Qt::endl;
    if (s.controllable) {
        const ControllableRange& c = *s.controllable;
        out() << "controllable: f = " << c.f_hz << " Hz (band " << s.band_f_min_hz << ".." << s.band_f_max_hz
              << " Hz), a from " << c.a_min_deg << " to " << c.a_max_deg << " deg, slope "
              << QString::number(c.slope_N_per_deg, 'f', 4) << " N/deg, side force follows b: "
              << (c.side_follows_b ? (*c.side_follows_b ? "yes" : "no") : "not tested");
        if (c.side_follows_b)
            out() << " (r = " << QString::number(c.side_correlation, 'f', 3) << ")";
        out() << Qt::endl;
    } else {
        out() << "controllable: no frequency qualifies" << Qt::endl;
    }
}

}  // namespace

int runSweep(const QStringList& args)
{
    const QString cmd = "sweep";
    QCommandLineParser p;
    RigOptions::addTo(p);
    p.addOption({"plan", "paper, adaptive, or a plan JSON file.", "PLAN"});
    p.addOption({"out", "Session folder (metadata.json, journal.jsonl, results.csv, samples.csv, summary.json).", "DIR"});
    p.addOption({"resume", "Continue the session in --out where it stopped."});
    p.addOption({"no-samples", "Do not write the samples CSV (results and journal only)."});
    p.addOption({"tare", "Seconds of still tail averaged for the tare before the first test (default 2).", "S"});
    p.addOption({"sim-speed", "Simulator only: run at this many times real time (default 0: virtual time).", "X"});
    p.addOption({"save-plan", "Write the plan as JSON to this file (e.g. to edit a preset) and exit.", "FILE.json"});
    int code = 0;
    if (!parseOrExit(p, args, cmd,
                     "Run a sweep of (a, b, f) tests: settle, average forward and side force over whole cycles,\n"
                     "journal each test. A killed run continues with --resume, losing and repeating nothing.",
                     &code))
        return code;

    RigOptions rig_options;
    QString message = rig_options.readFrom(p);
    if (!message.isEmpty())
        return fail(cmd, message, kBadInput);
    double tare_s = 2.0;
    if (!numberOption(p, "tare", &tare_s, &message) || !numberOption(p, "sim-speed", &rig_options.sim_speed, &message))
        return fail(cmd, message, kBadInput);
    if (tare_s < 0.0 || tare_s > kMaxTareSeconds)
        return fail(cmd, QStringLiteral("--tare: give 0 to %1 s").arg(kMaxTareSeconds), kBadInput);
    if (rig_options.sim_speed < 0.0)
        return fail(cmd, "--sim-speed: must not be negative", kBadInput);
    const bool resume = p.isSet("resume");
    if (!p.isSet("out") && !p.isSet("save-plan"))
        return fail(cmd, "--out: give the session folder", kBadInput);
    const QString dir = p.value("out");

    SweepSession session;
    SweepPlan plan;
    OutputLock out_lock;  // DIR.lock, held to the end of the run
    if (resume) {
        // A folder that is not there has no session to resume; resume() below says so.
        if (QFileInfo(dir).isDir())
            if (const QString taken = claimOutput(&out_lock, dir, OutputLock::Kind::Folder); !taken.isEmpty())
                return fail(cmd, taken, kBadInput);
        // A finished sweep has nothing to run: no rig, and nothing written (resume() would record
        // the resume in metadata.json and rewrite results.csv).
        if (SweepSession::isComplete(dir)) {
            std::vector<TestResult> done;
            if (!SweepSession::readJournal(QDir(dir).filePath("journal.jsonl"), &done, &message))
                return fail(cmd, message, kRuntimeFailure);
            out() << "the sweep in " << dir << " is complete (" << done.size()
                  << " tests): nothing to resume; its results are in " << QDir(dir).filePath("results.csv") << Qt::endl;
            return kOk;
        }
        if (!session.resume(dir, &message))
            return fail(cmd, message, QFileInfo::exists(dir) ? kRuntimeFailure : kBadInput);
        message = rigOptionsFromJson(session.metadata().value("rig_options").toObject(), p, &rig_options);
        if (!message.isEmpty())
            return fail(cmd, message, kBadInput);
        if (!SweepPlan::fromJson(session.metadata().value("plan").toObject(), rig_options.limits(), &plan, &message))
            return fail(cmd, dir + "/metadata.json: plan: " + message, kBadInput);
        if (p.isSet("plan")) {
            SweepPlan given;
            if (!loadPlan(p.value("plan"), rig_options.limits(), &given, &message))
                return fail(cmd, message, kBadInput);
            if (given.toJson() != plan.toJson())
                return fail(cmd, "--plan: differs from the plan the session in " + dir + " was started with", kBadInput);
        }
    } else {
        if (!p.isSet("plan"))
            return fail(cmd, "--plan: give paper, adaptive or a plan JSON file", kBadInput);
        if (!loadPlan(p.value("plan"), rig_options.limits(), &plan, &message))
            return fail(cmd, message, kBadInput);
        if (p.isSet("save-plan")) {
            if (!plan.save(p.value("save-plan"), &message))
                return fail(cmd, message, kRuntimeFailure);
            out() << "plan " << plan.name << " written to " << p.value("save-plan") << Qt::endl;
            return kOk;
        }
    }

    if (!rig_options.spec.drivesTail())
        return fail(cmd, "--rig: a sweep drives the tail: add servo:PORT", kBadInput);
    std::unique_ptr<Rig> rig = rig_options.makeRig(&message);
    if (!rig)
        return fail(cmd, message, kRuntimeFailure);
    if (!resume) {
        // A sweep's own session can be resumed; any other is never written over.
        auto in_use = [](const QString& folder) {
            if (QFile::exists(QDir(folder).filePath("journal.jsonl")))
                return "--out: " + folder + " already holds a session (continue it with --resume)";
            return sessionFolderInUse(folder);
        };
        if (const QString why = claimSessionFolder(dir, &out_lock, &code, in_use); !why.isEmpty())
            return fail(cmd, why, code);
        const QJsonObject metadata = sweepSessionMetadata(rig->metadata(), rigOptionsJson(rig_options), plan, tare_s);
        if (!session.create(dir, metadata, &message))
            return fail(cmd, message, kRuntimeFailure);
    } else {
        tare_s = session.metadata().value("tare_s").toDouble(tare_s);
    }

    installStopSignals();
    if (!rig->open(&message))
        return fail(cmd, message, kRuntimeFailure);
    AcquisitionPipeline pipeline(rig_options.mapping);
    AcquisitionLoop loop(*rig, pipeline);
    SweepJob job(session, plan, {tare_s, !p.isSet("no-samples"), resume});
    std::size_t every = 1;
    bool taring = tare_s > 0.0;  // until the runner starts
    SweepJob::Callbacks callbacks;
    callbacks.started = [&](const SweepProgress& start) {
        taring = false;
        out() << (resume ? "resuming " : "starting ") << "plan " << plan.name << " (" << strategyName(plan.strategy)
              << ") in " << dir << ": " << start.completed << " tests done, " << (start.planned - start.completed)
              << (plan.strategy == SweepPlan::Strategy::Adaptive ? " at most" : "") << " to go, estimated tank time "
              << formatDuration(start.remaining_s) << Qt::endl;
        every = std::max<std::size_t>(1, start.planned / 20);
    };
    callbacks.progress = [&](const SweepProgress& pr) {
        if (pr.completed % every != 0 && pr.completed != pr.planned)
            return;
        const TestResult& r = pr.last;
        out() << "test " << pr.completed << "/" << pr.planned << ": a " << r.waveform.a_deg << " b " << r.waveform.b_deg
              << " f " << r.waveform.f_hz << " -> forward " << QString::number(r.forward_N, 'f', 4) << " N, lateral "
              << QString::number(r.lateral_N, 'f', 4) << " N; tank time " << formatDuration(pr.elapsed_s) << ", about "
              << formatDuration(pr.remaining_s) << " left" << Qt::endl;
    };
    job.setCallbacks(callbacks);
    // A lost sensor or a silent servo link is waited out, in the tare as in the tests.
    const int patience_s = SweepJobOptions{}.outage_patience_reads;  // the loop reads with a 1 s timeout
    loop.setOutageObserver([&](bool lost, const QString& why) {
        if (lost)
            err() << "finlab sweep: " << why << "; waiting up to " << patience_s << " s for it to return"
                  << (taring ? " (during the tare)" : "; the test in progress will be run again") << Qt::endl;
        else
            err() << "finlab sweep: samples flow again; " << (taring ? "taring again" : "running the interrupted test again")
                  << Qt::endl;
    });
    QElapsedTimer wall;
    wall.start();
    const bool ok = job.run(loop, &stopRequested(), &message);
    rig->close();  // centres the tail
    if (!ok)
        return fail(cmd, message, kRuntimeFailure);
    if (job.outcome() == SweepJob::Outcome::Interrupted) {
        err() << "finlab sweep: interrupted after " << session.completed().size() << " tests; the tail is centred; "
              << "continue with: finlab sweep --out " << dir << " --resume" << Qt::endl;
        return kRuntimeFailure;
    }
    const SweepSummary& summary = job.summary();
    out() << "completed in " << wall.elapsed() << " ms of wall time; results in " << session.filePath("results.csv")
          << Qt::endl;
    printSummary(summary);
    return kOk;
}

}  // namespace finlab::cli
