#include "devices/hardware_rig.h"

#include <chrono>
#include <cmath>
#include <optional>

namespace finlab {

namespace {
HardwareRigConfig withSpec(HardwareRigConfig c)
{
    c.ft300.port = c.spec.ft300_port;
    c.servo.port = c.spec.servo_port;
    c.ur5.host = c.spec.ur5_host;
    c.ur5.port = c.spec.ur5_port;
    c.ur5.limits = c.limits.tow;
    return c;
}
}  // namespace

HardwareRig::HardwareRig(HardwareRigConfig config)
    : config_(withSpec(std::move(config))), sensor_(config_.ft300)
{
    if (!config_.servo.port.isEmpty())
        servo_ = std::make_unique<ServoLink>(config_.servo, config_.limits);
    if (!config_.ur5.host.isEmpty())
        tow_ = std::make_unique<Ur5Tow>(config_.ur5);
}

HardwareRig::~HardwareRig() { close(); }

QString HardwareRig::description() const
{
    QString d = QStringLiteral("FT300 on %1").arg(config_.ft300.port);
    if (servo_)
        d += QStringLiteral(", servo on %1").arg(config_.servo.port);
    if (tow_)
        d += QStringLiteral(", UR5 at %1:%2").arg(config_.ur5.host).arg(config_.ur5.port);
    return d;
}

QJsonObject HardwareRig::metadata() const
{
    const Ft300Info info = sensor_.info();
    QJsonObject m{{"rig", "hardware"},
                  {"rig_spec", config_.spec.toString()},
                  {"ft300_firmware", info.firmware},
                  {"ft300_serial", info.serial},
                  {"ft300_year", info.production_year},
                  {"bar_length_m", config_.bar_length_m},
                  {"sample_rate_Hz", sampleRateHz()},
                  {"speed_limit_deg_Hz", config_.limits.speed_limit_deg_hz}};
    if (servo_)
        m.insert("servo_firmware", servo_->version());
    return m;
}

bool HardwareRig::open(QString* error)
{
    if (open_)
        return true;
    // The servo first: a tail that cannot be centred must not be flapped while we record.
    if (servo_ && !servo_->open(error))
        return false;
    if (!sensor_.start(error)) {
        if (servo_)
            servo_->close();
        return false;
    }
    if (tow_ && !tow_->connect(error)) {
        sensor_.stop();
        if (servo_)
            servo_->close();
        return false;
    }
    first_frame_ = true;
    open_ = true;
    return true;
}

void HardwareRig::close()
{
    if (!open_)
        return;
    open_ = false;
    if (tow_)
        tow_->close();  // stops a tow in progress
    if (servo_)
        servo_->close();  // centres
    sensor_.stop();
    std::lock_guard lock(command_mutex_);
    setPending(TailWaveform{});
}

void HardwareRig::setPending(const TailWaveform& w)
{
    pending_ = w;
    has_pending_ = true;
    pending_at_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool HardwareRig::setWaveform(const TailWaveform& w, QString* error)
{
    const QString why = config_.limits.check(w);
    if (!why.isEmpty()) {
        if (error) *error = why;
        return false;
    }
    if (!servo_) {
        if (error) *error = QStringLiteral("no servo on this rig (--rig ...,servo:PORT): the tail cannot be driven");
        return false;
    }
    // Nothing flaps unobserved: while the sensor is lost or the servo link silent the tail stays
    // centred (the read that noticed it stopped the tail; this refuses a command in between).
    if (w.a_deg > 0.0 && !sensor_.health().connected) {
        if (error) *error = QStringLiteral("the FT300 on %1 is lost: the tail stays centred until it is back").arg(config_.ft300.port);
        return false;
    }
    if (w.a_deg > 0.0 && !servo_->alive()) {
        if (error) *error = QStringLiteral("the servo link on %1 is not answering: the tail stays centred until it does").arg(config_.servo.port);
        return false;
    }
    if (!servo_->setWaveform(w, error))
        return false;
    std::lock_guard lock(command_mutex_);
    setPending(w);
    return true;
}

void HardwareRig::centre()
{
    if (servo_ && servo_->alive())
        servo_->centre(nullptr);
    else if (servo_)
        servo_->stopUnconfirmed();  // the firmware may still hear us; else its watchdog centres the tail
    std::lock_guard lock(command_mutex_);
    setPending(TailWaveform{});
}

bool HardwareRig::read(std::vector<Sample>& out, int timeout_ms, QString* error)
{
    if (!open_) {
        if (error) *error = QStringLiteral("the hardware rig is not open");
        return false;
    }
    if (servo_ && !servo_->alive() && !servoOutage(timeout_ms, error))
        return false;
    if (servo_lost_) {
        // The link answers again: make sure the firmware holds what the mirror says (centred).
        QString why;
        if (!servo_->centre(&why)) {
            if (error) *error = QStringLiteral("the servo link on %1 answers again, but: %2").arg(config_.servo.port, why);
            return false;
        }
        servo_lost_ = false;
    }
    frames_.clear();
    if (!sensor_.take(frames_, timeout_ms, error)) {
        centre();  // lost sensor or silence: nothing may flap unobserved
        return false;
    }
    toSamples(frames_, &out);
    return true;
}

bool HardwareRig::servoOutage(int timeout_ms, QString* error)
{
    if (!servo_lost_) {
        // Noticed now: stop the tail in this very read, before anything else.
        servo_lost_ = true;
        ++servo_losses_;
        centre();
        if (error)
            *error = QStringLiteral("the servo link on %1 stopped answering (no line for %2 ms): tail commanded to stop")
                         .arg(config_.servo.port).arg(config_.servo.dead_after_ms);
        return false;
    }
    // Still silent: wait up to timeout_ms for it, dropping the sensor's frames meanwhile.
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (!servo_->alive()) {
        if (std::chrono::steady_clock::now() >= until) {
            if (error) *error = QStringLiteral("the servo link on %1 is silent; waiting for it").arg(config_.servo.port);
            return false;
        }
        frames_.clear();
        if (sensor_.take(frames_, 20, nullptr))
            toSamples(frames_, nullptr);
    }
    return true;
}

void HardwareRig::toSamples(const std::vector<Ft300Frame>& frames, std::vector<Sample>* out)
{
    const double period = 0.01;
    for (const Ft300Frame& f : frames) {
        // The time since the last frame ran on the old command; a new one starts at this frame,
        // as the firmware starts it when the line arrives (within one frame of the send). Across
        // a gap of several slots (an outage: the tail was centred when the loss was noticed) the
        // old command ran only until the new one was sent.
        const std::uint64_t passed = first_frame_ ? 0 : f.slot - last_slot_;  // slots since the last frame
        std::uint64_t old_slots = passed;  // of those, the slots the mirror's waveform ran for
        std::optional<TailWaveform> next;
        {
            std::lock_guard lock(command_mutex_);
            if (has_pending_) {
                has_pending_ = false;
                next = pending_;
                if (passed > 1) {
                    const double ran = std::round((pending_at_s_ - last_arrival_s_) / period);
                    old_slots = ran <= 0.0 ? 0 : std::min(passed, static_cast<std::uint64_t>(ran));
                }
            }
        }
        mirror_.advance(static_cast<double>(old_slots) * period);
        if (next)
            mirror_.setWaveform(*next);
        mirror_.advance(static_cast<double>(passed - old_slots) * period);
        first_frame_ = false;
        last_slot_ = f.slot;
        last_arrival_s_ = f.arrival_s;
        if (!out)
            continue;
        Sample s;
        s.t_s = static_cast<double>(f.slot) * period;
        s.wrench = decodeWrench(f.raw);
        s.waveform = mirror_.waveform();
        s.phase_cycles = mirror_.phaseCycles();
        s.theta_deg = mirror_.thetaDeg();
        out->push_back(s);
    }
}

StreamHealth HardwareRig::health() const
{
    StreamHealth h = sensor_.health();
    h.servo_losses = servo_losses_.load();
    h.servo_alive = !servo_ || !open_ || servo_->alive();
    if (!h.servo_alive)
        h.warning = QStringLiteral("servo link on %1 is dead").arg(config_.servo.port);
    else if (h.servo_losses > 0 && h.warning.isEmpty())
        h.warning = QStringLiteral("the servo link on %1 stopped answering %2 time(s)").arg(config_.servo.port).arg(h.servo_losses);
    else if (h.connected && h.sensor_losses > 0 && h.warning.isEmpty())
        h.warning = QStringLiteral("the FT300 on %1 was lost %2 time(s) and reconnected").arg(config_.ft300.port).arg(h.sensor_losses);
    else if (servo_ && servo_->watchdogTrips() > 0 && h.warning.isEmpty())
        h.warning = QStringLiteral("the servo firmware's watchdog centred the tail %1 time(s)").arg(servo_->watchdogTrips());
    return h;
}

bool HardwareRig::tow(const TowCommand& tow, QString* error)
{
    if (!tow_)
        return Rig::tow(tow, error);
    return tow_->tow(tow, error);
}

void HardwareRig::stopTow()
{
    QString ignored;  // a controller that cannot be reached is not towing either
    if (tow_)
        tow_->stop(&ignored);
}

}  // namespace finlab
