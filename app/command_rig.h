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
    // With `ride_out` (e.g. tareOutageWait()) a tare that an outage interrupts is waited out and
    // taken again (up to three tares in all). Ctrl-C during the tare, or during that wait, ends
    // the command with interruptedInTheTare(). The loop has no outage handling afterwards: what
    // rides outages out after the tare is the command's to say.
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

// "finlab COMMAND: interrupted during the tare; nothing was recorded and the tail is centred" on
// stderr (the tail is the caller's to centre): kRuntimeFailure, as for any interrupted run.
int interruptedInTheTare(const QString& command);

// A command's tare that waits a lost device out for `patience_reads` failed reads of 1 s (Ctrl-C
// ends the wait), saying so on stderr: "finlab COMMAND: why; waiting up to N s for it to return
// (during the tare)", then "finlab COMMAND: samples flow again; taring again". As a handling for
// CommandRig::open, or as the loop's outage observer when a job tares (tareWaitingOut).
OutageHandling tareOutageWait(const QString& command, int patience_reads = OutageHandling::kDefaultPatienceReads);
AcquisitionLoop::OutageObserver tareOutagePrinter(const QString& command,
                                                  int patience_reads = OutageHandling::kDefaultPatienceReads);

}  // namespace finlab::cli
