#pragma once
// The acquisition loop: read the rig, run each sample through the pipeline, hand it to the
// consumers. Consumers are event-driven (recorder, runner, controller): they act on the samples
// they receive and may command the rig, so the same code runs in real time on hardware and in
// virtual time on the simulator.
#include <QString>
#include <atomic>
#include <functional>
#include <vector>

#include "rig/pipeline.h"
#include "rig/rig.h"

namespace finlab {

class SampleConsumer {
public:
    virtual ~SampleConsumer() = default;
    virtual void consume(const ProcessedSample& s) = 0;
};

// What runUntil does when a read fails because the rig lost a device it reconnects by itself
// (the sensor lost, the servo link silent: StreamHealth::connected / servo_alive). By default
// nothing: the run fails, as on any device error. When samples flow again the loop restarts the
// pipeline's cycle means itself, before `recovered`: no cycle mean spans an outage.
struct OutageHandling {
    // Failed reads in a row tolerated while the device is out (0: fail at once). With the
    // loop's 1 s read timeout, kDefaultPatienceReads is two minutes on hardware.
    static constexpr int kDefaultPatienceReads = 120;
    int patience_reads = 0;
    // The outage was noticed (the rig has commanded the tail to stop). `why` is the rig's error.
    std::function<void(const QString& why)> lost;
    // Samples flow again; called before the first of them goes to the consumers. Returning false
    // (with *error set) ends the run as a failure.
    std::function<bool(QString* error)> recovered;
    // Set (e.g. by Ctrl-C): stop waiting for the device and fail the run at the next failed read.
    const std::atomic<bool>* stop = nullptr;
};

// Whether a failed read was an outage the rig recovers from by itself.
bool isRecoverableOutage(const StreamHealth& h);

class AcquisitionLoop {
public:
    AcquisitionLoop(Rig& rig, AcquisitionPipeline& pipeline) : rig_(rig), pipeline_(pipeline) {}

    void addConsumer(SampleConsumer* c) { consumers_.push_back(c); }
    void removeConsumer(SampleConsumer* c);
    void setOutageHandling(OutageHandling handling) { outage_ = std::move(handling); }
    // Told of every outage runUntil rides out, whichever handling is installed (the live view's,
    // a sweep's, a tare's): (true, the rig's error) when it is noticed, after the handling's
    // `lost`; (false, {}) at the next read that succeeds, in whichever run or tare reads next,
    // before the handling's `recovered`. The live view's status uses it, so an outage during an
    // experiment shows as one outside it.
    using OutageObserver = std::function<void(bool lost, const QString& why)>;
    void setOutageObserver(OutageObserver observer) { observer_ = std::move(observer); }
    quint64 outages() const { return outages_; }  // outages ridden out so far

    // Runs until `done` says so after a sample, or until the rig fails. Returns false with *error
    // set on a device failure; the caller decides what to do with the rig (normally centre()).
    bool runUntil(const std::function<bool(const ProcessedSample&)>& done, QString* error,
                  int read_timeout_ms = 1000);

    // Averages `seconds` of raw wrenches with the tail centred and installs them as the tare.
    // False with *error on a device failure, or once *stop is set (checked at every read; the
    // tare in place is kept).
    bool tare(double seconds, QString* error, const std::atomic<bool>* stop = nullptr);
    // tare(), riding out a lost sensor or a silent servo link with `handling` (installed as the
    // loop's outage handling once an outage interrupts a tare): a tare an outage interrupts is
    // taken again from its start once samples flow, up to `attempts` tares in all. The
    // handling's stop ends the tare too. The samples read in between go to the consumers, and
    // `after_wait` runs when they have (e.g. to hand them on).
    bool tareRidingOut(double seconds, const OutageHandling& handling, int attempts, QString* error,
                       const std::function<void()>& after_wait = {});
    // The tares in all that the live view and `finlab record --ride-out` allow when outages
    // interrupt them; a tare that no outage interrupted fails at once.
    static constexpr int kTareAttempts = 3;
    // An experiment's tare, before anything is measured: tareRidingOut (kTareAttempts tares)
    // with a handling that only waits, `patience_reads` failed reads or until *stop, and no
    // handling installed afterwards. Who hears of the outage: the outage observer.
    bool tareWaitingOut(double seconds, int patience_reads, const std::atomic<bool>* stop, QString* error);

    const ProcessedSample& last() const { return last_; }
    // Samples of the last read that runUntil has not handed out yet.
    bool hasQueuedSamples() const { return next_ < batch_.size(); }
    // For experiment jobs that receive only the loop (RigSession::startExperiment): they command
    // the tail through the rig it reads.
    Rig& rig() const { return rig_; }
    const AcquisitionPipeline& pipeline() const { return pipeline_; }

private:
    void samplesFlow();  // a read succeeded: the end of an outage noticed before, if any

    Rig& rig_;
    AcquisitionPipeline& pipeline_;
    std::vector<SampleConsumer*> consumers_;
    std::vector<Sample> batch_;
    std::size_t next_ = 0;
    ProcessedSample last_;
    OutageHandling outage_;
    OutageObserver observer_;
    bool outage_told_ = false;  // an outage was noticed and no read has succeeded since
    quint64 outages_ = 0;
};

}  // namespace finlab
