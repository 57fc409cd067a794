// Takes docs/screenshots/models.png, fopdt.png and tuning.png: sessions recorded by the real
// binary on the simulated rig, opened in the model view; the tuning panel on the fitted FOPDT
// with runs of the tuned and the paper's controllers on the simulated rig in virtual time.
// Run under a display (xvfb-run -s '-screen 0 1600x1000x24'): gui_shots_models OUT_DIR
#include <QApplication>
#include <QDir>
#include <QEventLoop>
#include <QProcess>
#include <QTemporaryDir>
#include <QTableWidget>
#include <QTimer>
#include <QTextStream>

#include "models/model_view.h"
#include "models/static_model_page.h"
#include "models/step_model_page.h"
#include "rig/sim/sim_rig.h"
#include "session/rig_session.h"
#include "tuning/run_comparison.h"
#include "tuning/tuning_panel.h"

using namespace finlab;
using namespace finlab::ui;

namespace {
bool runFinlab(const QStringList& args)
{
    QProcess p;
    p.start(FINLAB_BIN, args);
    return p.waitForFinished(300000) && p.exitCode() == 0;
}

void settle(int ms)
{
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

void shoot(QWidget* w, const QString& path)
{
    w->resize(1600, 1000);
    w->show();
    settle(800);
    w->grab().save(path);
    QTextStream(stdout) << "wrote " << path << Qt::endl;
}
}  // namespace

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    if (argc < 2) {
        QTextStream(stderr) << "usage: gui_shots_models OUT_DIR" << Qt::endl;
        return 2;
    }
    const QString out = argv[1];
    QTemporaryDir tmp;
    const QString mod = tmp.filePath("modulated"), step = tmp.filePath("step");
    if (!runFinlab({"modulate", "--rig", "sim", "--profile", "amplitude-offset", "--out", mod})
        || !runFinlab({"step", "--rig", "sim", "--kind", "amplitude", "--from", "0", "--to", "40", "--repeats", "3",
                       "--out", step})) {
        QTextStream(stderr) << "gui_shots_models: finlab modulate/step failed" << Qt::endl;
        return 1;
    }
    QString error;
    ModelView view;
    if (!view.openSession(mod, &error)) {
        QTextStream(stderr) << error << Qt::endl;
        return 1;
    }
    QString static_path;
    view.staticPage()->saveModel(&static_path, &error);
    shoot(&view, QDir(out).filePath("models.png"));
    view.openSession(step, &error);
    shoot(&view, QDir(out).filePath("fopdt.png"));
    const FopdtModel model = view.stepPage()->result().model;
    view.hide();

    RigSession session([](const RigSpec&, const SimRigConfig& sim, QString*) -> std::unique_ptr<Rig> {
        return std::make_unique<SimRig>(sim);
    });
    SimRigConfig sim;  // virtual time
    if (!session.connectRig(RigSpec{}, sim, &error, 0.5)) {
        QTextStream(stderr) << error << Qt::endl;
        return 1;
    }
    while (session.isTaring()) settle(50);
    TuningPanel panel(&session);
    const QString sessions = tmp.filePath("FinLab");
    panel.comparison()->setSessionsFolder([sessions] { return sessions; });  // as the window does
    panel.setModel(model);
    panel.loadStaticModel(static_path, &error);
    const QString reference = "half-sine:min=0.15,max=0.4,period=10";
    struct Case { const char* rule; const char* type; bool ff; };
    for (const Case& c : {Case{"paper-pi", "pi", false}, Case{"amigo", "pi", false}, Case{"paper-ff-pi", "pi", true},
                          Case{"amigo", "pi", true}, Case{"smith-imc", "pi", false}}) {
        panel.setControllerType(c.type);
        panel.setRule(c.rule);
        panel.setFeedforward(c.ff);
        if (!panel.runOnRig(reference, 30.0, 0.0, 1.4, &error)) {
            QTextStream(stderr) << error << Qt::endl;
            return 1;
        }
        while (panel.isRunning()) settle(50);
    }
    panel.setFeedforward(false);
    panel.setRule("smith-imc");  // the predictor ticked, its margins and responses shown
    panel.comparison()->table()->setCurrentCell(3, RunComparison::Name);  // the best run, ready to save
    shoot(&panel, QDir(out).filePath("tuning.png"));
    session.disconnectRig();
    return 0;
}
