#pragma once
// Dead-time compensation on the identified FOPDT: the controller is fed
//   y + ŷ(t) - ŷ(t - L),  ŷ = K u / (τ s + 1) run on the commands actually applied,
// so it sees what the plant will do once the delay has passed. The model's offset cancels in the
// difference, so a static nonlinearity of the plant (the force onset at small amplitude) only
// matters through the slope K.
#include "control/delay_line.h"
#include "control/fopdt_model.h"

namespace finlab {

class SmithPredictor {
public:
    explicit SmithPredictor(FopdtModel model) : m_(model), delay_(model.L_s, 0.0) {}

    // Starts the model at rest at t with the command u already in force (no correction yet).
    void start(double t_s, double u);
    // Advances the delay-free model to t with the command applied since the last call, and
    // returns the correction ŷ(t) - ŷ(t - L) to add to the measurement.
    double advance(double t_s);
    // The command that the model is given from now on.
    void setCommand(double u) { u_ = u; }
    const FopdtModel& model() const { return m_; }

private:
    FopdtModel m_;
    DelayLine delay_;
    double x_ = 0.0;  // delay-free model output
    double u_ = 0.0;
    double t_ = 0.0;
    bool started_ = false;
};

}  // namespace finlab
