#include "command_line.h"

#include <QDir>
#include <QFileInfo>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "session/session_folder.h"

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
                 const QString& description, int* exit_code, const QStringList& repeatable)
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
    // The last of two values winning in silence would run something the operator did not ask for.
    const QStringList given = parser.optionNames();
    for (const QString& name : given)
        if (given.count(name) > 1 && !repeatable.contains(name)) {
            *exit_code = fail(command, QStringLiteral("--%1 is given %2 times; give it once").arg(name).arg(given.count(name)),
                              kBadInput);
            return false;
        }
    // An empty value (--out "") names no file and no number; only a plot's title may be blank.
    for (const QString& name : given)
        if (name != QLatin1String("title") && parser.values(name).contains(QString())) {
            *exit_code = fail(command, QStringLiteral("--%1: the value is empty").arg(name), kBadInput);
            return false;
        }
    return true;
}

QString sameFileClash(const QList<std::pair<QString, QString>>& options)
{
    // An existing file is compared by its canonical path (links, "./", ".."), one still to be
    // written by its absolute one.
    auto key = [](const QString& path) {
        const QFileInfo info(path);
        return info.exists() ? info.canonicalFilePath() : QDir::cleanPath(info.absoluteFilePath());
    };
    for (qsizetype i = 0; i < options.size(); ++i)
        for (qsizetype j = 0; j < i; ++j) {
            const auto& [later, later_path] = options[i];
            const auto& [earlier, earlier_path] = options[j];
            if (later_path.isEmpty() || earlier_path.isEmpty() || key(later_path) != key(earlier_path))
                continue;
            if (later == earlier)
                return QStringLiteral("%1: %2 is given twice").arg(later, later_path);
            return QStringLiteral("%1: %2 is also the %3 file; writing it would overwrite it").arg(later, later_path, earlier);
        }
    return {};
}

QString sessionFolderInUse(const QString& dir)
{
    if (const QString file = sessionFileIn(dir); !file.isEmpty())
        return QStringLiteral("--out: %1 already holds a session (%2); give a new folder").arg(dir, file);
    return {};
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
