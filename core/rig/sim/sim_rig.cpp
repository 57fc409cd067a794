#include "rig/sim/sim_rig.h"

#include <QThread>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "rig/wrench_encoding.h"

namespace finlab {

namespace {
constexpr int kSubsteps = 4;  // servo integration steps per sensor sample
}  // namespace

quint64 mixSeed(quint64 seed, quint64 stream)
{
    quint64 z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

SimRig::SimRig(SimRigConfig config)
    : config_(std::move(config)), tank_(config_.tank, config_.fin, config_.servo.slew_deg_s)
{
    const double dt = 1.0 / config_.sensor.rate_hz;
    magnitude_alpha_ = 1.0 - std::exp(-dt / std::max(config_.tank.magnitude_tau_s, 1e-9));
    angle_alpha_ = 1.0 - std::exp(-dt / std::max(config_.tank.angle_tau_s, 1e-9));

    // The static offsets belong to the sensor, not to a test: drawn once from the run's seed.
    std::mt19937_64 offsets(mixSeed(config_.seed, 0xF7300));
    std::uniform_real_distribution<double> force(-3.0, 3.0), torque(-0.1, 0.1);
    for (int i = 0; i < 6; ++i)
        offset_[i] = i < 3 ? force(offsets) : torque(offsets);
    offset_[Fz] -= config_.sensor.robot_weight_N;
    rng_.seed(mixSeed(config_.seed, 1));
    changes_.push_back({0.0, {}});
}

QString SimRig::description() const
{
    return QStringLiteral("simulated tank, %1, seed %2").arg(config_.fin.label).arg(config_.seed);
}

QJsonObject SimRig::metadata() const
{
    return {{"rig", "sim"},
            {"fin", config_.fin.name},
            {"seed", QString::number(config_.seed)},
            {"bar_length_m", config_.sensor.bar_length_m},
            {"sample_rate_Hz", config_.sensor.rate_hz},
            {"noise", config_.noise},
            {"speed_limit_deg_Hz", config_.limits.speed_limit_deg_hz}};
}

bool SimRig::open(QString*)
{
    std::lock_guard lock(command_mutex_);
    open_ = true;
    wall_.start();
    wall_origin_virtual_s_ = k_ / config_.sensor.rate_hz;
    return true;
}

void SimRig::close()
{
    centre();
    stopTow();
    std::lock_guard lock(command_mutex_);
    open_ = false;
}

bool SimRig::tow(const TowCommand& tow, QString* error)
{
    const QString why = config_.limits.tow.check(tow);
    if (!why.isEmpty()) {
        if (error) *error = QStringLiteral("tow refused: ") + why;
        return false;
    }
    std::lock_guard lock(command_mutex_);
    pending_tow_ = tow;
    has_pending_tow_ = true;
    stop_tow_pending_ = false;
    return true;
}

void SimRig::stopTow()
{
    std::lock_guard lock(command_mutex_);
    has_pending_tow_ = false;
    stop_tow_pending_ = true;
}

bool SimRig::setWaveform(const TailWaveform& w, QString* error)
{
    const QString why = config_.limits.check(w);
    if (!why.isEmpty()) {
        if (error) *error = why;
        return false;
    }
    std::lock_guard lock(command_mutex_);
    pending_ = w;
    has_pending_ = true;
    return true;
}

void SimRig::centre()
{
    std::lock_guard lock(command_mutex_);
    pending_ = TailWaveform{};
    has_pending_ = true;
}

void SimRig::setSpeed(double speed)
{
    std::lock_guard lock(command_mutex_);
    config_.speed = std::max(0.0, speed);
    wall_.restart();
    wall_origin_virtual_s_ = k_ / config_.sensor.rate_hz;
}

void SimRig::beginTest(quint64 index) { rng_.seed(mixSeed(config_.seed, index + 2)); }

StreamHealth SimRig::health() const
{
    StreamHealth h;
    h.frames = frames_;
    h.frames_per_s = config_.sensor.rate_hz;
    std::lock_guard lock(command_mutex_);
    h.connected = open_;
    return h;
}

bool SimRig::read(std::vector<Sample>& out, int timeout_ms, QString* error)
{
    double speed;
    {
        std::lock_guard lock(command_mutex_);
        if (!open_) {
            if (error) *error = QStringLiteral("the simulated rig is not open");
            return false;
        }
        speed = config_.speed;
    }
    if (speed <= 0.0) {
        out.push_back(step());
        return true;
    }
    // Real time: hand out every sample whose time has come, sleeping until the first is due.
    const double rate = config_.sensor.rate_hz;
    const qint64 deadline = wall_.elapsed() + timeout_ms;
    for (;;) {
        const double virtual_now = wall_origin_virtual_s_ + speed * wall_.nsecsElapsed() * 1e-9;
        const quint64 due = static_cast<quint64>(std::floor(virtual_now * rate)) + 1;
        const quint64 batch_cap = k_ + 1000;  // after a long stall, catch up in pieces
        while (k_ < due && k_ < batch_cap)
            out.push_back(step());
        if (!out.empty())
            return true;
        const double wait_s = (k_ / rate - virtual_now) / speed;
        if (wall_.elapsed() >= deadline) {
            if (error) *error = QStringLiteral("the simulated rig produced no sample in %1 ms").arg(timeout_ms);
            return false;
        }
        QThread::usleep(static_cast<unsigned long>(std::clamp(wait_s * 1e6, 50.0, 20000.0)));
    }
}

double SimRig::delayed(double delay_s, TankTargets* out) const
{
    const double t = k_ / config_.sensor.rate_hz - delay_s;
    auto it = std::upper_bound(changes_.begin(), changes_.end(), t,
                               [](double v, const Change& c) { return v < c.t; });
    *out = (it == changes_.begin() ? changes_.front() : *std::prev(it)).targets;
    return t;
}

std::array<double, 3> SimRig::towForce(double t, double dt)
{
    const bool commanded = t < tow_end_s_;
    if (!commanded && tow_velocity_ == std::array<double, 3>{})
        return {};  // at rest: the usual case costs one test per sample
    const std::array<double, 3> target = commanded ? tow_target_ : std::array<double, 3>{};
    std::array<double, 3> change{};
    double norm = 0.0;
    for (int i = 0; i < 3; ++i) {
        change[i] = target[i] - tow_velocity_[i];
        norm += change[i] * change[i];
    }
    norm = std::sqrt(norm);
    const double max_change = config_.tow.acceleration_m_s2 * dt;
    const double share = norm > max_change ? max_change / norm : 1.0;  // along the change, at most a dt
    const double mass_kg = config_.sensor.robot_weight_N / config_.tow.gravity_m_s2;
    double speed = 0.0;
    for (int i = 0; i < 3; ++i) {
        tow_velocity_[i] += share * change[i];
        speed += tow_velocity_[i] * tow_velocity_[i];
    }
    speed = std::sqrt(speed);
    // The water drags against the motion, and the bar pulls the fish's mass along: the fish
    // pushes back on the sensor by both.
    std::array<double, 3> force{};
    for (int i = 0; i < 3; ++i)
        force[i] = -config_.tank.body_drag_N_per_m2_s2 * speed * tow_velocity_[i] - mass_kg * share * change[i] / dt;
    return force;
}

Sample SimRig::step()
{
    const double rate = config_.sensor.rate_hz;
    const double dt = 1.0 / rate;
    const double t = k_ * dt;
    {
        std::lock_guard lock(command_mutex_);
        if (has_pending_) {
            has_pending_ = false;
            if (!(pending_ == oscillator_.waveform())) {
                oscillator_.setWaveform(pending_);
                changes_.push_back({t, tank_.targets(pending_)});
            }
        }
        if (has_pending_tow_) {
            has_pending_tow_ = false;
            tow_target_ = pending_tow_.velocity_m_s;
            tow_end_s_ = t + pending_tow_.duration_s;
        }
        if (stop_tow_pending_) {
            stop_tow_pending_ = false;
            tow_end_s_ = t;
        }
    }

    Sample s;
    s.t_s = t;
    s.waveform = oscillator_.waveform();
    s.phase_cycles = oscillator_.phaseCycles();
    s.theta_deg = oscillator_.thetaDeg();

    // Mean forces: delayed, then first-order, each path with its own lag.
    const double longest = std::max(config_.tank.magnitude_delay_s, config_.tank.angle_delay_s);
    while (changes_.size() > 1 && changes_[1].t <= t - longest)
        changes_.pop_front();
    TankTargets mag, ang;
    delayed(config_.tank.magnitude_delay_s, &mag);
    delayed(config_.tank.angle_delay_s, &ang);
    magnitude_state_.thrust_N += magnitude_alpha_ * (mag.thrust_N - magnitude_state_.thrust_N);
    magnitude_state_.lateral_thrust_N += magnitude_alpha_ * (mag.lateral_thrust_N - magnitude_state_.lateral_thrust_N);
    magnitude_state_.reflection_N += magnitude_alpha_ * (mag.reflection_N - magnitude_state_.reflection_N);
    angle_state_deg_ += angle_alpha_ * (ang.angle_deg - angle_state_deg_);
    TankTargets now = magnitude_state_;
    now.angle_deg = angle_state_deg_;

    // The servo follows the command at a bounded speed; its velocity drives the side swing.
    const double h = dt / kSubsteps;
    const double before = servo_deg_;
    for (int i = 0; i < kSubsteps; ++i) {
        oscillator_.advance(h);
        const double target = oscillator_.thetaDeg();
        const double v = std::clamp((target - servo_deg_) / config_.servo.tau_s, -config_.servo.slew_deg_s,
                                    config_.servo.slew_deg_s);
        servo_deg_ += v * h;
    }
    const double servo_speed = (servo_deg_ - before) / dt;

    const TankModelParams& p = config_.tank;
    const double ripple = p.forward_ripple_share * now.thrust_N
                          * -std::cos(4.0 * std::numbers::pi * s.phase_cycles);
    const double forward = TankModel::forwardMean(now) + ripple;
    const double lateral = TankModel::lateralMean(now)
                           - p.lateral_swing_N_per_deg_s * config_.fin.lateral_swing_factor * servo_speed;

    const std::array<double, 3> tow = towForce(t, dt);
    const double L = config_.sensor.bar_length_m;
    Wrench w{forward + tow[0], lateral + tow[1], tow[2], L * (lateral + tow[1]), -L * (forward + tow[0]), 0.0};
    for (int i = 0; i < 6; ++i) {
        w[i] += offset_[i];
        if (config_.noise)
            w[i] += config_.sensor.noise_sd[i] * normal_(rng_);
    }
    s.wrench = decodeWrench(encodeWrench(w));
    ++k_;
    ++frames_;
    return s;
}

}  // namespace finlab
