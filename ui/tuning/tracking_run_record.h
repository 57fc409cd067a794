#pragma once
// One run of a controller on the rig, as the tuning panel keeps it for comparison.
#include <QString>

#include "control/tracking_files.h"
#include "control/tracking_job.h"

namespace finlab::ui {

struct TrackingRunRecord {
    QString name;  // e.g. "pi simc", "paper-ff-pi"
    TrackingJobResult result;
    // The rig, the controller and the source of its gains; the configuration it ran with (the
    // gains in config.pid.gains, the reference in config.reference). Saving writes them all.
    TrackingRunInfo info;
    TrackingConfig config;
    QString saved_dir;  // the session folder the run was written to; empty while it is not saved
};

}  // namespace finlab::ui
