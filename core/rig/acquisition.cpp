#include "rig/acquisition.h"

#include <algorithm>

#include "rig/per_sample_loop.h"

namespace finlab {

void AcquisitionLoop::removeConsumer(SampleConsumer* c)
{
    consumers_.erase(std::remove(consumers_.begin(), consumers_.end(), c), consumers_.end());
}

bool isRecoverableOutage(const StreamHealth& h) { return !h.connected || !h.servo_alive; }

FINLAB_PER_SAMPLE_LOOP bool AcquisitionLoop::runUntil(const std::function<bool(const ProcessedSample&)>& done,
                                                      QString* error, int read_timeout_ms)
{
    int failed_reads = 0;
    for (;;) {
        if (next_ >= batch_.size()) {
            batch_.clear();
            next_ = 0;
            if (!rig_.read(batch_, read_timeout_ms, error)) {
                batch_.clear();
                if (outage_.patience_reads <= 0 || !isRecoverableOutage(rig_.health()))
                    return false;
                if (failed_reads == 0) {
                    ++outages_;
                    const QString why = error ? *error : QString();
                    if (outage_.lost)
                        outage_.lost(why);
                    if (observer_ && !outage_told_)
                        observer_(true, why);
                    outage_told_ = true;
                }
                if (outage_.stop && outage_.stop->load()) {
                    if (error)
                        *error += QStringLiteral(" (stopped while waiting for it)");
                    return false;
                }
                if (++failed_reads > outage_.patience_reads) {
                    if (error)
                        *error += QStringLiteral(" (gave up after %1 failed reads)").arg(failed_reads);
                    return false;
                }
                continue;
            }
            samplesFlow();
            if (failed_reads > 0) {
                failed_reads = 0;
                if (outage_.recovered && !outage_.recovered(error))
                    return false;
            }
        }
        // Samples left in a batch when `done` fires stay queued for the next run: none is lost.
        while (next_ < batch_.size()) {
            pipeline_.process(batch_[next_++], &last_);
            for (SampleConsumer* c : consumers_)
                c->consume(last_);
            if (done(last_))
                return true;
        }
    }
}

void AcquisitionLoop::samplesFlow()
{
    // Also when the run that noticed the outage ended during it (stopped, out of patience) and
    // this is a later run or a tare: the observer hears the device is back whoever reads.
    if (!outage_told_)
        return;
    outage_told_ = false;
    pipeline_.resetAverages();  // the rig stopped the tail; no mean across the gap
    if (observer_)
        observer_(false, QString());
}

FINLAB_PER_SAMPLE_LOOP bool AcquisitionLoop::tare(double seconds, QString* error, const std::atomic<bool>* stop)
{
    rig_.centre();
    TareEstimator estimator;
    double t_end = -1.0;
    batch_.clear();  // samples read before the tail was centred are not still-tail samples
    next_ = 0;
    for (;;) {
        batch_.clear();
        if (!rig_.read(batch_, 1000, error))
            return false;
        samplesFlow();
        if (stop && stop->load()) {
            batch_.clear();
            if (error)
                *error = QStringLiteral("stopped during the tare");
            return false;
        }
        for (std::size_t i = 0; i < batch_.size(); ++i) {
            const Sample& s = batch_[i];
            if (t_end < 0.0)
                t_end = s.t_s + seconds;
            estimator.add(s.wrench);
            pipeline_.process(s, &last_);
            if (s.t_s >= t_end - 1e-9) {
                pipeline_.setTare(estimator.result());
                pipeline_.resetAverages();
                next_ = i + 1;  // the rest of the batch goes to the next runUntil
                return true;
            }
        }
    }
}

bool AcquisitionLoop::tareRidingOut(double seconds, const OutageHandling& handling, int attempts, QString* error,
                                    const std::function<void()>& after_wait)
{
    bool ok = tare(seconds, error, handling.stop);
    auto stopped = [&] { return handling.stop && handling.stop->load(); };
    for (int attempt = 1; !ok && attempt < attempts && handling.patience_reads > 0 && !stopped() &&
                          isRecoverableOutage(rig_.health());
         ++attempt) {
        setOutageHandling(handling);
        // Until the first read after the outage is handed out: its samples are no still-tail
        // samples of the new tare's (tare() starts from a fresh read).
        if (!runUntil([this](const ProcessedSample&) { return !hasQueuedSamples(); }, error))
            return false;  // gave up waiting, or stopped meanwhile
        if (after_wait)
            after_wait();
        if (error)
            error->clear();
        ok = tare(seconds, error, handling.stop);
    }
    return ok;
}

bool AcquisitionLoop::tareWaitingOut(double seconds, int patience_reads, const std::atomic<bool>* stop, QString* error)
{
    OutageHandling wait;
    wait.patience_reads = patience_reads;
    wait.stop = stop;
    const bool ok = tareRidingOut(seconds, wait, kTareAttempts, error);
    setOutageHandling({});
    return ok;
}

}  // namespace finlab
