// Takes the screenshots of docs/GUI.md's sessions section (not a test): the main window on the
// simulated rig with File > Sessions… open on a folder of sessions, then the fin comparison of
// every sweep in it. Run under Xvfb (docs/GUI.md): sessions_shots SESSIONS_DIR OUT_DIR
#include <QApplication>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>

#include "language.h"
#include "main_window.h"
#include "rig/sim/sim_rig.h"
#include "sessions/sessions_browser.h"
#include "sessions/sessions_window.h"

using namespace finlab;

namespace {
void settle(int ms)
{
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

void shoot(const QString& path)
{
    settle(800);
    QGuiApplication::primaryScreen()->grabWindow(0).save(path);
}
}  // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    if (argc != 3) {
        fprintf(stderr, "usage: sessions_shots SESSIONS_DIR OUT_DIR\n");
        return 2;
    }
    const QString sessions = QString::fromLocal8Bit(argv[1]);
    const QString out = QString::fromLocal8Bit(argv[2]);
    QTemporaryDir tmp;
    QSettings settings(tmp.filePath("finlab.ini"), QSettings::IniFormat);
    settings.setValue("language", "en");
    settings.setValue("record/folder", sessions);
    ui::Language language;
    ui::MainWindow w([](const RigSpec&, const SimRigConfig& sim, QString*) { return std::make_unique<SimRig>(sim); },
                     &settings, &language);
    w.move(0, 0);
    w.show();
    w.showSessions();
    ui::SessionsWindow* sw = w.sessionsWindow();
    sw->move(160, 110);
    ui::SessionsBrowser* b = sw->browser();
    for (const SessionInfo& s : b->sessions())
        if (s.kind == SessionKind::Sweep && s.status == SessionStatus::Complete) {
            b->selectSession(s.dir);
            break;
        }
    shoot(out + "/sessions.png");

    auto* table = b->findChild<QTableWidget*>("sessionsTable");
    table->clearSelection();
    for (int row = 0; row < table->rowCount(); ++row) {
        const SessionInfo& s = b->sessions()[std::size_t(row)];
        if (s.kind == SessionKind::Sweep && s.status == SessionStatus::Complete)
            table->selectionModel()->select(table->model()->index(row, 0),
                                            QItemSelectionModel::Select | QItemSelectionModel::Rows);
    }
    b->findChild<QPushButton*>("compareFinsButton")->click();
    shoot(out + "/fins.png");
    return 0;
}
