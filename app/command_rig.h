#pragma once
// The rig a headless command drives, from the options to a tared acquisition loop.
#include <QString>
#include <memory>

#include "rig/acquisition.h"
#include "rig/pipeline.h"
#include "rig_options.h"

namespace finlab::cli {

// Built from the command's rig options, opened once the stop signals are installed, read through
// an acquisition loop on the options' force mapping. A failure after the opening closes the rig
// first, which centres the tail.
class CommandRig {
public:
    CommandRig(const QString& command, const RigOptions& options);
    CommandRig(const CommandRig&) = delete;  // the loop refers to this object's pipeline
    CommandRig& operator=(const CommandRig&) = delete;

    // kOk when the rig is open and, for tare_s > 0, tared over tare_s seconds; otherwise the
    // exit code (kRuntimeFailure), with "finlab COMMAND: why" on stderr and the tail centred.
    // With `ride_out` a tare that an outage interrupts is waited out and taken again (up to three
    // tares in all); after such an outage the loop keeps that handling until given another.
    int open(double tare_s, const OutageHandling* ride_out = nullptr);
    // Closes the rig (the tail is centred) and fails the command with `why`: kRuntimeFailure.
    int abort(const QString& why);

    Rig& rig() { return *rig_; }
    AcquisitionPipeline& pipeline() { return pipeline_; }
    AcquisitionLoop& loop() { return *loop_; }

private:
    QString command_;
    RigOptions options_;
    std::unique_ptr<Rig> rig_;
    AcquisitionPipeline pipeline_;
    std::unique_ptr<AcquisitionLoop> loop_;
};

}  // namespace finlab::cli
