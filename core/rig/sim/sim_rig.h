#pragma once
// The simulated tank rig: servo, tank surrogate and an FT300-like sensor at 100 Hz. The embedded
// default: with no hardware attached every workflow runs on it, in virtual time (as fast as the
// CPU allows) for headless work or in real time times a speed factor for the GUI.
#include <QElapsedTimer>
#include <deque>
#include <mutex>
#include <random>

#include "rig/rig.h"
#include "rig/sim/tank_model.h"
#include "signal/waveform.h"

namespace finlab {

struct ServoParams {
    double slew_deg_s = 550.0;  // hobby servos turn 300..600 deg/s
    double tau_s = 0.02;        // small first-order lag inside the slew limit
};

struct SensorParams {
    double bar_length_m = 0.15;
    // Published FT300 noise (standard deviation): Fx Fy Fz in N, Mx My Mz in N*m.
    Wrench noise_sd{1.2, 1.2, 0.5, 0.02, 0.02, 0.12};
    double rate_hz = 100.0;
    double robot_weight_N = 2.0;  // hangs on the bar: Fz is far from zero before tare
};

// The simulated UR5: like speedl / stopl, the velocity ramps at a constant acceleration to the
// commanded one, is held until the tow's duration has passed, then ramps back to rest.
struct TowParams {
    double acceleration_m_s2 = 0.5;  // the UR5 client's
    double gravity_m_s2 = 9.81;      // the towed mass is the robot's weight over g
};

struct SimRigConfig {
    FinPreset fin = defaultFinPreset();
    quint64 seed = 1;
    double speed = 0.0;  // 0: virtual time; > 0: real time times this factor
    bool noise = true;
    RigLimits limits;
    ServoParams servo;
    SensorParams sensor;
    TankModelParams tank;
    TowParams tow;
};

class SimRig final : public Rig {
public:
    explicit SimRig(SimRigConfig config = {});

    QString kind() const override { return QStringLiteral("sim"); }
    QString description() const override;
    QJsonObject metadata() const override;
    RigLimits limits() const override { return config_.limits; }
    double sampleRateHz() const override { return config_.sensor.rate_hz; }

    bool open(QString* error) override;
    void close() override;
    bool setWaveform(const TailWaveform& w, QString* error) override;
    void centre() override;
    bool read(std::vector<Sample>& out, int timeout_ms, QString* error) override;
    StreamHealth health() const override;
    void beginTest(quint64 index) override;
    bool canTow() const override { return true; }
    bool tow(const TowCommand& tow, QString* error) override;
    void stopTow() override;

    const SimRigConfig& config() const { return config_; }
    const TankModel& tank() const { return tank_; }
    // Real-time factor; takes effect at once. 0 switches to virtual time.
    void setSpeed(double speed);
    double servoAngleDeg() const { return servo_deg_; }

private:
    struct Change {
        double t;
        TankTargets targets;
    };
    Sample step();
    double delayed(double delay_s, TankTargets* out) const;
    // Advances the tow by one sample; returns the force it puts on the fish (drag and inertia).
    std::array<double, 3> towForce(double t, double dt);

    SimRigConfig config_;
    TankModel tank_;
    TailOscillator oscillator_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    Wrench offset_{};

    mutable std::mutex command_mutex_;
    TailWaveform pending_;
    bool has_pending_ = false;
    bool open_ = false;
    TowCommand pending_tow_;
    bool has_pending_tow_ = false;
    bool stop_tow_pending_ = false;

    quint64 k_ = 0;  // index of the next sample
    double servo_deg_ = 0.0;
    std::deque<Change> changes_;
    TankTargets magnitude_state_;  // thrust, lateral thrust, reflection after the lag
    double angle_state_deg_ = 0.0;
    double magnitude_alpha_ = 0.0;
    double angle_alpha_ = 0.0;
    quint64 frames_ = 0;
    std::array<double, 3> tow_target_{}, tow_velocity_{};  // m/s
    double tow_end_s_ = 0.0;  // the commanded velocity is held until then

    QElapsedTimer wall_;
    double wall_origin_virtual_s_ = 0.0;
};

// A mix of two 64-bit numbers into one seed (SplitMix64 finaliser).
quint64 mixSeed(quint64 seed, quint64 stream);

}  // namespace finlab
