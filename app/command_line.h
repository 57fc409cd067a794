#pragma once
// Shared pieces of the headless commands: exit codes, option parsing with messages that name
// the option, and a stop flag raised by SIGINT/SIGTERM so a run ends with the tail centred.
#include <QCommandLineParser>
#include <QString>
#include <QTextStream>
#include <atomic>
#include <utility>

namespace finlab::cli {

enum Exit : int { kOk = 0, kRuntimeFailure = 1, kBadInput = 2 };

QTextStream& out();
QTextStream& err();

// Prints "finlab COMMAND: message" on stderr and returns `code`.
int fail(const QString& command, const QString& message, int code);

// Parses args (args[0] is "finlab COMMAND"); on an unknown option, an option given twice (other
// than those in `repeatable`), an empty value (other than --title) or --help prints and returns
// false with *exit_code set (0 for --help, 2 for bad usage).
bool parseOrExit(QCommandLineParser& parser, const QStringList& args, const QString& command,
                 const QString& description, int* exit_code, const QStringList& repeatable = {});

// The longest run a command takes (a week) and the longest tare (ten minutes): beyond them a
// number is a typing mistake, and a run of 1e300 s in virtual time fills the disk in minutes.
constexpr double kMaxRunSeconds = 7 * 86400.0;
constexpr double kMaxTareSeconds = 600.0;

// Empty when no two of the (option, path) pairs name the same file; otherwise "--json: FILE is
// also the --in file; writing it would overwrite it". Empty paths are left out.
QString sameFileClash(const QList<std::pair<QString, QString>>& options);
// Empty when `dir` holds no session (metadata.json, samples.csv, track.csv, ...); otherwise the
// --out message, so that a second run never writes over the first.
QString sessionFolderInUse(const QString& dir);

// Reads a number option. Returns false with *message naming the option if the text is not a
// finite number. Leaves *value untouched when the option is absent.
bool numberOption(const QCommandLineParser& parser, const QString& name, double* value, QString* message);
bool integerOption(const QCommandLineParser& parser, const QString& name, qint64* value, QString* message);

// Raised by SIGINT/SIGTERM once installStopSignals() has run.
const std::atomic<bool>& stopRequested();
void installStopSignals();

}  // namespace finlab::cli
