#pragma once
// The commands a tail may be given: |b| <= b_max, 0 <= a <= amplitude_sum_max - |b|,
// a * f <= speed_limit (peak servo speed 2 pi f a deg/s). Every command is checked against these
// before it reaches a servo; a refused command is reported, never silently changed.
#include <QString>

#include "rig/tow.h"
#include "signal/waveform.h"

namespace finlab {

struct RigLimits {
    double b_max_deg = 20.0;
    double amplitude_sum_max_deg = 60.0;  // a + |b|
    // a * f in deg*Hz. The paper quotes f < 82 / a, yet its best regime (60 deg, 1.4 Hz) is 84:
    // the default keeps that point inside.
    double speed_limit_deg_hz = 84.0;
    double f_max_hz = 20.0;
    static constexpr double tolerance = 1e-9;  // 60 * 1.4 is 84.00000000000001 in doubles
    TowLimits tow;  // for a rig that can tow (Rig::canTow)

    // Empty when the waveform is allowed; otherwise one sentence naming the offending field.
    QString check(const TailWaveform& w) const;
    QString checkAngle(double theta_deg) const;
    bool allows(const TailWaveform& w) const { return check(w).isEmpty(); }
    double maxAmplitude(double b_deg, double f_hz) const;
};

}  // namespace finlab
