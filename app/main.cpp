// finlab: the GUI when started without a command, headless commands otherwise.
#include <QApplication>
#include <QCoreApplication>
#include <cstring>
#include <memory>

#include "command_line.h"
#include "commands.h"
#include "finlab_version.h"
#include "main_window.h"
#include "rig_options.h"

namespace {

void printUsage()
{
    auto& out = finlab::cli::out();
    out << "Usage: finlab [--connect [--start]]  start the GUI (connect to the last rig, start flapping)\n"
           "       finlab COMMAND [OPTIONS]   run a headless command (no display needed)\n\n"
           "Commands:\n";
    for (const auto& c : finlab::cli::commands())
        out << "  " << QString(c.name).leftJustified(12) << c.summary << "\n";
    out << "\nfinlab COMMAND --help lists a command's options. Exit codes: 0 success, 1 runtime failure "
           "(device, I/O), 2 bad usage or input.\n";
    out.flush();
}

// The GUI builds its rigs with the same factory as the headless commands.
finlab::RigFactory rigFactory()
{
    return [](const finlab::RigSpec& spec, const finlab::SimRigConfig& sim, QString* error) {
        finlab::cli::RigOptions o;
        o.spec = spec;
        o.fin = sim.fin.name;
        o.seed = sim.seed;
        o.sim_speed = sim.speed;
        o.mapping.bar_length_m = sim.sensor.bar_length_m;
        return o.makeRig(error);
    };
}

// Commands that render with widget classes (QChartView) need a QApplication; without a display
// they get the offscreen platform.
bool needsWidgets(const char* command)
{
    return std::strcmp(command, "plot") == 0 || std::strcmp(command, "report") == 0;
}

// A headless machine has no XDG_RUNTIME_DIR; Qt's note about it would break the rule of one
// line on stderr per failure, so it is dropped and everything else passes through.
QtMessageHandler g_default_handler = nullptr;
void quietHeadlessNotes(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    if (type == QtWarningMsg && message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR")))
        return;
    g_default_handler(type, context, message);
}

}  // namespace

int main(int argc, char** argv)
{
    const bool gui = argc < 2 || (argv[1][0] == '-' && std::strcmp(argv[1], "--help") != 0 && std::strcmp(argv[1], "-h") != 0
                                  && std::strcmp(argv[1], "--version") != 0);
    if (gui) {
        // Without one, Qt would abort with several lines about its platform plugins.
        if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")
            && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
            finlab::cli::err() << "finlab: no display to open the window on (DISPLAY is not set); the headless "
                                  "commands need none (finlab --help)" << Qt::endl;
            return finlab::cli::kRuntimeFailure;
        }
        QApplication app(argc, argv);
        QApplication::setOrganizationName("FinLab");
        QApplication::setApplicationName("FinLab");
        QApplication::setApplicationVersion(FINLAB_VERSION);
        return finlab::ui::runMainWindow(app, rigFactory());
    }

    if (needsWidgets(argv[1]))
        g_default_handler = qInstallMessageHandler(quietHeadlessNotes);
    if (needsWidgets(argv[1]) && qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")
        && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    std::unique_ptr<QCoreApplication> app_holder(needsWidgets(argv[1]) ? new QApplication(argc, argv)
                                                                       : new QCoreApplication(argc, argv));
    QCoreApplication::setOrganizationName("FinLab");
    QCoreApplication::setApplicationName("FinLab");
    QCoreApplication::setApplicationVersion(FINLAB_VERSION);
    const QStringList args = QCoreApplication::arguments();
    const QString name = args.at(1);
    if (name == QLatin1String("--help") || name == QLatin1String("-h") || name == QLatin1String("help")) {
        printUsage();
        return finlab::cli::kOk;
    }
    if (name == QLatin1String("--version")) {
        finlab::cli::out() << "FinLab " << FINLAB_VERSION << Qt::endl;
        return finlab::cli::kOk;
    }
    const finlab::cli::Command* command = finlab::cli::findCommand(name);
    if (!command) {
        finlab::cli::err() << "finlab: unknown command '" << name << "' (see finlab --help)" << Qt::endl;
        return finlab::cli::kBadInput;
    }
    QStringList command_args = args;
    command_args.removeAt(1);
    return command->run(command_args);
}
