#pragma once
// The simulator behind a sensor that is lost once `lose_at_s` of rig time has been read (or
// loseAfterTareStarts() seconds into the next tare), as the hardware rig reports it: the tail is
// stopped, reads fail with health().connected false, and after `failed_reads` of them, or
// release(), samples flow again (time runs on).
#include <QString>
#include <atomic>
#include <chrono>
#include <thread>

#include "rig/sim/sim_rig.h"
#include "forwarding_rig.h"

namespace finlab::testing {

struct OwnsSimRig {  // constructed before ForwardingRig, which refers to it
    explicit OwnsSimRig(const SimRigConfig& config) : sim(config) {}
    SimRig sim;
};

class OutageRig final : private OwnsSimRig, public testing::ForwardingRig {
public:
    OutageRig(const SimRigConfig& config, double lose_at_s, int failed_reads)
        : OwnsSimRig(config), ForwardingRig(sim), lose_at_s_(lose_at_s), failed_reads_left_(failed_reads) {}
    bool setWaveform(const TailWaveform& w, QString* error) override
    {
        if (!sim.setWaveform(w, error))
            return false;
        amplitude_deg_ = w.a_deg;
        return true;
    }
    void centre() override
    {
        // A tare starts by centring the tail (AcquisitionLoop::tare), on the reading thread.
        if (const double after = lose_after_centre_s_.exchange(-1.0); after >= 0.0)
            lose_at_s_ = last_t_ + after;
        sim.centre();
        amplitude_deg_ = 0.0;
    }
    bool read(std::vector<Sample>& out, int timeout_ms, QString* error) override
    {
        if (last_t_ >= lose_at_s_ && failed_reads_left_ > 0) {
            if (!out_) {
                out_ = true;
                ++losses_;
                centre();
            }
            --failed_reads_left_;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            *error = QStringLiteral("FT300 on /dev/test lost: no frame for 200 ms; reconnecting");
            return false;
        }
        out_ = false;
        const std::size_t before = out.size();
        const bool ok = sim.read(out, timeout_ms, error);
        if (out.size() > before)
            last_t_ = out.back().t_s;
        return ok;
    }
    StreamHealth health() const override
    {
        StreamHealth h = sim.health();
        h.connected = !out_;
        h.sensor_losses = losses_;
        return h;
    }
    double amplitudeDeg() const { return amplitude_deg_; }  // of the last command
    void release() { failed_reads_left_ = 0; }  // the sensor is back (any thread)
    // Any thread, before the experiment starts: lost `seconds` of rig time after the tail is
    // next centred, i.e. into its tare (tied to the rig's own time and events, not to when the
    // test's thread gets to run).
    void loseAfterTareStarts(double seconds) { lose_after_centre_s_ = seconds; }

private:
    double lose_at_s_;
    std::atomic<int> failed_reads_left_;
    std::atomic<bool> out_{false};
    std::atomic<quint64> losses_{0};
    std::atomic<double> amplitude_deg_{0.0};
    double last_t_ = 0.0;
    std::atomic<double> lose_after_centre_s_{-1.0};
};

}  // namespace finlab::testing
