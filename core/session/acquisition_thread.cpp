#include "session/acquisition_thread.h"

#include <QElapsedTimer>

#include "rig/sim/sim_rig.h"

namespace finlab {

namespace {
constexpr qint64 kBatchMs = 20;       // hand-over period: well above the GUI's 30 Hz refresh
constexpr std::size_t kMaxBatch = 20000;  // virtual time produces samples faster than that
}  // namespace

// Collects every sample the loop produces, whoever drives it, and hands the batch over about
// every kBatchMs.
class AcquisitionThread::BatchTap final : public SampleConsumer {
public:
    BatchTap(Rig& rig, const Deliver& deliver) : rig_(rig), deliver_(deliver) { since_delivery_.start(); }
    void consume(const ProcessedSample& s) override
    {
        batch_.push_back(s);
        if (due())
            flush();
    }
    bool due() const { return batch_.size() >= kMaxBatch || since_delivery_.elapsed() >= kBatchMs; }
    void flush()
    {
        if (!batch_.empty())
            deliver_(std::move(batch_), rig_.health());
        batch_.clear();
        since_delivery_.restart();
    }

private:
    Rig& rig_;
    const Deliver& deliver_;
    std::vector<ProcessedSample> batch_;
    QElapsedTimer since_delivery_;
};

AcquisitionThread::AcquisitionThread(Rig& rig, ForceMapping mapping, Deliver deliver, TareDone tare_done,
                                     Failed failed)
    : rig_(rig), sim_(dynamic_cast<SimRig*>(&rig)), pipeline_(mapping), loop_(rig_, pipeline_),
      deliver_(std::move(deliver)), tare_done_(std::move(tare_done)), failed_(std::move(failed))
{
}

AcquisitionThread::~AcquisitionThread()
{
    requestStop();
    wait();
}

void AcquisitionThread::requestStop()
{
    stop_ = true;
    job_stop_ = true;
}

bool AcquisitionThread::requestJob(Job job, JobDone done)
{
    std::lock_guard<std::mutex> lock(job_mutex_);
    if (job_active_ || stop_)
        return false;
    job_ = std::move(job);
    job_done_ = std::move(done);
    job_stop_ = false;
    job_active_ = true;
    return true;
}

void AcquisitionThread::runPendingJob(BatchTap& tap)
{
    Job job;
    JobDone done;
    {
        std::lock_guard<std::mutex> lock(job_mutex_);
        job = std::move(job_);
        done = std::move(job_done_);
        job_ = nullptr;
        job_done_ = nullptr;
    }
    QString error;
    loop_.setOutageHandling({});  // a job rides outages out only if it says how (a sweep does)
    const bool ok = job(loop_, job_stop_, &error);
    rig_.centre();
    tap.flush();
    job = nullptr;  // what it holds (a session's files, its folder's lock) goes before its owner hears the end
    job_active_ = false;
    if (done)
        done(ok, ok ? QString() : error);
}

void AcquisitionThread::run()
{
    BatchTap tap(rig_, deliver_);
    loop_.addConsumer(&tap);
    // The live view waits a lost sensor or a silent servo link out: the rig has stopped the
    // tail, the operator is told, and when samples return the history goes on (the tail stays
    // centred until told to flap). Disconnecting ends the wait.
    // Every outage the loop rides out is told, the live view's and an experiment's alike (a
    // sweep rides them out with its own handling); the samples before it reach the history first.
    OutageHandling live_outage;
    if (outage_notice_) {
        live_outage.patience_reads = kOutagePatienceReads;
        live_outage.stop = &stop_;
        loop_.setOutageObserver([&](bool lost, const QString& why) {
            if (lost)
                tap.flush();
            outage_notice_(lost, why, rig_.health());
        });
    }
    QString error;
    bool failed = false;
    while (!stop_) {
        const double speed = sim_speed_.exchange(-1.0);
        if (speed >= 0.0 && sim_)
            sim_->setSpeed(speed);
        const double tare_s = tare_s_.exchange(0.0);
        if (tare_s > 0.0) {
            tap.flush();
            // A sensor lost (or a servo link gone silent) in the middle of a tare is waited out
            // like any other outage, and the tare starts again once samples flow: a blink of the
            // cable while taring does not end the connection. The samples read meanwhile reach
            // the history.
            const bool ok = loop_.tareRidingOut(tare_s, live_outage, AcquisitionLoop::kTareAttempts, &error, [&] { tap.flush(); });
            if (!ok && stop_)
                break;  // disconnected while waiting for the rig: not a failure
            tare_done_(ok, pipeline_.tare(), ok ? QString() : error);
            if (!ok) {
                failed = true;
                break;
            }
        }
        if (job_active_) {
            runPendingJob(tap);
            continue;
        }
        loop_.setOutageHandling(live_outage);  // again after each job: a job may install its own
        const bool ok = loop_.runUntil(
            [&](const ProcessedSample&) {
                return stop_ || tare_s_ > 0.0 || sim_speed_ >= 0.0 || job_active_;
            },
            &error);
        if (!ok && stop_)
            break;  // disconnected while waiting for the rig: not a failure
        if (!ok) {
            failed = true;
            break;
        }
    }
    // Every way out: the samples read are delivered, the tail is centred on a failure, and a job
    // queued meanwhile (e.g. during an outage) hears that it never ran.
    tap.flush();
    loop_.removeConsumer(&tap);
    loop_.setOutageHandling({});
    loop_.setOutageObserver({});  // it refers to this frame's tap
    if (failed)
        rig_.centre();
    if (job_active_) {  // queued but never started: its owner still hears the end
        JobDone done;
        {
            std::lock_guard<std::mutex> lock(job_mutex_);
            done = std::move(job_done_);
            job_ = nullptr;
        }
        job_active_ = false;
        if (done)
            done(false, failed ? error : QStringLiteral("acquisition stopped"));
    }
    if (failed)
        failed_(error);
}

}  // namespace finlab
