#include "command_line.h"

#include <cmath>
#include <csignal>
#include <cstdio>

namespace finlab::cli {

namespace {
std::atomic<bool> g_stop{false};
void onStopSignal(int) { g_stop.store(true); }
}  // namespace

QTextStream& out()
{
    static QTextStream s(stdout);
    return s;
}

QTextStream& err()
{
    static QTextStream s(stderr);
    return s;
}

int fail(const QString& command, const QString& message, int code)
{
    err() << "finlab " << command << ": " << message << Qt::endl;
    return code;
}

bool parseOrExit(QCommandLineParser& parser, const QStringList& args, const QString& command,
                 const QString& description, int* exit_code)
{
    parser.setApplicationDescription(description);
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QCommandLineOption help({"h", "help"}, "Show this help.");
    parser.addOption(help);
    if (!parser.parse(args)) {
        *exit_code = fail(command, parser.errorText() + " (see finlab " + command + " --help)", kBadInput);
        return false;
    }
    if (parser.isSet(help)) {
        out() << parser.helpText().replace(args.value(0), "finlab " + command);
        out().flush();
        *exit_code = kOk;
        return false;
    }
    if (!parser.positionalArguments().isEmpty()) {
        *exit_code = fail(command, "unexpected argument '" + parser.positionalArguments().first() + "'", kBadInput);
        return false;
    }
    return true;
}

bool numberOption(const QCommandLineParser& parser, const QString& name, double* value, QString* message)
{
    if (!parser.isSet(name))
        return true;
    bool ok = false;
    const QString text = parser.value(name);
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        *message = QStringLiteral("--%1: '%2' is not a number").arg(name, text);
        return false;
    }
    *value = v;
    return true;
}

bool integerOption(const QCommandLineParser& parser, const QString& name, qint64* value, QString* message)
{
    if (!parser.isSet(name))
        return true;
    bool ok = false;
    const QString text = parser.value(name);
    const qint64 v = text.toLongLong(&ok);
    if (!ok) {
        *message = QStringLiteral("--%1: '%2' is not a whole number").arg(name, text);
        return false;
    }
    *value = v;
    return true;
}

const std::atomic<bool>& stopRequested() { return g_stop; }

void installStopSignals()
{
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
}

}  // namespace finlab::cli
