#pragma once
// Closed-loop force tracking on any rig, as an event-driven consumer of AcquisitionLoop: at each
// control instant (every sample, or every control_period_s) it reads the thrust estimate, runs
// the controller (feedforward + PID, optionally through a Smith predictor) and commands the tail
// amplitude at a fixed offset b and frequency f. The amplitude is bounded to
// [0, RigLimits::maxAmplitude(b, f)], so every command is one the rig accepts.
//
// Start is bumpless: until the estimate is valid the command is the feedforward (or the amplitude
// already in force); at the first valid estimate, if the tail is flapping, the integrator is set
// so the output continues from the current amplitude (from rest it starts at zero). stop()
// centres the tail.
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "control/feedforward.h"
#include "control/fopdt_plant.h"
#include "control/force_reference.h"
#include "control/pid_controller.h"
#include "control/smith_predictor.h"
#include "control/thrust_estimator.h"
#include "io/csv_writer.h"
#include "rig/acquisition.h"

namespace finlab {

struct TrackingConfig {
    ForceReference reference;
    PidSettings pid;  // u_min / u_max are set from the rig's limits
    std::shared_ptr<const Feedforward> feedforward;  // may be null
    std::optional<FopdtPlant> smith;                 // dead-time compensator on this model
    ThrustEstimate estimate = ThrustEstimate::FullCycle;
    double control_period_s = 0.0;  // 0: every sample
    double b_deg = 0.0;
    double f_hz = 1.4;
    // Feedforward on the known reference: F⁻¹(r(t + preview) + ff_lag · ṙ(t + preview)). With
    // preview = L and ff_lag = τ of the FOPDT it inverts the plant's dynamics as well as its
    // static map (0, 0: the paper's static feedforward).
    double preview_s = 0.0;
    double ff_lag_s = 0.0;
    double duration_s = 0.0;
    RigLimits limits;
};

struct TrackingRow {
    double t_s, reference_N, forward_cycle_N, estimate_N, a_deg, ff_deg, fb_deg, b_deg, f_hz;
    bool saturated;
};

struct TrackingMetrics {
    double rmse_N = 0.0;               // over every sample with a cycle mean
    double iae_Ns = 0.0;
    double max_abs_error_N = 0.0;      // after the reference's first cycle
    double rmse_after_first_cycle_N = 0.0;
    double saturated_s = 0.0;
    std::size_t samples = 0;
};

QStringList trackingCsvColumns();
// One row in trackingCsvColumns() order, into `values` (kept by the caller: no allocation).
void trackingCsvRow(const TrackingRow& row, std::vector<double>* values);

class TrackingRunner final : public SampleConsumer {
public:
    TrackingRunner(Rig& rig, TrackingConfig config);

    // Rows also go to `csv` (header written here), flushed about once a second.
    void setCsv(CsvWriter* csv);
    void consume(const ProcessedSample& s) override;
    bool finished() const { return finished_ || failed_; }
    bool failed() const { return failed_; }
    const QString& error() const { return error_; }
    void stop();  // centres the tail

    const std::vector<TrackingRow>& rows() const { return rows_; }
    TrackingMetrics metrics() const;
    const TrackingConfig& config() const { return c_; }

private:
    double feedforwardAt(double t) const;

    Rig& rig_;
    TrackingConfig c_;
    PidController pid_;
    ThrustEstimator estimator_;
    std::optional<SmithPredictor> smith_;
    CsvWriter* csv_ = nullptr;
    std::vector<TrackingRow> rows_;
    std::vector<double> csv_row_;

    bool started_ = false, pid_started_ = false, finished_ = false, failed_ = false;
    QString error_;
    double t0_ = 0.0, last_t_ = 0.0, last_control_t_ = 0.0, next_control_t_ = 0.0;
    double a_cmd_ = 0.0, ff_ = 0.0, fb_ = 0.0;
    bool saturated_ = false;
    double saturated_s_ = 0.0;
};

}  // namespace finlab
