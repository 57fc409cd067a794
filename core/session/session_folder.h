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
// The new folder, made: the first of those names that this call creates itself (a folder is
// made or found there in one step), so two runs starting in the same second, in two windows or
// processes, never share one. Empty with *error when base_dir or the folder cannot be made.
QString makeSessionFolder(const QString& base_dir, const QString& kind, QString* error,
                          const QDateTime& when = QDateTime::currentDateTime());

// The first file of a session that `dir` holds (metadata.json, samples.csv, journal.jsonl,
// results.csv, track.csv, metrics.json, comparison.json), or empty. Every run that starts a
// session refuses a folder that holds one: its files would be written over the other's.
QString sessionFileIn(const QString& dir);

}  // namespace finlab
