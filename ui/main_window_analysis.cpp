// The Analysis menu of MainWindow: the fitted-model view and the controller tuning panel, each
// a window of its own (they are used side by side with the live plots), on the window's session.
#include <QAction>
#include <QMenuBar>

#include "main_window.h"
#include "models/model_view.h"
#include "recording_panel.h"
#include "sessions/sessions_browser.h"
#include "sessions/sessions_window.h"
#include "tuning/run_comparison.h"
#include "tuning/tuning_panel.h"
#include "screen_fit.h"

namespace finlab::ui {

void MainWindow::createAnalysisViews()
{
    model_view_ = new ModelView(this);
    model_view_->setWindowFlag(Qt::Window);
    resizeWithinScreen(model_view_, {1400, 900});
    tuning_panel_ = new TuningPanel(session_, this);
    tuning_panel_->setWindowFlag(Qt::Window);
    resizeWithinScreen(tuning_panel_, {1500, 950});
    // Its rig runs are saved as they end, beside the window's recordings and experiments.
    tuning_panel_->comparison()->setSessionsFolder([this] { return recording_panel_->baseFolder(); });
    connect(model_view_, &ModelView::tuneRequested, this, [this](const FopdtModel& m) {
        tuning_panel_->setModel(m);
        tuning_panel_->show();
        tuning_panel_->raise();
    });
    // The sessions browser opens a session's models here.
    connect(sessions_window_->browser(), &SessionsBrowser::openModelsRequested, this, [this](const QString& dir) {
        QString error;
        if (!model_view_->openSession(dir, &error)) {
            showMessage(error);
            return;
        }
        model_view_->show();
        model_view_->raise();
    });
    models_ = new QAction(this);
    models_->setObjectName("modelsAction");
    connect(models_, &QAction::triggered, this, [this] {
        model_view_->show();
        model_view_->raise();
    });
    tuning_ = new QAction(this);
    tuning_->setObjectName("tuningAction");
    connect(tuning_, &QAction::triggered, this, [this] {
        tuning_panel_->show();
        tuning_panel_->raise();
    });
    analysis_menu_ = new QMenu(this);
    analysis_menu_->setObjectName("analysisMenu");
    analysis_menu_->addActions({models_, tuning_});
    menuBar()->insertMenu(menus_[5]->menuAction(), analysis_menu_);
}

void MainWindow::retranslateAnalysis()
{
    if (!analysis_menu_)
        return;
    analysis_menu_->setTitle(tr("&Analysis"));
    models_->setText(tr("Models…"));
    models_->setStatusTip(tr("Fitted static and FOPDT models of a session folder"));
    tuning_->setText(tr("Controller tuning…"));
    tuning_->setStatusTip(tr("Tune a controller on a FOPDT model and run it on the rig"));
    model_view_->setWindowTitle(tr("FinLab — Models"));
    tuning_panel_->setWindowTitle(tr("FinLab — Controller tuning"));
}

}  // namespace finlab::ui
