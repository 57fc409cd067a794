#include "session/session_folder.h"

#include <QDir>
#include <QFileInfo>

namespace finlab {

namespace {
QString folderStem(const QString& kind, const QDateTime& when)
{
    return (kind.isEmpty() ? QString() : kind + QLatin1Char('-')) + when.toString(QStringLiteral("yyyyMMdd-HHmmss"));
}
QString numbered(const QString& stem, int n) { return n < 2 ? stem : QStringLiteral("%1-%2").arg(stem).arg(n); }
}  // namespace

QString newSessionFolder(const QString& base_dir, const QString& kind, const QDateTime& when)
{
    const QDir base(base_dir);
    const QString stem = folderStem(kind, when);
    int n = 1;
    while (base.exists(numbered(stem, n)))
        ++n;
    return base.filePath(numbered(stem, n));
}

QString makeSessionFolder(const QString& base_dir, const QString& kind, QString* error, const QDateTime& when)
{
    if (!QDir().mkpath(base_dir)) {
        *error = QStringLiteral("%1: cannot create the folder").arg(base_dir);
        return {};
    }
    const QDir base(base_dir);
    const QString stem = folderStem(kind, when);
    // mkdir fails on a name that exists, whoever made it: the name is this call's once it succeeds.
    for (int n = 1; n < 10000; ++n) {
        const QString name = numbered(stem, n);
        if (base.mkdir(name))
            return base.filePath(name);
        if (!base.exists(name))
            break;  // not made and not there: the folder cannot be written
    }
    *error = QStringLiteral("%1: cannot create the session folder").arg(base.filePath(stem));
    return {};
}

QString sessionFileIn(const QString& dir)
{
    for (const char* name : {"metadata.json", "samples.csv", "journal.jsonl", "results.csv", "track.csv", "metrics.json",
                             "comparison.json"})
        if (QFileInfo::exists(QDir(dir).filePath(QString::fromLatin1(name))))
            return QString::fromLatin1(name);
    return {};
}

}  // namespace finlab
