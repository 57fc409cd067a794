#include "main_window.h"

#include <QApplication>
#include <QLabel>
#include <QStatusBar>

#include "rig/sim/sim_rig.h"

namespace finlab::ui {

MainWindow::MainWindow(std::unique_ptr<Rig> rig, QWidget* parent) : QMainWindow(parent), rig_(std::move(rig))
{
    setWindowTitle(tr("FinLab"));
    auto* label = new QLabel(tr("Rig: %1").arg(rig_->description()), this);
    label->setAlignment(Qt::AlignCenter);
    setCentralWidget(label);
    statusBar()->showMessage(tr("Simulated rig ready"));
    resize(1200, 800);
}

MainWindow::~MainWindow()
{
    if (rig_)
        rig_->close();
}

int runMainWindow(QApplication& app)
{
    MainWindow window(std::make_unique<SimRig>());
    window.show();
    return app.exec();
}

}  // namespace finlab::ui
