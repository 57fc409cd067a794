#include "control/tracking_job.h"

#include "control/tracking_files.h"

namespace finlab {

QString referenceOutOfReach(const TrackingConfig& c, const Feedforward* model, const FopdtPlant* fopdt)
{
    const double lo = c.reference.minOver(c.duration_s), hi = c.reference.maxOver(c.duration_s);
    if (lo < 0.0)
        return QStringLiteral("reference goes down to %1 N: the loop pushes forward, it cannot hold a force below 0 N").arg(lo);
    const double a_max = c.limits.maxAmplitude(c.b_deg, c.f_hz);
    if (model) {
        const double reach = model->maxForce(c.b_deg, c.f_hz);
        if (hi > reach)
            return QStringLiteral("reference reaches %1 N, beyond the rig's reach at b = %2 deg, f = %3 Hz: "
                                  "the static model gives at most %4 N with a <= %5 deg")
                .arg(hi).arg(c.b_deg).arg(c.f_hz).arg(reach, 0, 'g', 4).arg(a_max);
    } else if (fopdt) {
        const double reach = fopdt->K * a_max;
        if (hi > reach)
            return QStringLiteral("reference reaches %1 N, beyond the rig's reach at b = %2 deg, f = %3 Hz: "
                                  "the FOPDT gain gives at most %4 N with a <= %5 deg")
                .arg(hi).arg(c.b_deg).arg(c.f_hz).arg(reach, 0, 'g', 4).arg(a_max);
    }
    return {};
}

bool runTracking(Rig& rig, AcquisitionLoop& loop, const TrackingConfig& c, double pre_roll_s, CsvWriter* csv,
                 const std::function<bool()>& stop_requested, TrackingJobResult* result)
{
    TrackingJobResult& r = *result;
    r = TrackingJobResult{};
    if (pre_roll_s > 0.0 && c.feedforward) {
        const double a0 = c.feedforward->amplitudeFor(c.reference.at(0.0), c.b_deg, c.f_hz);
        if (!rig.setWaveform({a0, c.b_deg, c.f_hz}, &r.error)) {
            r.device_ok = false;
            rig.centre();
            return false;
        }
        double t_end = -1.0;
        if (!loop.runUntil(
                [&](const ProcessedSample& s) {
                    if (t_end < 0.0)
                        t_end = s.raw.t_s + pre_roll_s;
                    return stop_requested() || s.raw.t_s >= t_end - 1e-9;
                },
                &r.error)) {
            r.device_ok = false;
            rig.centre();
            return false;
        }
        r.pre_roll_done = true;
        r.pre_roll_a_deg = a0;
        if (csv)
            csv->writeMeta("pre_roll", trackingPreRollNote(pre_roll_s, a0));
    }
    TrackingRunner runner(rig, c);
    if (csv)
        runner.setCsv(csv);
    loop.addConsumer(&runner);
    r.device_ok = loop.runUntil(
        [&](const ProcessedSample&) {
            r.interrupted = stop_requested();
            return r.interrupted || runner.finished();
        },
        &r.error);
    loop.removeConsumer(&runner);
    runner.stop();
    r.rows = runner.rows();
    r.metrics = runner.metrics();
    r.runner_failed = runner.failed();
    if (r.device_ok && r.runner_failed)
        r.error = runner.error();
    r.completed = r.device_ok && !r.interrupted && !r.runner_failed && runner.finished();
    return r.completed;
}

}  // namespace finlab
