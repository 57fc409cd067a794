#pragma once
// The tail command of the paper: theta(t) = b + a * sin(2 pi f t).

namespace finlab {

struct TailWaveform {
    double a_deg = 0.0;  // amplitude
    double b_deg = 0.0;  // offset
    double f_hz = 0.0;   // flapping frequency

    bool isFlapping() const { return a_deg > 0.0 && f_hz > 0.0; }
    bool operator==(const TailWaveform&) const = default;
};

// Phase-continuous generator: changing a, b or f never makes theta jump in phase, only in the
// value the new a and b give at the current phase. The phase is counted in whole cycles since
// start so that cycle averaging can use it directly.
class TailOscillator {
public:
    void setWaveform(const TailWaveform& w) { waveform_ = w; }
    const TailWaveform& waveform() const { return waveform_; }

    void advance(double dt_s);
    double phaseCycles() const { return phase_cycles_; }
    double thetaDeg() const;
    void reset() { phase_cycles_ = 0.0; }

private:
    TailWaveform waveform_;
    double phase_cycles_ = 0.0;
};

double thetaAt(const TailWaveform& w, double phase_cycles);

}  // namespace finlab
