#include "session/session_folder.h"

#include <QDir>
#include <QFileInfo>

namespace finlab {

QString newSessionFolder(const QString& base_dir, const QString& kind, const QDateTime& when)
{
    const QDir base(base_dir);
    const QString stem = (kind.isEmpty() ? QString() : kind + QLatin1Char('-')) +
                         when.toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString name = stem;
    for (int n = 2; base.exists(name); ++n)
        name = QStringLiteral("%1-%2").arg(stem).arg(n);
    return base.filePath(name);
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
