#pragma once
// P, PI and PID in parallel form, time in seconds:
//   u = ff + Kp (b r - y) + Ki ∫(r - y) dt + Kd d/dt (c r - y) / (Tf s + 1)
// The output (the tail amplitude, deg) is bounded to [u_min, u_max]; the integrator is kept from
// winding up on that bound by back-calculation (tracking time Tt) or by conditional clamping.
// Discretised as in Åström & Hägglund (Advanced PID Control, ch. 3): backward difference for the
// filtered derivative, forward Euler for the integral, the integral updated after the output.
#include <QString>

namespace finlab {

struct PidGains {
    double Kp = 0.0;  // deg/N
    double Ki = 0.0;  // deg/(N s)
    double Kd = 0.0;  // deg s/N

    // Empty when every gain is a finite number >= 0, otherwise the sentence naming the gain.
    QString check() const;
    double Ti() const { return Ki > 0.0 ? Kp / Ki : 0.0; }  // 0: no integral action
    double Td() const { return Kp > 0.0 ? Kd / Kp : 0.0; }
};

enum class AntiWindup { BackCalculation, Clamping };

struct PidSettings {
    PidGains gains;
    double setpoint_weight_b = 1.0;  // on the proportional term
    double setpoint_weight_c = 0.0;  // on the derivative term (0: no derivative kick)
    // Derivative filter time constant. When <= 0 it is Td / N (Kd / (Kp N)).
    double Tf_s = 0.0;
    double N = 10.0;
    AntiWindup anti_windup = AntiWindup::BackCalculation;
    // Back-calculation tracking time. When <= 0: Ti for PI, sqrt(Ti Td) for PID.
    double Tt_s = 0.0;
    double u_min = 0.0;
    double u_max = 60.0;

    double filterTime() const;
    double trackingTime() const;
};

struct PidOutput {
    double u = 0.0;       // bounded output: ff + fb, clamped
    double fb = 0.0;      // feedback share of u (u - ff)
    double unbounded = 0.0;
    bool saturated = false;
};

class PidController {
public:
    explicit PidController(PidSettings s = {}) : s_(s) {}

    const PidSettings& settings() const { return s_; }
    // The output bound may move while running (it depends on b and f).
    void setOutputLimits(double u_min, double u_max) { s_.u_min = u_min; s_.u_max = u_max; }

    // Bumpless start: with an integrator, its state is set so that the first output is u_now
    // (for these r, y, ff); a P controller has no state to absorb the step and starts from its law.
    void start(double u_now, double r, double y, double ff = 0.0);
    void reset();

    // One step of h seconds (the time since the previous step; ignored on the first one).
    PidOutput update(double r, double y, double h_s, double ff = 0.0);

    double integral() const { return I_; }
    double derivative() const { return D_; }

private:
    PidSettings s_;
    double I_ = 0.0;
    double D_ = 0.0;
    double prev_d_signal_ = 0.0;
    bool started_ = false;
};

}  // namespace finlab
