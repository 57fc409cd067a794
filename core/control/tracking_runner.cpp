#include "control/tracking_runner.h"

#include <algorithm>
#include <cmath>

namespace finlab {

QStringList trackingCsvColumns()
{
    return {"t_s", "reference_N", "forward_cycle_N", "estimate_N", "a_deg", "ff_deg", "fb_deg", "b_deg", "f_Hz",
            "saturated"};
}

void trackingCsvRow(const TrackingRow& row, std::vector<double>* values)
{
    *values = {toMicro(row.t_s), row.reference_N, row.forward_cycle_N, row.estimate_N, row.a_deg,
               row.ff_deg,       row.fb_deg,      row.b_deg,           row.f_hz,       row.saturated ? 1.0 : 0.0};
}

TrackingRunner::TrackingRunner(Rig& rig, TrackingConfig config)
    : rig_(rig), c_(std::move(config)), pid_(c_.pid), estimator_(c_.estimate)
{
    if (c_.smith)
        smith_.emplace(*c_.smith);
}

void TrackingRunner::setCsv(CsvWriter* csv)
{
    csv_ = csv;
    csv_->writeHeader(trackingCsvColumns());
}

double TrackingRunner::feedforwardAt(double t) const
{
    if (!c_.feedforward)
        return 0.0;
    const double tp = t + c_.preview_s;
    double force = c_.reference.at(tp);
    if (c_.ff_lag_s > 0.0) {
        const double d = 0.02;  // central difference over 40 ms: smooth enough for the half-sine's cusp
        force += c_.ff_lag_s * (c_.reference.at(tp + d) - c_.reference.at(std::max(0.0, tp - d))) / (tp + d - std::max(0.0, tp - d));
    }
    return c_.feedforward->amplitudeFor(force, c_.b_deg, c_.f_hz);
}

void TrackingRunner::consume(const ProcessedSample& s)
{
    if (finished_ || failed_)
        return;
    if (!started_) {
        started_ = true;
        t0_ = s.raw.t_s;
        a_cmd_ = s.raw.waveform.a_deg;
    }
    const double t = s.raw.t_s - t0_;
    if (saturated_)
        saturated_s_ += t - last_t_;
    last_t_ = t;
    const double y = estimator_.add(s);

    if (t >= next_control_t_ - 1e-9) {
        const double h = rows_.empty() ? 0.0 : t - last_control_t_;
        last_control_t_ = t;
        next_control_t_ = t + c_.control_period_s;
        const double a_max = c_.limits.maxAmplitude(c_.b_deg, c_.f_hz);
        pid_.setOutputLimits(0.0, a_max);
        const double r = c_.reference.at(t);
        ff_ = feedforwardAt(t);
        double y_fb = y;
        if (smith_)
            y_fb += smith_->advance(t);  // starts the model at the first call with the command in force
        double u;
        if (std::isnan(y)) {  // no estimate yet: open loop on the feedforward, or hold
            u = std::clamp(c_.feedforward ? ff_ : a_cmd_, 0.0, a_max);
            saturated_ = false;
        } else {
            if (!pid_started_) {
                // Bumpless only from a flapping tail: from rest there is no amplitude to continue,
                // and an integrator set to hold a = 0 against the first error would bias a weak
                // integral (the paper's Ki = 0.12) for the whole run.
                if (a_cmd_ > 0.0)
                    pid_.start(a_cmd_, r, y_fb, ff_);
                else
                    pid_.reset();
                pid_started_ = true;
            }
            const PidOutput out = pid_.update(r, y_fb, h, ff_);
            u = out.u;
            saturated_ = out.saturated;
        }
        fb_ = u - ff_;
        if (u != a_cmd_ || rows_.empty()) {
            QString why;
            if (!rig_.setWaveform({u, c_.b_deg, c_.f_hz}, &why)) {
                failed_ = true;
                error_ = QStringLiteral("the rig refused a = %1 deg: %2").arg(u).arg(why);
                rig_.centre();
                return;
            }
            a_cmd_ = u;
        }
        if (smith_)
            smith_->setCommand(u);
    }

    const TrackingRow row{t, c_.reference.at(t), s.forward_cycle_N, y, a_cmd_, ff_, fb_, c_.b_deg, c_.f_hz, saturated_};
    rows_.push_back(row);
    if (csv_) {
        trackingCsvRow(row, &csv_row_);
        csv_->writeRow(csv_row_);
        if (rows_.size() % 100 == 0 && !csv_->flush(&error_))
            failed_ = true;
    }
    if (t >= c_.duration_s - 1e-9)
        finished_ = true;
}

void TrackingRunner::stop()
{
    rig_.centre();
}

TrackingMetrics TrackingRunner::metrics() const
{
    TrackingMetrics m;
    double sq = 0.0, sq_after = 0.0;
    std::size_t n_after = 0;
    const double skip = c_.reference.firstCycleEnd();
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        const TrackingRow& r = rows_[i];
        if (!std::isfinite(r.forward_cycle_N))
            continue;
        const double e = r.reference_N - r.forward_cycle_N;
        sq += e * e;
        ++m.samples;
        if (i > 0)
            m.iae_Ns += std::abs(e) * (r.t_s - rows_[i - 1].t_s);
        if (r.t_s >= skip - 1e-9) {
            m.max_abs_error_N = std::max(m.max_abs_error_N, std::abs(e));
            sq_after += e * e;
            ++n_after;
        }
    }
    m.rmse_N = m.samples ? std::sqrt(sq / m.samples) : NAN;
    m.rmse_after_first_cycle_N = n_after ? std::sqrt(sq_after / n_after) : NAN;
    m.saturated_s = saturated_s_;
    return m;
}

}  // namespace finlab
