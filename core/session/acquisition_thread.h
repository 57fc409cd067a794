#pragma once
// The thread that reads the rig off the GUI thread: AcquisitionLoop -> pipeline -> batches of
// ProcessedSample handed to `deliver` about every 20 ms (from this thread; the receiver queues
// them to its own). Tare and speed changes are requested from any thread and carried out here,
// between reads, so the rig is only ever read from this one thread.
//
// Experiments (a sweep, a step test, a tracking run) are jobs run on this thread: a job drives
// the loop itself, as the headless commands do, and every sample it reads still reaches
// `deliver`, so the plots, the history and a recording see the experiment as it happens.
#include <QThread>
#include <atomic>
#include <functional>
#include <mutex>

#include "rig/acquisition.h"

namespace finlab {

class SimRig;

class AcquisitionThread final : public QThread {
public:
    using Deliver = std::function<void(std::vector<ProcessedSample> batch, StreamHealth health)>;
    using TareDone = std::function<void(bool ok, TareOffsets tare, QString error)>;
    using Failed = std::function<void(QString error)>;
    // Runs on this thread until it is done or `stop` becomes true; false with *error set when it
    // failed. The tail is centred after every job.
    using Job = std::function<bool(AcquisitionLoop& loop, const std::atomic<bool>& stop, QString* error)>;
    using JobDone = std::function<void(bool ok, QString error)>;
    // The rig lost a device it reconnects by itself (lost = true; the rig has stopped the tail),
    // or samples flow again (lost = false), for every outage ridden out, during an experiment
    // too (AcquisitionLoop::setOutageObserver). Called on this thread.
    using OutageNotice = std::function<void(bool lost, QString message, StreamHealth health)>;
    // Outside experiments, an outage is waited out for this many failed reads (1 s each) before
    // the session fails; an experiment job handles outages its own way.
    static constexpr int kOutagePatienceReads = OutageHandling::kDefaultPatienceReads;

    AcquisitionThread(Rig& rig, ForceMapping mapping, Deliver deliver, TareDone tare_done, Failed failed);
    ~AcquisitionThread() override;

    // Before start(): without it, an outage fails the session at once.
    void setOutageNotice(OutageNotice notice) { outage_notice_ = std::move(notice); }
    void requestStop();
    void requestTare(double seconds) { tare_s_ = seconds; }
    // Simulator only: the new real-time factor, applied on this thread.
    void requestSimSpeed(double speed) { sim_speed_ = speed; }
    // Queues a job; false when one is already queued or running. `done` is called on this thread.
    bool requestJob(Job job, JobDone done);
    // Asks the running (or queued) job to end; `done` is still called.
    void requestJobStop() { job_stop_ = true; }
    bool jobActive() const { return job_active_; }

protected:
    void run() override;

private:
    class BatchTap;
    void runPendingJob(BatchTap& tap);

    Rig& rig_;
    SimRig* sim_;
    AcquisitionPipeline pipeline_;
    AcquisitionLoop loop_;
    Deliver deliver_;
    TareDone tare_done_;
    Failed failed_;
    OutageNotice outage_notice_;
    std::atomic<bool> stop_{false};
    std::atomic<double> tare_s_{0.0};
    std::atomic<double> sim_speed_{-1.0};
    std::mutex job_mutex_;
    Job job_;
    JobDone job_done_;
    std::atomic<bool> job_active_{false};
    std::atomic<bool> job_stop_{false};
};

}  // namespace finlab
