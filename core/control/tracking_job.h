#pragma once
// One tracking run on an open rig and its acquisition loop, as `finlab track` and the window's
// tuning panel run it: an optional pre-roll at the feedforward's amplitude for r(0), then the
// TrackingRunner until the run's duration is over or `stop_requested` says so; the tail is
// centred at the end however it ends. Event-driven: it runs in virtual time on SimRig.
#include <functional>

#include "control/tracking_runner.h"

namespace finlab {

struct TrackingJobResult {
    std::vector<TrackingRow> rows;
    TrackingMetrics metrics;
    bool device_ok = true;      // false: the rig failed (error says why)
    bool runner_failed = false; // the runner refused a command (error says why)
    bool interrupted = false;   // stop_requested before the end
    bool completed = false;
    bool pre_roll_done = false;
    double pre_roll_a_deg = 0.0;
    QString error;
};

// Empty when the loop can follow c.reference over c.duration_s at c.b_deg, c.f_hz, otherwise one
// sentence starting "reference ...": a reference below 0 N (the loop pushes forward), or above what
// the static model (`model`, preferred) or the FOPDT gain (`fopdt`) reaches within the rig's
// limits. Either may be null.
QString referenceOutOfReach(const TrackingConfig& c, const Feedforward* model, const FopdtPlant* fopdt);

// `csv` may be null; when given, the runner writes its rows there and a "pre_roll" metadata
// line follows a pre-roll. Returns result.completed.
bool runTracking(Rig& rig, AcquisitionLoop& loop, const TrackingConfig& config, double pre_roll_s, CsvWriter* csv,
                 const std::function<bool()>& stop_requested, TrackingJobResult* result);

}  // namespace finlab
