#include "experiments/profile_job.h"

#include <QDir>

#include "experiments/sample_recorder.h"
#include "experiments/session_metadata.h"
#include "experiments/sweep_session.h"
#include "io/json_file.h"
#include "io/sample_csv.h"
#include "session/session_folder.h"

namespace finlab {

QString ProfileJob::samplesPath() const { return QDir(QDir(spec_.dir).absolutePath()).filePath("samples.csv"); }

bool ProfileJob::run(AcquisitionLoop& loop, const std::atomic<bool>* stop, QString* error)
{
    Rig& rig = loop.rig();
    aborted_ = has_samples_file_ = false;
    rows_ = 0;
    auto failure = [&](const QString& why) {
        rig.centre();
        *error = why;
        return false;
    };
    if (!QDir().mkpath(spec_.dir))
        return failure(spec_.dir + ": cannot create the folder");
    if (const QString file = sessionFileIn(spec_.dir); !file.isEmpty())
        return failure(QStringLiteral("%1: already holds a session (%2); a new run would write over it").arg(spec_.dir, file));
    QString message;
    // A device lost during the tare, before anything is measured, is waited out and the tare
    // taken again; during the run an outage ends it (the profile cannot be taken up again).
    const bool tared =
        spec_.tare_s <= 0.0 || loop.tareWaitingOut(spec_.tare_s, OutageHandling::kDefaultPatienceReads, stop, &message);
    if (stop && stop->load()) {
        // Stopped during the tare, or while it waited for a lost device: the operator's abort,
        // before anything was recorded, not a failure of the rig.
        rig.centre();
        aborted_ = true;
        return true;
    }
    if (!tared)
        return failure(message);
    const QJsonObject metadata =
        profileSessionMetadata(spec_.command, rig.metadata(), spec_.rig_options, spec_.parameters, spec_.tare_s);
    if (!saveJsonFile(QDir(QDir(spec_.dir).absolutePath()).filePath("metadata.json"), metadata, &message))
        return failure(message);
    SampleCsvWriter samples;
    if (!samples.open(samplesPath(), {rig.metadata(), loop.pipeline().mapping(), loop.pipeline().tare(), spec_.parameters},
                      forceVectorColumnNames(), &message))
        return failure(message);
    has_samples_file_ = true;
    SampleRecorder recorder(samples, rig.sampleRateHz(), forceVectorColumnNames());
    loop.addConsumer(&recorder);
    for (SampleConsumer* c : consumers_)
        loop.addConsumer(c);

    ProfileRunner runner(rig, spec_.profile, spec_.duration_s);
    const bool ok = runner.run(loop, &message, stop);
    loop.removeConsumer(&recorder);
    for (SampleConsumer* c : consumers_)
        loop.removeConsumer(c);
    rig.centre();
    QString io_error;
    const bool closed = samples.close(&io_error) && !recorder.failed();
    rows_ = samples.rows();
    aborted_ = runner.aborted();
    if (!ok)
        return failure(message + QStringLiteral(" (%1 samples kept in %2)").arg(rows_).arg(samplesPath()));
    if (!closed)
        return failure(recorder.failed() ? recorder.error() : io_error);
    return true;
}

}  // namespace finlab
