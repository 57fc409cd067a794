#pragma once
// Shared pieces of the headless commands: exit codes, option parsing with messages that name
// the option, and a stop flag raised by SIGINT/SIGTERM so a run ends with the tail centred.
#include <QCommandLineParser>
#include <QString>
#include <QTextStream>
#include <atomic>

namespace finlab::cli {

enum Exit : int { kOk = 0, kRuntimeFailure = 1, kBadInput = 2 };

QTextStream& out();
QTextStream& err();

// Prints "finlab COMMAND: message" on stderr and returns `code`.
int fail(const QString& command, const QString& message, int code);

// Parses args (args[0] is "finlab COMMAND"); on an unknown option or --help prints and returns
// false with *exit_code set (0 for --help, 2 for bad usage).
bool parseOrExit(QCommandLineParser& parser, const QStringList& args, const QString& command,
                 const QString& description, int* exit_code);

// Reads a number option. Returns false with *message naming the option if the text is not a
// finite number. Leaves *value untouched when the option is absent.
bool numberOption(const QCommandLineParser& parser, const QString& name, double* value, QString* message);
bool integerOption(const QCommandLineParser& parser, const QString& name, qint64* value, QString* message);

// Raised by SIGINT/SIGTERM once installStopSignals() has run.
const std::atomic<bool>& stopRequested();
void installStopSignals();

}  // namespace finlab::cli
