#pragma once
// One run of a controller on the rig, as the tuning panel keeps it for comparison.
#include <QString>

#include "control/pid_controller.h"
#include "control/tracking_files.h"
#include "control/tracking_job.h"

namespace finlab::ui {

struct TrackingRunRecord {
    QString name;        // e.g. "pi simc", "paper-ff-pi"
    QString controller;  // p, pi, pid, ff-p, ...
    PidGains gains;
    QString reference;   // the ForceReference spec
    TrackingJobResult result;
    // What saving the run writes besides its rows: the rig, the source of the gains, and the
    // configuration it ran with.
    TrackingRunInfo info;
    TrackingConfig config;
};

}  // namespace finlab::ui
