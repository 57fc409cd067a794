#pragma once
// The static model turned round for feedforward: the amplitude a that gives a wanted force at a
// held offset b and frequency f, within the rig's limits. The model is taken at steady state
// (every time derivative zero): a feedforward command is a held waveform.
#include <QString>

#include "identification/static_model.h"
#include "rig/rig_limits.h"

namespace finlab {

struct FeedforwardCommand {
    double a_deg = 0.0;
    double force = 0.0;  // the model's force at a_deg (equal to the wanted force)
};

class StaticModelInverse {
public:
    // With `stay_in_fitted_range` the amplitude is also kept inside the a range the model was
    // fitted on: beyond it a polynomial basket extrapolates wildly.
    StaticModelInverse(StaticModel model, RigLimits limits, bool stay_in_fitted_range = true);

    // The smallest amplitude in the allowed range whose steady-state force is `force`. Returns
    // false with *error (naming the reachable range) when no allowed amplitude gives it, or when
    // b or f is outside the rig's limits.
    bool amplitudeFor(double force, double b_deg, double f_hz, FeedforwardCommand* out, QString* error) const;

    // The amplitudes allowed at (b, f), and the model's force over them.
    bool allowedAmplitudes(double b_deg, double f_hz, double* a_lo, double* a_hi, QString* error) const;

    const StaticModel& model() const { return model_; }
    const RigLimits& limits() const { return limits_; }

private:
    StaticModel model_;
    RigLimits limits_;
    bool stay_in_fitted_range_;
};

}  // namespace finlab
