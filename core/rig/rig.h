#pragma once
// The one interface everything above the devices talks to. The simulated tank and the hardware
// rig (FT300 + servo link + optional UR5 tow) both implement it; nothing above knows which.
//
// Threading: read() is called by one acquisition thread; the command calls may come from any
// thread and take effect at the next sample. Every command is checked against limits() first.
#include <QJsonObject>
#include <QString>
#include <vector>

#include "rig/rig_limits.h"
#include "rig/sample.h"

namespace finlab {

// Stream health as the status bar and `finlab record` report it.
struct StreamHealth {
    quint64 frames = 0;      // good frames delivered
    quint64 crc_errors = 0;  // frames rejected by their CRC
    quint64 resyncs = 0;     // bytes skipped to find the next frame
    quint64 gaps = 0;        // missing 10 ms slots
    quint64 stalls = 0;      // pauses in the stream too short to lose the sensor, after which it caught up
    double frames_per_s = 0.0;
    bool connected = false;
    quint64 sensor_losses = 0;  // times the sensor was lost (cable pulled, powered off); it reconnects itself
    double sensor_out_s = 0.0;  // how long it was away over all those losses (the slots sample times skip)
    quint64 servo_losses = 0;   // times the servo link stopped answering
    bool servo_alive = true;    // false while the servo link is silent (true without a servo)
    QString warning;         // e.g. the USB latency timer caps the stream rate
};

class Rig {
public:
    virtual ~Rig() = default;

    virtual QString kind() const = 0;            // "sim", "hardware"
    virtual QString description() const = 0;     // one line for the UI and logs
    virtual QJsonObject metadata() const = 0;    // written into every CSV and session
    virtual RigLimits limits() const = 0;
    virtual double sampleRateHz() const = 0;

    virtual bool open(QString* error) = 0;
    // Centres the tail and releases the devices. Safe to call twice.
    virtual void close() = 0;

    // Start or change the flapping, phase-continuous. Refused (false, *error set) outside limits().
    virtual bool setWaveform(const TailWaveform& w, QString* error) = 0;
    // Stop flapping and hold the tail at theta = 0.
    virtual void centre() = 0;

    // Appends the samples that are ready, waiting up to timeout_ms for at least one. Returns
    // false on a device error or a timeout (with *error set); the rig stays usable after a
    // timeout, so a caller may retry.
    virtual bool read(std::vector<Sample>& out, int timeout_ms, QString* error) = 0;

    virtual StreamHealth health() const = 0;

    // Towing the rig through the tank to simulate a current: the simulator, and the hardware rig
    // with a UR5. The tow starts at once, holds the speed for its duration and then stops by
    // itself; stopTow() stops it early, and close() stops it too. A tow outside limits().tow, or
    // on a rig that cannot tow, is refused (false, *error set).
    virtual bool canTow() const { return false; }
    virtual bool tow(const TowCommand& tow, QString* error)
    {
        (void)tow;
        if (error) *error = QStringLiteral("this rig cannot tow (the hardware rig tows with --rig ...,ur5:HOST)");
        return false;
    }
    virtual void stopTow() {}

    // Tells the rig a new test of an experiment starts. The simulator reseeds its noise from
    // (seed, index) so a resumed experiment reproduces the tests an uninterrupted one would run.
    virtual void beginTest(quint64 index) { (void)index; }
};

}  // namespace finlab
