#pragma once
// A sweep's folder on disk, written so that nothing completed is lost:
//   metadata.json  rig, fin, plan, seed, software version, start time (and each resume), atomic
//   journal.jsonl  one JSON line per completed test, flushed to the disk (fsync) before the next
//                  test starts: the session's record of truth; a torn last line is ignored
//   results.csv    the same rows as CSV (rebuilt from the journal on resume)
//   samples.csv    every sample (samples.2.csv, ... for the parts written by resumed runs)
//   summary.json   written when the sweep completes
#include <QFile>
#include <QJsonObject>
#include <QString>
#include <vector>

#include "experiments/sweep_result.h"
#include "io/csv_writer.h"

namespace finlab {

class SweepSession {
public:
    // Starts a new session in `dir` (created if missing). Refuses a folder that already holds a
    // session (sessionFileIn), before writing anything: one with a journal is a sweep to
    // --resume, any other would have its files written over.
    bool create(const QString& dir, const QJsonObject& metadata, QString* error);
    // Opens the session in `dir` and reads its completed tests.
    bool resume(const QString& dir, QString* error);

    const QJsonObject& metadata() const { return metadata_; }
    const std::vector<TestResult>& completed() const { return completed_; }
    QString dir() const { return dir_; }
    QString filePath(const QString& name) const;
    // Where this run writes its samples: samples.csv, or samples.N.csv for the N-th part.
    QString samplesPath() const;

    // Journal (fsync) and results.csv (flushed); false with *error on an I/O failure.
    bool append(const TestResult& r, QString* error);
    bool writeSummary(const SweepSummary& summary, QString* error);
    bool close(QString* error);

    // Reads the completed tests of a journal without opening the session for writing (a torn
    // last line is skipped). *whole_bytes: the length of the complete lines.
    static bool readJournal(const QString& path, std::vector<TestResult>* completed, QString* error,
                            qsizetype* whole_bytes = nullptr);

    // The sweep in `dir` ran to its end: its summary.json, written after the last test, exists.
    // Read from the folder alone, before anything opens it (resume() rewrites metadata.json).
    static bool isComplete(const QString& dir);

private:
    bool openFiles(QString* error);

    QString dir_;
    QJsonObject metadata_;
    std::vector<TestResult> completed_;
    QFile journal_;
    CsvWriter results_;
    int part_ = 1;
};

}  // namespace finlab
