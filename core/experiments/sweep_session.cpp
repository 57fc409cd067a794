#include "experiments/sweep_session.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <unistd.h>

#include "io/json_file.h"
#include "session/session_folder.h"

namespace finlab {

QString SweepSession::filePath(const QString& name) const { return QDir(dir_).filePath(name); }

QString SweepSession::samplesPath() const
{
    return part_ == 1 ? filePath("samples.csv") : filePath(QStringLiteral("samples.%1.csv").arg(part_));
}

bool SweepSession::create(const QString& dir, const QJsonObject& metadata, QString* error)
{
    dir_ = dir;
    if (!QDir().mkpath(dir)) {
        *error = QStringLiteral("%1: cannot create the session folder").arg(dir);
        return false;
    }
    if (QFile::exists(filePath("journal.jsonl"))) {
        *error = QStringLiteral("%1: already holds a session (use --resume to continue it)").arg(dir);
        return false;
    }
    if (const QString file = sessionFileIn(dir); !file.isEmpty()) {
        *error = QStringLiteral("%1: already holds a session (%2); a new sweep would write over it").arg(dir, file);
        return false;
    }
    metadata_ = metadata;
    metadata_["started_utc"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    completed_.clear();
    part_ = 1;
    return saveJsonFile(filePath("metadata.json"), metadata_, error) && openFiles(error);
}

bool SweepSession::resume(const QString& dir, QString* error)
{
    dir_ = dir;
    if (!QFile::exists(filePath("metadata.json"))) {
        *error = QStringLiteral("%1: no session to resume (no metadata.json)").arg(dir);
        return false;
    }
    if (!loadJsonFile(filePath("metadata.json"), &metadata_, error))
        return false;

    completed_.clear();
    QFile journal(filePath("journal.jsonl"));
    if (journal.exists()) {
        qsizetype keep = 0;
        if (!readJournal(journal.fileName(), &completed_, error, &keep))
            return false;
        // Cut the torn line so that the next record starts on a line of its own.
        if (keep < journal.size() && !journal.resize(keep)) {
            *error = QStringLiteral("%1: cannot truncate (%2)").arg(journal.fileName(), journal.errorString());
            return false;
        }
    }
    part_ = 1;
    while (QFile::exists(samplesPath()))
        ++part_;
    QJsonArray resumes = metadata_.value("resumed_utc").toArray();
    resumes.append(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    metadata_["resumed_utc"] = resumes;
    return saveJsonFile(filePath("metadata.json"), metadata_, error) && openFiles(error);
}

bool SweepSession::readJournal(const QString& path, std::vector<TestResult>* completed, QString* error,
                               qsizetype* whole_bytes)
{
    QFile journal(path);
    if (!journal.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot open (%2)").arg(path, journal.errorString());
        return false;
    }
    const QByteArray text = journal.readAll();
    const QList<QByteArray> lines = text.split('\n');
    completed->clear();
    // Only lines that end in a newline were completely written; a torn last line is the
    // test that was running when the process died, and it runs again.
    for (qsizetype i = 0; i + 1 < lines.size(); ++i) {
        if (lines[i].trimmed().isEmpty())
            continue;
        TestResult r;
        const QJsonDocument line = QJsonDocument::fromJson(lines[i]);
        if (!line.isObject() || !TestResult::fromJson(line.object(), &r) || r.index != completed->size()) {
            *error = QStringLiteral("%1: line %2: not a test record of this session").arg(path).arg(i + 1);
            return false;
        }
        completed->push_back(r);
    }
    if (whole_bytes)
        *whole_bytes = text.lastIndexOf('\n') + 1;
    return true;
}

bool SweepSession::openFiles(QString* error)
{
    journal_.setFileName(filePath("journal.jsonl"));
    if (!journal_.open(QIODevice::WriteOnly | QIODevice::Append)) {
        *error = QStringLiteral("%1: cannot open (%2)").arg(journal_.fileName(), journal_.errorString());
        return false;
    }
    if (!results_.open(filePath("results.csv"), error))
        return false;
    results_.writeHeader(resultCsvColumns());
    for (const TestResult& r : completed_)
        results_.writeRow(resultCsvRow(r));
    return results_.flush(error);
}

bool SweepSession::append(const TestResult& r, QString* error)
{
    QByteArray line = QJsonDocument(r.toJson()).toJson(QJsonDocument::Compact);
    line.append('\n');
    if (journal_.write(line) != line.size() || !journal_.flush() || ::fsync(journal_.handle()) != 0) {
        *error = QStringLiteral("%1: cannot write (%2)").arg(journal_.fileName(), journal_.errorString());
        return false;
    }
    completed_.push_back(r);
    results_.writeRow(resultCsvRow(r));
    return results_.flush(error);
}

bool SweepSession::isComplete(const QString& dir)
{
    return QFileInfo::exists(QDir(dir).filePath(QStringLiteral("summary.json")));
}

bool SweepSession::writeSummary(const SweepSummary& summary, QString* error)
{
    return saveJsonFile(filePath("summary.json"), summary.toJson(), error);
}

bool SweepSession::close(QString* error)
{
    journal_.close();
    return results_.close(error);
}

}  // namespace finlab
