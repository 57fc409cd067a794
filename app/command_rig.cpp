#include "command_rig.h"

#include "command_line.h"

namespace finlab::cli {

CommandRig::CommandRig(const QString& command, const RigOptions& options)
    : command_(command), options_(options), pipeline_(options.mapping)
{
}

int CommandRig::open(double tare_s, const OutageHandling* ride_out)
{
    QString message;
    rig_ = options_.makeRig(&message);
    if (!rig_)
        return fail(command_, message, kRuntimeFailure);
    installStopSignals();
    if (!rig_->open(&message))
        return fail(command_, message, kRuntimeFailure);
    loop_ = std::make_unique<AcquisitionLoop>(*rig_, pipeline_);
    if (tare_s <= 0.0)
        return kOk;
    const bool tared = ride_out ? loop_->tareRidingOut(tare_s, *ride_out, AcquisitionLoop::kTareAttempts, &message)
                                : loop_->tare(tare_s, &message, &stopRequested());
    loop_->setOutageHandling({});
    if (stopRequested().load()) {
        // Ctrl-C during the tare, or while it waited for a lost device: the operator's stop,
        // before anything was recorded, not a rig failure.
        rig_->close();  // centres the tail
        return interruptedInTheTare(command_);
    }
    if (!tared)
        return abort(message);
    return kOk;
}

int CommandRig::abort(const QString& why)
{
    rig_->close();  // centres the tail
    return fail(command_, why, kRuntimeFailure);
}

int interruptedInTheTare(const QString& command)
{
    err() << "finlab " << command << ": interrupted during the tare; nothing was recorded and the tail is centred"
          << Qt::endl;
    return kRuntimeFailure;
}

AcquisitionLoop::OutageObserver tareOutagePrinter(const QString& command, int patience_reads)
{
    return [command, patience_reads](bool lost, const QString& why) {
        if (lost)
            err() << "finlab " << command << ": " << why << "; waiting up to " << patience_reads
                  << " s for it to return (during the tare)" << Qt::endl;
        else
            err() << "finlab " << command << ": samples flow again; taring again" << Qt::endl;
    };
}

OutageHandling tareOutageWait(const QString& command, int patience_reads)
{
    OutageHandling wait;
    wait.patience_reads = patience_reads;
    wait.stop = &stopRequested();
    const AcquisitionLoop::OutageObserver say = tareOutagePrinter(command, patience_reads);
    wait.lost = [say](const QString& why) { say(true, why); };
    wait.recovered = [say](QString*) {
        say(false, {});
        return true;
    };
    return wait;
}

}  // namespace finlab::cli
