#pragma once
// One run of a sweep session on an acquisition loop: tare, the samples CSV, the runner, the
// journal line of every completed test and the summary when the design is complete. `finlab
// sweep` runs it on its own loop; the GUI hands it to RigSession::startExperiment, so both write
// a session the other can resume.
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "experiments/sweep_plan.h"
#include "experiments/sweep_runner.h"
#include "experiments/sweep_session.h"
#include "experiments/test_design.h"
#include "rig/acquisition.h"

namespace finlab {

struct SweepJobOptions {
    double tare_s = 2.0;         // still tail averaged before the first test (0: keep the loop's tare)
    bool record_samples = true;  // samples.csv (samples.N.csv for a resumed part)
    bool resumed = false;        // written into the samples CSV's parameters
    // Failed reads (1 s each) a lost device is waited out for, during the tare (which is then
    // taken again, up to AcquisitionLoop::kTareAttempts tares) and during the tests.
    int outage_patience_reads = OutageHandling::kDefaultPatienceReads;
};

class SweepJob {
public:
    enum class Outcome { NotRun, Completed, Interrupted, Failed };

    // Called on the loop's thread. `started` once the runner knows what is left (before the first
    // test), then as the runner reports.
    struct Callbacks {
        std::function<void(const SweepProgress&)> started;
        std::function<void(const TestResult&)> test_completed;  // after its journal line is on disk
        std::function<void(const SweepProgress&)> progress;
        std::function<void(const ProcessedSample&, const SampleRole&)> sample;
    };

    // `session` is created or resumed by the caller and outlives the run.
    SweepJob(SweepSession& session, SweepPlan plan, SweepJobOptions options = {});

    void setCallbacks(Callbacks callbacks) { callbacks_ = std::move(callbacks); }
    // Thread-safe: pause centres the tail and drops the test in progress; resume re-runs it.
    void pause() { pause_requested_.store(true); }
    void resume() { pause_requested_.store(false); }
    bool isPaused() const { return pause_requested_.load(); }

    // Drives `loop` until the design is complete, *stop, or a failure; the tail is centred at the
    // end. False with *error on a device, command or I/O failure (the completed tests are kept).
    // An interrupted run returns true with outcome() Interrupted; a completed run writes
    // summary.json. The session is closed in every case. Outages are ridden out (see
    // SweepJobOptions) and told through the loop's outage observer.
    bool run(AcquisitionLoop& loop, const std::atomic<bool>* stop, QString* error);

    // After run() has returned.
    Outcome outcome() const { return outcome_; }
    const SweepSummary& summary() const { return summary_; }
    const SweepPlan& plan() const { return plan_; }
    const TestDesign& design() const { return *design_; }

private:
    bool finish(Outcome outcome, const QString& why, QString* error);

    SweepSession& session_;
    SweepPlan plan_;
    SweepJobOptions options_;
    std::unique_ptr<TestDesign> design_;
    Callbacks callbacks_;
    std::atomic<bool> pause_requested_{false};
    Outcome outcome_ = Outcome::NotRun;
    SweepSummary summary_;
};

}  // namespace finlab
