#include "experiment_cli.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <cmath>

#include "command_line.h"
#include "command_rig.h"
#include "experiments/profile_job.h"
#include "experiments/session_metadata.h"
#include "rig/pipeline.h"

namespace finlab::cli {

QJsonObject rigOptionsJson(const RigOptions& o)
{
    return rigOptionsRecord(o.spec.toString(), o.fin, o.seed, o.mapping, o.speed_limit);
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
    CommandRig device(cmd, s.rig_options);
    if (const int failed = device.open(0.0); failed != kOk)  // the job tares
        return failed;
    Rig& rig = device.rig();
    AcquisitionLoop& loop = device.loop();
    loop.setOutageObserver(tareOutagePrinter(cmd));  // the job waits a device lost in its tare out
    ProfileJob job({cmd, s.dir, rigOptionsJson(s.rig_options), s.parameters, s.profile, s.duration_s, s.tare_s});
    for (SampleConsumer* m : s.meters)
        job.addConsumer(m);
    QElapsedTimer wall;
    wall.start();
    const bool ok = job.run(loop, &stopRequested(), &message);
    rig.close();  // centres the tail
    if (!ok)
        return fail(cmd, message, kRuntimeFailure);
    if (job.aborted() && !job.hasSamplesFile())
        return interruptedInTheTare(cmd);
    out() << "recorded " << job.rows() << " samples (" << formatDuration(job.rows() / rig.sampleRateHz()) << ") to "
          << job.samplesPath() << " in " << wall.elapsed() << " ms" << Qt::endl;
    if (job.aborted()) {
        err() << "finlab " << cmd << ": interrupted; the tail is centred and the samples so far are in "
              << job.samplesPath() << Qt::endl;
        return kRuntimeFailure;
    }
    return kOk;
}

bool beginProfileOptions(QCommandLineParser& p, const QStringList& args, const QString& command,
                         const QString& description, ProfileSession* s, int* exit_code)
{
    if (!parseOrExit(p, args, command, description, exit_code))
        return false;
    s->command = command;
    const QString message = s->rig_options.readFrom(p);
    if (!message.isEmpty()) {
        *exit_code = fail(command, message, kBadInput);
        return false;
    }
    return true;
}

bool endProfileOptions(const QCommandLineParser& p, const QString& profile_check, ProfileSession* s, int* exit_code)
{
    auto check = [&]() -> QString {
        if (!profile_check.isEmpty())
            return profile_check;
        if (!(s->duration_s <= kMaxRunSeconds))
            return QStringLiteral("%1: the run would last %2 s, longer than a week (%3 s): shorten it")
                .arg(s->command == "step" ? "--pre, --post and --repeats" : "--duration")
                .arg(s->duration_s)
                .arg(kMaxRunSeconds);
        if (!p.isSet("out"))
            return QStringLiteral("--out: give the output folder");
        if (s->tare_s < 0.0 || s->tare_s > kMaxTareSeconds)
            return QStringLiteral("--tare: give 0 to %1 s").arg(kMaxTareSeconds);
        if (!s->rig_options.spec.drivesTail())
            return QStringLiteral("--rig: a %1 drives the tail: add servo:PORT").arg(s->command == "step" ? "step test" : "modulated sweep");
        return {};
    };
    if (const QString message = check(); !message.isEmpty()) {
        *exit_code = fail(s->command, message, kBadInput);
        return false;
    }
    int code = kOk;
    if (const QString message = claimSessionFolder(p.value("out"), &s->out_lock, &code); !message.isEmpty()) {
        *exit_code = fail(s->command, message, code);
        return false;
    }
    s->dir = p.value("out");
    return true;
}

QString formatDuration(double seconds)
{
    if (seconds < 60.0)
        return QString::number(seconds, 'f', 1) + " s";
    const long s = std::lround(seconds);
    return QStringLiteral("%1:%2:%3").arg(s / 3600).arg((s / 60) % 60, 2, 10, QLatin1Char('0')).arg(s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace finlab::cli
