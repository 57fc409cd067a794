#pragma once
// What a session folder on disk is, read from its files alone (no rig needed): the recordings of
// the window (samples.csv + notes.txt), sweeps (metadata.json + journal.jsonl), step and
// modulated runs (metadata.json naming the command + samples.csv) and tracking runs
// (metrics.json + track.csv). The sessions browser, the fin comparison and `finlab report` read
// folders through this one place.
#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <cmath>
#include <vector>

namespace finlab {

enum class SessionKind { Recording, Sweep, Step, Modulated, Tracking };
enum class SessionStatus { Complete, Interrupted };

struct SessionInfo {
    QString dir;  // absolute
    SessionKind kind = SessionKind::Recording;
    SessionStatus status = SessionStatus::Complete;
    QDateTime started;        // UTC; invalid when no file says
    QString fin;              // the fin preset name the session was run with ("" unknown)
    QString rig;              // "sim", "hardware", ... from the rig's metadata
    QJsonObject rig_metadata;
    QJsonObject parameters;   // the plan, profile, step or tracking settings
    qint64 tests = -1;        // sweeps: completed tests
    qint64 planned_tests = -1;  // grid sweeps: the plan's test count (-1: unknown or adaptive)
    double duration_s = NAN;  // recordings, step, modulated and tracking runs: time of the samples
    QString notes;            // notes.txt

    // The file of samples or results a plot of this session is drawn from.
    QString dataPath() const;
};

// "recording", "sweep", "step", "modulated", "tracking": stable names for files and the CLI.
QString sessionKindName(SessionKind kind);
QString sessionStatusName(SessionStatus status);

// Reads the folder; false with *error ("DIR: not a FinLab session (...)") when its files do not
// make a session of any kind, or one of its files cannot be read.
bool readSessionInfo(const QString& dir, SessionInfo* info, QString* error);

// The sessions in `root` and in its sub-folders down to `depth` levels (a `finlab track --auto`
// folder holds its runs one level down), newest first. Folders that are not sessions are
// skipped; `problems` collects the messages of session folders that could not be read.
std::vector<SessionInfo> findSessions(const QString& root, int depth = 2, QStringList* problems = nullptr);

// notes.txt of a session folder, read and (atomically) written.
QString readSessionNotes(const QString& dir);
bool writeSessionNotes(const QString& dir, const QString& notes, QString* error);

}  // namespace finlab
