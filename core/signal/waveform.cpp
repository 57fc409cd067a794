#include "signal/waveform.h"

#include <cmath>
#include <numbers>

namespace finlab {

double thetaAt(const TailWaveform& w, double phase_cycles)
{
    return w.b_deg + w.a_deg * std::sin(2.0 * std::numbers::pi * phase_cycles);
}

void TailOscillator::advance(double dt_s)
{
    if (waveform_.f_hz > 0.0)
        phase_cycles_ += waveform_.f_hz * dt_s;
}

double TailOscillator::thetaDeg() const { return thetaAt(waveform_, phase_cycles_); }

}  // namespace finlab
