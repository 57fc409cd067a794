#pragma once
// One run of a controller on the rig, as the tuning panel keeps it for comparison.
#include <QString>

#include "control/pid_controller.h"
#include "control/tracking_job.h"

namespace finlab::ui {

struct TrackingRunRecord {
    QString name;        // e.g. "pi simc", "paper-ff-pi"
    QString controller;  // p, pi, pid, ff-p, ...
    PidGains gains;
    QString reference;   // the ForceReference spec
    TrackingJobResult result;
};

}  // namespace finlab::ui
