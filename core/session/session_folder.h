#pragma once
// Where a new session goes: a folder under the sessions folder named after its start time, with
// the kind of experiment in front ("sweep-20261214-101500"; a plain recording has no kind), and
// "-2", "-3", ... after it when one of that name exists already (two runs in the same second).
#include <QDateTime>
#include <QString>

namespace finlab {

// The path of the new folder (not created).
QString newSessionFolder(const QString& base_dir, const QString& kind,
                         const QDateTime& when = QDateTime::currentDateTime());

}  // namespace finlab
