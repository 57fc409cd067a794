#include "session/session_folder.h"

#include <QDir>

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

}  // namespace finlab
