#pragma once
// The real rig: the FT300 (always), the tail servo's link (optional: sensor-only recordings)
// and the UR5 tow (optional). It hands out the same Sample stream as SimRig: t from the
// sensor's 10 ms frame clock (a missing slot shows as a 20 ms step), the wrench as read, and
// the commanded theta, a, b, f and phase from a host-side mirror of the oscillator the
// firmware runs, advanced frame by frame. The tail is centred on close, on a device error and
// when the sensor is lost.
//
// Outages: a lost sensor (the FT300 driver reconnects by itself) and a servo link that stopped
// answering make read() fail, with the tail commanded to stop in the read that notices it; the
// health says which device is out (connected, servo_alive) and counts the outages. While the
// servo link is silent the sensor's frames are dropped: the host no longer knows what the tail
// does, so a commanded theta in them would be a guess. When the link answers again the rig
// confirms the stop (S, answered) before it hands out samples again, all centred: the caller
// decides whether to flap again.
#include <atomic>
#include <memory>
#include <mutex>

#include "devices/ft300_sensor.h"
#include "devices/servo_link.h"
#include "devices/ur5_tow.h"
#include "rig/rig.h"
#include "rig/rig_spec.h"

namespace finlab {

struct HardwareRigConfig {
    RigSpec spec;
    RigLimits limits;
    double bar_length_m = 0.15;
    Ft300Config ft300;      // port filled from spec
    ServoLinkConfig servo;  // port filled from spec
    Ur5TowConfig ur5;       // host/port filled from spec
};

class HardwareRig final : public Rig {
public:
    explicit HardwareRig(HardwareRigConfig config);
    ~HardwareRig() override;

    QString kind() const override { return QStringLiteral("hardware"); }
    QString description() const override;
    QJsonObject metadata() const override;
    RigLimits limits() const override { return config_.limits; }
    double sampleRateHz() const override { return 100.0; }

    bool open(QString* error) override;
    void close() override;
    bool setWaveform(const TailWaveform& w, QString* error) override;
    void centre() override;
    bool read(std::vector<Sample>& out, int timeout_ms, QString* error) override;
    StreamHealth health() const override;

    // The UR5 tows at a constant speed for a time; refused without a configured UR5.
    bool canTow() const override { return tow_ != nullptr; }
    bool tow(const TowCommand& tow, QString* error) override;
    void stopTow() override;

    bool hasServo() const { return servo_ != nullptr; }
    Ft300Info sensorInfo() const { return sensor_.info(); }

private:
    HardwareRigConfig config_;
    Ft300Sensor sensor_;
    std::unique_ptr<ServoLink> servo_;
    std::unique_ptr<Ur5Tow> tow_;
    std::atomic<bool> open_{false};

    std::mutex command_mutex_;
    TailWaveform pending_;  // sent to the firmware; the mirror takes it at the next frame
    bool has_pending_ = false;
    double pending_at_s_ = 0.0;  // steady clock when it was sent
    void setPending(const TailWaveform& w);  // under command_mutex_

    TailOscillator mirror_;  // acquisition thread only
    bool first_frame_ = true;
    std::uint64_t last_slot_ = 0;
    double last_arrival_s_ = 0.0;  // of the last frame, steady clock
    std::vector<Ft300Frame> frames_;
    bool servo_lost_ = false;  // acquisition thread only
    std::atomic<quint64> servo_losses_{0};

    // Turns frames into samples through the mirror; out == nullptr drops them (the mirror still
    // advances, so the time base stays whole).
    void toSamples(const std::vector<Ft300Frame>& frames, std::vector<Sample>* out);
    bool servoOutage(int timeout_ms, QString* error);
};

}  // namespace finlab
