#pragma once
// The thread that reads the rig off the GUI thread: AcquisitionLoop -> pipeline -> batches of
// ProcessedSample handed to `deliver` about every 20 ms (from this thread; the receiver queues
// them to its own). Tare and speed changes are requested from any thread and carried out here,
// between reads, so the rig is only ever read from this one thread.
#include <QThread>
#include <atomic>
#include <functional>

#include "rig/acquisition.h"

namespace finlab {

class SimRig;

class AcquisitionThread final : public QThread {
public:
    using Deliver = std::function<void(std::vector<ProcessedSample> batch, StreamHealth health)>;
    using TareDone = std::function<void(bool ok, TareOffsets tare, QString error)>;
    using Failed = std::function<void(QString error)>;

    AcquisitionThread(Rig& rig, ForceMapping mapping, Deliver deliver, TareDone tare_done, Failed failed);
    ~AcquisitionThread() override;

    void requestStop() { stop_ = true; }
    void requestTare(double seconds) { tare_s_ = seconds; }
    // Simulator only: the new real-time factor, applied on this thread.
    void requestSimSpeed(double speed) { sim_speed_ = speed; }

protected:
    void run() override;

private:
    Rig& rig_;
    SimRig* sim_;
    AcquisitionPipeline pipeline_;
    AcquisitionLoop loop_;
    Deliver deliver_;
    TareDone tare_done_;
    Failed failed_;
    std::atomic<bool> stop_{false};
    std::atomic<double> tare_s_{0.0};
    std::atomic<double> sim_speed_{-1.0};
};

}  // namespace finlab
