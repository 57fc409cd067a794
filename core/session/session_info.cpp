#include "session/session_info.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <algorithm>

#include "experiments/sweep_plan.h"
#include "experiments/sweep_session.h"
#include "io/json_file.h"

namespace finlab {

namespace {

// What the list needs from a samples or tracking CSV without reading all of it (an hour of
// samples is some 40 MB): the `# key: value` lines, the first and the last time, and whether the
// last line was written whole.
struct CsvHead {
    QMap<QString, QString> meta;
    double first_t = NAN;
    double last_t = NAN;
    bool whole = true;
};

bool readCsvHead(const QString& path, CsvHead* head, QString* error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot open (%2)").arg(path, f.errorString());
        return false;
    }
    bool header_seen = false;
    while (!f.atEnd()) {
        const QByteArray line = f.readLine().trimmed();
        if (line.startsWith('#')) {
            const qsizetype colon = line.indexOf(':');
            if (colon > 1)
                head->meta.insert(QString::fromUtf8(line.mid(1, colon - 1).trimmed()),
                                  QString::fromUtf8(line.mid(colon + 1).trimmed()));
            continue;
        }
        if (!header_seen) {
            header_seen = true;
            continue;
        }
        bool ok = false;
        const double t = line.left(line.indexOf(',')).toDouble(&ok);
        if (ok)
            head->first_t = t;
        break;
    }
    const qint64 size = f.size();
    const qint64 tail = std::min<qint64>(size, 4096);
    f.seek(size - tail);
    const QByteArray end = f.read(tail);
    head->whole = end.isEmpty() || end.endsWith('\n');
    QList<QByteArray> lines = end.split('\n');
    if (!head->whole)
        lines.removeLast();  // the torn line
    for (qsizetype i = lines.size() - 1; i >= 0; --i) {
        bool ok = false;
        const double t = lines[i].left(lines[i].indexOf(',')).toDouble(&ok);
        if (ok) {
            head->last_t = t;
            break;
        }
    }
    return true;
}

double spanOf(const CsvHead& h)
{
    return std::isfinite(h.first_t) && std::isfinite(h.last_t) ? h.last_t - h.first_t : NAN;
}

QString rigName(const QJsonObject& rig) { return rig.value("rig").toString(); }

bool readRecording(const QDir& d, SessionInfo* info, QString* error)
{
    CsvHead head;
    if (!readCsvHead(d.filePath("samples.csv"), &head, error))
        return false;
    info->kind = SessionKind::Recording;
    info->rig_metadata = QJsonDocument::fromJson(head.meta.value("rig").toUtf8()).object();
    info->parameters = QJsonDocument::fromJson(head.meta.value("parameters").toUtf8()).object();
    info->started = QDateTime::fromString(head.meta.value("created"), Qt::ISODate);
    info->duration_s = spanOf(head);
    // A recording has no end marker: one whose last line is torn was cut off by a crash.
    info->status = head.whole ? SessionStatus::Complete : SessionStatus::Interrupted;
    return true;
}

bool readSweep(const QDir& d, const QJsonObject& meta, SessionInfo* info, QString* error)
{
    std::vector<TestResult> done;
    if (!SweepSession::readJournal(d.filePath("journal.jsonl"), &done, error))
        return false;
    info->kind = SessionKind::Sweep;
    info->tests = static_cast<qint64>(done.size());
    info->parameters = meta.value("plan").toObject();
    SweepPlan plan;
    QString ignored;
    if (SweepPlan::fromJson(info->parameters, RigLimits{}, &plan, &ignored) && plan.strategy == SweepPlan::Strategy::Grid)
        info->planned_tests = static_cast<qint64>(plan.gridPoints().size());
    info->status = SweepSession::isComplete(d.path()) ? SessionStatus::Complete : SessionStatus::Interrupted;
    return true;
}

bool readProfileRun(const QDir& d, const QJsonObject& meta, SessionInfo* info, QString* error)
{
    CsvHead head;
    if (!readCsvHead(d.filePath("samples.csv"), &head, error))
        return false;
    info->kind = meta.value("command").toString() == QLatin1String("step") ? SessionKind::Step : SessionKind::Modulated;
    info->parameters = meta.value("parameters").toObject();
    info->duration_s = spanOf(head);
    const QJsonObject& p = info->parameters;
    const double planned = info->kind == SessionKind::Step
                               ? p.value("repeats").toDouble() * (p.value("pre_s").toDouble() + p.value("post_s").toDouble())
                               : p.value("duration_s").toDouble();
    const double dt = 1.0 / info->rig_metadata.value("sample_rate_Hz").toDouble(100.0);
    // The run records up to its planned length; a shorter one was stopped.
    info->status = std::isfinite(info->duration_s) && info->duration_s >= planned - 2.0 * dt - 1e-9
                       ? SessionStatus::Complete
                       : SessionStatus::Interrupted;
    return true;
}

bool readTracking(const QDir& d, SessionInfo* info, QString* error)
{
    QJsonObject metrics;
    if (!loadJsonFile(d.filePath("metrics.json"), &metrics, error))
        return false;
    info->kind = SessionKind::Tracking;
    info->rig_metadata = metrics.value("rig").toObject();
    info->rig = rigName(info->rig_metadata);
    info->fin = info->rig_metadata.value("fin").toString();
    info->parameters = metrics;
    info->status = metrics.value("completed").toBool() ? SessionStatus::Complete : SessionStatus::Interrupted;
    CsvHead head;
    if (QFile::exists(d.filePath("track.csv")) && readCsvHead(d.filePath("track.csv"), &head, error))
        info->duration_s = spanOf(head);
    info->started = QFileInfo(d.filePath("metrics.json")).lastModified().toUTC();
    if (std::isfinite(info->duration_s))
        info->started = info->started.addMSecs(-static_cast<qint64>(info->duration_s * 1000.0));
    return true;
}

}  // namespace

