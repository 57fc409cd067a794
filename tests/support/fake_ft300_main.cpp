// finlab-fake-ft300: the simulated FT300 as a program, to try `finlab probe` / `finlab record`
// without a sensor: prints its pty path, then serves until interrupted or stdin closes.
#include <QCoreApplication>
#include <QCommandLineParser>
#include <QTextStream>
#include <csignal>
#include <poll.h>
#include <unistd.h>

#include "fake_ft300.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser p;
    p.setApplicationDescription("A simulated Robotiq FT300 on a pseudo-terminal (Modbus RTU + 100 Hz stream).");
    p.addHelpOption();
    p.addOption({"fault-every", "Inject a stream fault before every N-th frame (0: none).", "N", "0"});
    p.addOption({"streaming", "Start streaming before any request, like a sensor a dead program left running."});
    p.process(app);
    finlab::testing::FakeFt300Options o;
    o.fault_every = p.value("fault-every").toInt();
    o.start_streaming = p.isSet("streaming");
    finlab::testing::FakeFt300 fake(o);
    QString error;
    if (!fake.open(&error)) {
        QTextStream(stderr) << "finlab-fake-ft300: " << error << Qt::endl;
        return 1;
    }
    QTextStream(stdout) << "FT300 simulator on " << fake.portPath() << Qt::endl;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    char buf[64];
    while (!g_stop) {
        pollfd in{STDIN_FILENO, POLLIN, 0};
        if (::poll(&in, 1, 200) > 0 && ::read(STDIN_FILENO, buf, sizeof buf) <= 0)
            break;  // stdin closed
    }
    QTextStream(stdout) << fake.goodFrameCount() << " good frames sent, " << fake.faultsSent() << " faults, "
                        << fake.jams() << " stream stops" << Qt::endl;
    return 0;
}
