#pragma once
// What an experiment session's metadata.json holds, built in one place so that `finlab sweep`,
// `finlab modulate`, `finlab step` and the GUI's wizards write the same files (and resume each
// other's sessions).
#include <QJsonObject>
#include <QString>

#include "experiments/sweep_plan.h"
#include "rig/force_mapping.h"
#include "rig/rig_spec.h"

namespace finlab {

// The rig options a session was started with, to resume it on the same rig:
// {rig, fin, seed, bar_length_m, force_source, speed_limit_deg_Hz}.
QJsonObject rigOptionsRecord(const QString& rig_spec, const QString& fin, quint64 seed, const ForceMapping& mapping,
                             double speed_limit_deg_hz);
// The same record for an open rig, from its spec, its metadata() (fin, seed) and its limits.
QJsonObject rigOptionsRecord(const RigSpec& spec, const QJsonObject& rig_metadata, const ForceMapping& mapping,
                             const RigLimits& limits);

// software, rig, fin, seed, rig_options, plan, tare_s (SweepSession adds the start time).
QJsonObject sweepSessionMetadata(const QJsonObject& rig_metadata, const QJsonObject& rig_options,
                                 const SweepPlan& plan, double tare_s);
// software, command ("modulate" or "step"), rig, fin, seed, rig_options, parameters, tare_s,
// started_utc.
QJsonObject profileSessionMetadata(const QString& command, const QJsonObject& rig_metadata,
                                   const QJsonObject& rig_options, const QJsonObject& parameters, double tare_s);

}  // namespace finlab