QString SessionInfo::dataPath() const
{
    const QDir d(dir);
    switch (kind) {
    case SessionKind::Sweep: return d.filePath("results.csv");
    case SessionKind::Tracking: return d.filePath("track.csv");
    default: return d.filePath("samples.csv");
    }
}

QString sessionKindName(SessionKind kind)
{
    switch (kind) {
    case SessionKind::Recording: return "recording";
    case SessionKind::Sweep: return "sweep";
    case SessionKind::Step: return "step";
    case SessionKind::Modulated: return "modulated";
    case SessionKind::Tracking: return "tracking";
    }
    return {};
}

QString sessionStatusName(SessionStatus status)
{
    return status == SessionStatus::Complete ? QStringLiteral("complete") : QStringLiteral("interrupted");
}

bool readSessionInfo(const QString& dir, SessionInfo* info, QString* error)
{
    const QDir d(dir);
    *info = SessionInfo{};
    info->dir = d.absolutePath();
    if (!d.exists()) {
        *error = QStringLiteral("%1: no such folder").arg(dir);
        return false;
    }
    bool ok = false;
    if (QFile::exists(d.filePath("metadata.json"))) {
        QJsonObject meta;
        if (!loadJsonFile(d.filePath("metadata.json"), &meta, error))
            return false;
        info->rig_metadata = meta.value("rig").toObject();
        info->fin = meta.value("fin").toString();
        info->started = QDateTime::fromString(meta.value("started_utc").toString(), Qt::ISODate);
        const QString command = meta.value("command").toString();
        if (QFile::exists(d.filePath("journal.jsonl")))
            ok = readSweep(d, meta, info, error);
        else if ((command == QLatin1String("step") || command == QLatin1String("modulate"))
                 && QFile::exists(d.filePath("samples.csv")))
            ok = readProfileRun(d, meta, info, error);
        else if (meta.contains("plan")) {
            // A sweep stopped before its first test completed: the journal is not there yet.
            info->kind = SessionKind::Sweep;
            info->tests = 0;
            info->parameters = meta.value("plan").toObject();
            info->status = SessionStatus::Interrupted;
            ok = true;
        } else {
            *error = QStringLiteral("%1: not a FinLab session (metadata.json names no sweep, step or modulated run)").arg(dir);
            return false;
        }
    } else if (QFile::exists(d.filePath("metrics.json"))) {
        ok = readTracking(d, info, error);
    } else if (QFile::exists(d.filePath("samples.csv"))) {
        ok = readRecording(d, info, error);
    } else {
        *error = QStringLiteral("%1: not a FinLab session (no samples.csv, metadata.json or metrics.json)").arg(dir);
        return false;
    }
    if (!ok)
        return false;
    if (info->rig.isEmpty())
        info->rig = rigName(info->rig_metadata);
    if (info->fin.isEmpty())
        info->fin = info->rig_metadata.value("fin").toString();
    info->notes = readSessionNotes(dir);
    return true;
}

std::vector<SessionInfo> findSessions(const QString& root, int depth, QStringList* problems)
{
    std::vector<SessionInfo> found;
    const QFileInfoList children = QDir(root).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
    for (const QFileInfo& child : children) {
        SessionInfo info;
        QString error;
        if (readSessionInfo(child.filePath(), &info, &error)) {
            found.push_back(info);
            continue;
        }
        if (problems && !error.contains(QLatin1String("not a FinLab session")))
            problems->append(error);
        if (depth > 1) {
            std::vector<SessionInfo> inner = findSessions(child.filePath(), depth - 1, problems);
            found.insert(found.end(), inner.begin(), inner.end());
        }
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const SessionInfo& x, const SessionInfo& y) { return x.started > y.started; });
    return found;
}

QString readSessionNotes(const QString& dir)
{
    QFile f(QDir(dir).filePath("notes.txt"));
    return f.open(QIODevice::ReadOnly | QIODevice::Text) ? QString::fromUtf8(f.readAll()) : QString();
}

bool writeSessionNotes(const QString& dir, const QString& notes, QString* error)
{
    QSaveFile f(QDir(dir).filePath("notes.txt"));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text) || f.write(notes.toUtf8()) < 0 || !f.commit()) {
        *error = QStringLiteral("%1: cannot write (%2)").arg(f.fileName(), f.errorString());
        return false;
    }
    return true;
}

}  // namespace finlab
