#include "session/acquisition_thread.h"

#include <QElapsedTimer>

#include "rig/sim/sim_rig.h"

namespace finlab {

namespace {
constexpr qint64 kBatchMs = 20;       // hand-over period: well above the GUI's 30 Hz refresh
constexpr std::size_t kMaxBatch = 20000;  // virtual time produces samples faster than that
}  // namespace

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

void AcquisitionThread::run()
{
    std::vector<ProcessedSample> batch;
    QElapsedTimer since_delivery;
    since_delivery.start();
    QString error;
    while (!stop_) {
        const double speed = sim_speed_.exchange(-1.0);
        if (speed >= 0.0 && sim_)
            sim_->setSpeed(speed);
        const double tare_s = tare_s_.exchange(0.0);
        if (tare_s > 0.0) {
            if (!batch.empty())
                deliver_(std::move(batch), rig_.health());
            batch.clear();
            const bool ok = loop_.tare(tare_s, &error);
            tare_done_(ok, pipeline_.tare(), ok ? QString() : error);
            if (!ok)
                break;
        }
        const bool ok = loop_.runUntil(
            [&](const ProcessedSample& s) {
                batch.push_back(s);
                return stop_ || tare_s_ > 0.0 || sim_speed_ >= 0.0 || batch.size() >= kMaxBatch
                       || since_delivery.elapsed() >= kBatchMs;
            },
            &error);
        if (!batch.empty() && (since_delivery.elapsed() >= kBatchMs || batch.size() >= kMaxBatch || stop_ || !ok)) {
            deliver_(std::move(batch), rig_.health());
            batch.clear();
            since_delivery.restart();
        }
        if (!ok) {
            rig_.centre();
            failed_(error);
            return;
        }
    }
    if (!batch.empty())
        deliver_(std::move(batch), rig_.health());
}

}  // namespace finlab
