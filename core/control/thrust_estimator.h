#pragma once
// The mean thrust the loop closes on. The pipeline's full-cycle mean (forward_cycle_N) is the
// paper's measure; its window adds about half a cycle of delay (0.36 s at 1.4 Hz). The forward
// force's periodic part is at 2f (each half-stroke pushes alike), so a window of half a cycle
// removes it just as well and halves that delay, at the cost of averaging half as many samples
// (noise up by about √2). Reuses CycleAverager with a half-cycle window in phase.
#include <QString>

#include "rig/sample.h"
#include "signal/cycle_averager.h"

namespace finlab {

enum class ThrustEstimate { FullCycle, HalfCycle };

bool parseThrustEstimate(const QString& name, ThrustEstimate* out);
QString thrustEstimateName(ThrustEstimate e);

class ThrustEstimator {
public:
    explicit ThrustEstimator(ThrustEstimate kind = ThrustEstimate::FullCycle);
    // The estimate after this sample; NaN until its window is full.
    double add(const ProcessedSample& s);
    ThrustEstimate kind() const { return kind_; }

private:
    ThrustEstimate kind_;
    CycleAverager half_;
};

}  // namespace finlab
