#include "experiment_cli.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <cmath>

#include "command_line.h"
#include "experiments/profile_runner.h"
#include "experiments/sweep_session.h"
#include "finlab_version.h"
#include "rig/pipeline.h"

namespace finlab::cli {

SampleRecorder::SampleRecorder(SampleCsvWriter& writer, double rate_hz, QStringList extra_columns)
    : writer_(writer), flush_every_(static_cast<quint64>(std::max(1.0, rate_hz))), extras_(!extra_columns.isEmpty())
{
}

void SampleRecorder::consume(const ProcessedSample& s) { record(s, extras_ ? forceVectorColumns(s) : std::vector<double>{}); }

void SampleRecorder::record(const ProcessedSample& s, const std::vector<double>& extra)
{
    if (failed_)
        return;
    ProcessedSample row = s;
    row.raw.t_s = std::round(s.raw.t_s * 1e6) / 1e6;  // to the microsecond: no float dust in the CSV
    writer_.write(row, extra);
    if (writer_.rows() % flush_every_ == 0 && !writer_.flush(&error_))
        failed_ = true;
}

bool SampleRecorder::flush(QString* error)
{
    if (failed_) {
        *error = error_;
        return false;
    }
    if (!writer_.flush(&error_)) {
        failed_ = true;
        *error = error_;
        return false;
    }
    return true;
}

QJsonObject rigOptionsJson(const RigOptions& o)
{
    return {{"rig", o.spec.toString()},
            {"fin", o.fin},
            {"seed", QString::number(o.seed)},
            {"bar_length_m", o.mapping.bar_length_m},
            {"force_source", ForceMapping::sourceName(o.mapping.source)},
            {"speed_limit_deg_Hz", o.speed_limit}};
}

QString rigOptionsFromJson(const QJsonObject& stored, const QCommandLineParser& p, RigOptions* o)
{
    const QJsonObject now = rigOptionsJson(*o);
    const struct { const char* option; const char* key; } pairs[] = {
        {"rig", "rig"}, {"fin", "fin"}, {"seed", "seed"}, {"bar-length", "bar_length_m"},
        {"force-source", "force_source"}, {"speed-limit", "speed_limit_deg_Hz"}};
    for (const auto& pair : pairs)
        if (p.isSet(pair.option) && now.value(pair.key) != stored.value(pair.key))
            return QStringLiteral("--%1: the session was started with %2 = %3; resume it with the same value")
                .arg(pair.option, pair.key,
                     stored.value(pair.key).isDouble() ? QString::number(stored.value(pair.key).toDouble())
                                                       : stored.value(pair.key).toString());
    QString message = RigSpec::parse(stored.value("rig").toString(), &o->spec);
    if (!message.isEmpty())
        return "metadata.json: rig: " + message;
    o->fin = stored.value("fin").toString();
    bool ok = false;
    o->seed = stored.value("seed").toString().toULongLong(&ok);
    if (!ok)
        return QStringLiteral("metadata.json: seed: not a whole number");
    o->mapping.bar_length_m = stored.value("bar_length_m").toDouble(o->mapping.bar_length_m);
    if (!ForceMapping::parseSource(stored.value("force_source").toString(), &o->mapping.source))
        return QStringLiteral("metadata.json: force_source: unknown");
    o->speed_limit = stored.value("speed_limit_deg_Hz").toDouble(o->speed_limit);
    return {};
}

int runProfileSession(const ProfileSession& s)
{
    const QString& cmd = s.command;
    QString message;
    std::unique_ptr<Rig> rig = s.rig_options.makeRig(&message);
    if (!rig)
        return fail(cmd, message, kRuntimeFailure);
    if (!QDir().mkpath(s.dir))
        return fail(cmd, s.dir + ": cannot create the folder", kRuntimeFailure);
    installStopSignals();
    if (!rig->open(&message))
        return fail(cmd, message, kRuntimeFailure);
    AcquisitionPipeline pipeline(s.rig_options.mapping);
    AcquisitionLoop loop(*rig, pipeline);
    auto runtimeFailure = [&](const QString& why) {
        rig->close();  // centres the tail
        return fail(cmd, why, kRuntimeFailure);
    };
    if (s.tare_s > 0.0 && !loop.tare(s.tare_s, &message))
        return runtimeFailure(message);

    const QJsonObject metadata{{"software", QStringLiteral("FinLab %1").arg(FINLAB_VERSION)},
                               {"command", cmd},
                               {"rig", rig->metadata()},
                               {"fin", s.rig_options.fin},
                               {"seed", QString::number(s.rig_options.seed)},
                               {"rig_options", rigOptionsJson(s.rig_options)},
                               {"parameters", s.parameters},
                               {"tare_s", s.tare_s},
                               {"started_utc", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    const QString dir(QDir(s.dir).absolutePath());
    if (!SweepSession::writeJson(QDir(dir).filePath("metadata.json"), metadata, &message))
        return runtimeFailure(message);
    SampleCsvWriter samples;
    const QString samples_path = QDir(dir).filePath("samples.csv");
    if (!samples.open(samples_path, {rig->metadata(), pipeline.mapping(), pipeline.tare(), s.parameters},
                      forceVectorColumnNames(), &message))
        return runtimeFailure(message);
    SampleRecorder recorder(samples, rig->sampleRateHz(), forceVectorColumnNames());
    loop.addConsumer(&recorder);
    for (SampleConsumer* m : s.meters)
        loop.addConsumer(m);

    ProfileRunner runner(*rig, s.profile, s.duration_s);
    QElapsedTimer wall;
    wall.start();
    const bool ok = runner.run(loop, &message, &stopRequested());
    rig->close();
    QString io_error;
    const bool closed = samples.close(&io_error) && !recorder.failed();
    if (!ok)
        return fail(cmd, message + QStringLiteral(" (%1 samples kept in %2)").arg(samples.rows()).arg(samples_path),
                    kRuntimeFailure);
    if (!closed)
        return fail(cmd, recorder.failed() ? recorder.error() : io_error, kRuntimeFailure);
    out() << "recorded " << samples.rows() << " samples (" << formatDuration(samples.rows() / rig->sampleRateHz()) << ") to "
          << samples_path << " in " << wall.elapsed() << " ms" << Qt::endl;
    if (runner.aborted()) {
        err() << "finlab " << cmd << ": interrupted; the tail is centred and the samples so far are in " << samples_path
              << Qt::endl;
        return kRuntimeFailure;
    }
    return kOk;
}

QString formatDuration(double seconds)
{
    if (seconds < 60.0)
        return QString::number(seconds, 'f', 1) + " s";
    const long s = std::lround(seconds);
    return QStringLiteral("%1:%2:%3").arg(s / 3600).arg((s / 60) % 60, 2, 10, QLatin1Char('0')).arg(s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace finlab::cli
