#pragma once
// Fitting K e^(-L s) / (tau s + 1) to step tests. Each record (a file, or a stretch of one) is
// simulated from its first sample with its own output offset; K, tau and L are shared, so
// repeats of the same step, in one record or several, are fitted jointly.
#include <QString>
#include <vector>

#include "identification/fopdt_model.h"

namespace finlab {

struct StepRecord {
    QString source;  // file name, for messages
    std::vector<double> t, u, y;
};

struct StepEdge {
    std::size_t index = 0;  // first sample at the new input level
    double u_before = 0.0, u_after = 0.0;
};

// The steps of a record: jumps between two samples larger than half the largest jump, provided
// that one is at least a quarter of the input's range. Empty (with *why set) when the input never
// steps.
std::vector<StepEdge> findSteps(const StepRecord& r, QString* why);

struct FopdtFitOptions {
    int max_function_evaluations = 2000;
};

struct FopdtFitResult {
    FopdtModel model;
    FopdtModel start;               // the two-point estimate the search started from
    std::vector<double> offsets;    // per record: y at rest, y = offset + K z(t)
    std::vector<std::vector<double>> fitted, residuals;  // per record, per sample
    std::size_t steps = 0, samples = 0;
    int evaluations = 0;
    double rmse = 0.0;
    double residual_lag1 = 0.0;  // autocorrelation: far from 0, the standard errors are optimistic
};

// Two-point estimate on one step (28.3 % and 63.2 % of the change): tau = 1.5 (t63 - t28),
// L = t63 - tau, times from the middle of the sample interval where the input jumps.
FopdtModel twoPointEstimate(const StepRecord& r, const StepEdge& edge, std::size_t window_end);

// Two-point start on the first step, then Levenberg-Marquardt on (K, ln tau, ln L, offsets):
// the logarithms keep tau and L positive. Fails (false, *error) when a record never steps or
// is too short.
bool fitFopdt(const std::vector<StepRecord>& records, const FopdtFitOptions& options, FopdtFitResult* out,
              QString* error);

}  // namespace finlab
