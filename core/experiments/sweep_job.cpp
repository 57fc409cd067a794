#include "experiments/sweep_job.h"

#include <QDir>
#include <cmath>

#include "experiments/sample_recorder.h"

namespace finlab {

SweepJob::SweepJob(SweepSession& session, SweepPlan plan, SweepJobOptions options)
    : session_(session), plan_(std::move(plan)), options_(options), design_(makeDesign(plan_))
{
}

bool SweepJob::finish(Outcome outcome, const QString& why, QString* error)
{
    outcome_ = outcome;
    QString ignored;
    session_.close(&ignored);
    if (outcome == Outcome::Failed) {
        *error = why;
        return false;
    }
    return true;
}

bool SweepJob::run(AcquisitionLoop& loop, const std::atomic<bool>* stop, QString* error)
{
    Rig& rig = loop.rig();
    QString message;
    if (options_.tare_s > 0.0) {
        // A device lost during the tare is waited out as during the tests; the tare is then taken
        // again from its start.
        if (!loop.tareWaitingOut(options_.tare_s, options_.outage_patience_reads, stop, &message)) {
            rig.centre();
            if (stop && stop->load())
                return finish(Outcome::Interrupted, {}, error);  // stopped in the tare or while it waited
            return finish(Outcome::Failed, message, error);
        }
    }

    SampleCsvWriter samples;
    std::unique_ptr<SampleRecorder> recorder;
    if (options_.record_samples) {
        const SampleCsvHeader header{rig.metadata(), loop.pipeline().mapping(), loop.pipeline().tare(),
                                     QJsonObject{{"plan", plan_.name},
                                                 {"session", QDir(session_.dir()).absolutePath()},
                                                 {"resumed", options_.resumed}}};
        const QStringList extra{"test", "measured"};
        if (!samples.open(session_.samplesPath(), header, extra, &message)) {
            rig.centre();
            return finish(Outcome::Failed, message, error);
        }
        recorder = std::make_unique<SampleRecorder>(samples, rig.sampleRateHz(), extra);
    }

    SweepRunner runner(rig, plan_, *design_, session_.completed());
    runner.setOutagePatienceReads(options_.outage_patience_reads);
    if (callbacks_.started)
        callbacks_.started(runner.progress());
    bool paused = false;
    runner.setCallbacks({[&](const TestResult& r, QString* why) {
                             // The samples of a completed test reach the disk before its journal line.
                             if (!((!recorder || recorder->flush(why)) && session_.append(r, why)))
                                 return false;
                             if (callbacks_.test_completed)
                                 callbacks_.test_completed(r);
                             return true;
                         },
                         [&](const SweepProgress& p) {
                             if (callbacks_.progress)
                                 callbacks_.progress(p);
                         },
                         [&](const ProcessedSample& s, const SampleRole& role) {
                             if (recorder)
                                 recorder->record(s, {role.test < 0 ? NAN : static_cast<double>(role.test),
                                                      role.measured ? 1.0 : 0.0});
                             const bool want = pause_requested_.load();
                             if (want != paused) {
                                 paused = want;
                                 paused ? runner.pause() : runner.resume();
                             }
                             if (callbacks_.sample)
                                 callbacks_.sample(s, role);
                         }});
    const bool ok = runner.run(loop, &message, stop);
    rig.centre();
    QString io_error;
    const bool samples_ok = !recorder || samples.close(&io_error);
    if (!ok)
        return finish(Outcome::Failed,
                      message + QStringLiteral(" (%1 tests kept in %2)").arg(session_.completed().size()).arg(session_.dir()),
                      error);
    if (!samples_ok)
        return finish(Outcome::Failed, io_error, error);
    if (runner.state() == SweepRunner::State::Aborted)
        return finish(Outcome::Interrupted, {}, error);
    summary_ = analyseSweep(session_.completed());
    if (!session_.writeSummary(summary_, &message))
        return finish(Outcome::Failed, message, error);
    return finish(Outcome::Completed, {}, error);
}

}  // namespace finlab
