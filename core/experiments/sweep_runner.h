#pragma once
// Runs a sweep test by test, driven by the samples it receives (a SampleConsumer of the
// AcquisitionLoop), so it runs in real time on hardware and in virtual time on the simulator.
//
// One test: command (a, b, f) and tell the rig a new test begins (the simulator reseeds its
// noise from the test's index); let it settle for whole cycles (at least min_settling_s: the
// force lag); average forward and lateral force over cycles_per_test whole cycles, in phase;
// then finish the last cycle at a slightly lower frequency ("trim") so that the next test
// starts at phase 0, with theta = b: no mid-stroke jump, and every test sees the same phase.
//
// Reproducibility: a test's outcome then depends only on its own command and on the test just
// before it (the tank's lag forgets anything earlier within a test). So whenever a run starts
// with tests already done (a resumed session, or after a pause), it first replays the last
// completed tests (kWarmUpTests of them), unrecorded, as a warm-up: the resumed tests equal an
// uninterrupted run's.
//
// Outages: when the rig loses a device it reconnects by itself (a pulled sensor cable, a silent
// servo link; see OutageHandling), run() rides it out like a pause: the test in progress is
// dropped (the rig has stopped the tail), and once samples flow again it is run again after the
// warm-up, so no test is lost or measured twice. It gives up after outagePatienceReads() failed
// reads in a row; a stop (abort) during the wait ends the run at the next failed read, as an
// abort. Who is told of an outage: AcquisitionLoop::setOutageObserver.
//
// No printing: results and progress go out through callbacks (the CLI prints, the GUI plots).
#include <QString>
#include <atomic>
#include <functional>
#include <vector>

#include "experiments/sweep_plan.h"
#include "experiments/sweep_result.h"
#include "experiments/test_design.h"
#include "rig/acquisition.h"
#include "signal/running_stats.h"

namespace finlab {

// What one sample was to the runner, for the samples CSV: the test it belongs to (-1 during a
// warm-up, a pause or before the first test) and whether it entered that test's means.
struct SampleRole {
    qint64 test = -1;
    bool measured = false;
};

struct SweepProgress {
    std::size_t completed = 0;  // tests in the session so far
    std::size_t planned = 0;    // completed + known to come + at most this many chosen later
    double elapsed_s = 0.0;     // tank time of the completed tests
    double remaining_s = 0.0;   // estimated tank time left
    TestResult last;
};

class SweepRunner final : public SampleConsumer {
public:
    enum class State { Starting, WarmUp, Testing, Paused, Finished, Aborted, Failed };

    struct Callbacks {
        // Called on the acquisition thread after each completed test, before the next starts.
        // Returning false (with *error set) stops the run, e.g. when the journal cannot be written.
        std::function<bool(const TestResult&, QString* error)> test_completed;
        std::function<void(const SweepProgress&)> progress;
        // Every sample, after the runner has acted on it.
        std::function<void(const ProcessedSample&, const SampleRole&)> sample;
    };

    // `done`: the tests a resumed session already completed, in order.
    SweepRunner(Rig& rig, SweepPlan plan, const TestDesign& design, std::vector<TestResult> done = {});

    void setCallbacks(Callbacks callbacks) { callbacks_ = std::move(callbacks); }
    void consume(const ProcessedSample& s) override;

    // Thread-safe. Pause centres the tail and drops the test in progress; resume re-runs it
    // (after the warm-up). Abort centres the tail and ends the run.
    void pause() { pause_requested_.store(true); }
    void resume() { pause_requested_.store(false); }
    void abort() { abort_requested_.store(true); }

    State state() const { return state_.load(); }
    bool finished() const;
    // results(), progress() and error() belong to the thread that runs the loop: another thread
    // reads them through the callbacks while a run is going, directly once run() has returned.
    const std::vector<TestResult>& results() const { return results_; }
    const QString& error() const { return error_; }
    SweepProgress progress() const;
    // Outages ridden out so far (each drops at most the one test in progress).
    quint64 interruptions() const { return interruptions_; }
    void setOutagePatienceReads(int reads) { outage_patience_reads_ = reads; }
    int outagePatienceReads() const { return outage_patience_reads_; }
    // Estimated tank time of the whole design from here (before start: the total).
    double estimatedTimeLeftS() const;

    // Drives `loop` until the design is complete, abort() (or *stop, also while an outage is
    // waited out) or a failure. The tail is centred at the end in every case. False with *error
    // set on a device failure, a refused command or a failing callback.
    bool run(AcquisitionLoop& loop, QString* error, const std::atomic<bool>* stop = nullptr);

private:
    struct Active {
        TailWaveform w;
        quint64 index = 0;
        bool warm_up = false;
        bool started = false;  // the rig has applied w
        double p0 = 0.0;       // phase at the test's first sample
        double t_begin = 0.0;  // start of the transition into this test
        int settle_cycles = 0;
        bool trimming = false;
        TailWaveform trim;
        double trim_target = 0.0;  // absolute phase the next test starts at
        RunningStats forward, lateral;
    };

    void handle(const ProcessedSample& s, SampleRole* role);
    void startNext(bool warm_up, double t_begin);
    // Completed tests replayed (unrecorded) before a resumed run's first new test: the force
    // lag forgets a test within a few settling periods; three leave no trace of the history.
    static constexpr std::size_t kWarmUpTests = 3;
    std::size_t warm_ups_left_ = 0;
    bool command(const TailWaveform& w, quint64 index, bool warm_up, double t_begin);
    void endMeasurement(const ProcessedSample& s);
    void fail(const QString& why);
    void interrupt();  // a device outage: drop the test in progress, run it again later

    Rig& rig_;
    SweepPlan plan_;
    const TestDesign& design_;
    std::vector<TestResult> results_;
    Callbacks callbacks_;
    Active active_;
    bool has_active_ = false;
    std::atomic<State> state_{State::Starting};
    std::atomic<bool> pause_requested_{false};
    std::atomic<bool> abort_requested_{false};
    QString error_;
    double dt_;
    quint64 interruptions_ = 0;
    int outage_patience_reads_ = OutageHandling::kDefaultPatienceReads;
};

}  // namespace finlab
