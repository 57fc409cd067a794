#pragma once
// The options every rig-driving command shares (--rig, --fin, --seed, ...) and the rig they build.
#include <QCommandLineParser>
#include <memory>

#include "rig/force_mapping.h"
#include "rig/rig.h"
#include "rig/rig_spec.h"

namespace finlab::cli {

struct RigOptions {
    RigSpec spec;
    QString fin;
    quint64 seed = 1;
    double speed_limit = RigLimits{}.speed_limit_deg_hz;
    ForceMapping mapping;
    double sim_speed = 0.0;  // simulator only: 0 = virtual time

    static void addTo(QCommandLineParser& parser);
    // Empty on success, otherwise the message naming the option.
    QString readFrom(const QCommandLineParser& parser);
    RigLimits limits() const;
    // Builds (but does not open) the rig; nullptr with *error set when it cannot be built.
    std::unique_ptr<Rig> makeRig(QString* error) const;
};

}  // namespace finlab::cli
