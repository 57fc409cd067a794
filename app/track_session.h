#pragma once
// One tracking run of `finlab track`, from parsed options to DIR/track.csv and DIR/metrics.json.
#include <QJsonObject>
#include <optional>

#include "control/controller_spec.h"
#include "control/tracking_runner.h"
#include "rig_options.h"

namespace finlab::cli {

struct TrackRequest {
    RigOptions rig;
    ControllerSpec controller;
    TrackingConfig config;            // feedforward: the static model's, when one was given
    std::optional<PidGains> gains;    // --gains
    std::optional<FopdtModel> fopdt;  // --fopdt
    TuningRule rule = TuningRule::Simc;
    double tare_s = 2.0;
    QString gains_source;             // filled by prepareTrack: "--gains", "paper", "simc on FILE", …
};

struct TrackOutcome {
    TrackingMetrics metrics;
    bool completed = false;
};

// Resolves the gains and the controller's parts and refuses what cannot run: a missing model, a
// reference below 0 N or above what the static model (or the FOPDT gain) reaches within the rig's
// limits. Empty *message means ready.
bool prepareTrack(TrackRequest* req, QString* message);

// Runs on a fresh rig built from req.rig (so two runs with one seed see the same noise), writes
// DIR/track.csv and DIR/metrics.json and prints the metrics. Returns the exit code.
int runTrackSession(const TrackRequest& req, const QString& dir, TrackOutcome* outcome, bool quiet = false);

}  // namespace finlab::cli
