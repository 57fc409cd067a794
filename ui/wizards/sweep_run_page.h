#pragma once
// Runs the sweep: a SweepJob on the rig session's acquisition thread, writing the session folder
// exactly as `finlab sweep` does. Progress with the tank time left, the live forward force of the
// test in progress, Pause / Resume and Abort (the tail is centred; the session can be resumed).
// A lost device is waited out by the job; the status line says so, and when it is back.
#include <QWizardPage>
#include <memory>

#include "experiments/sweep_runner.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;

namespace finlab {
class RigSession;
class SweepJob;
class SweepSession;
}

namespace finlab::ui {

class PlotView;
class SweepWizard;

class SweepRunPage : public QWizardPage {
    Q_OBJECT
public:
    explicit SweepRunPage(SweepWizard* wizard);
    ~SweepRunPage() override;

    void initializePage() override;
    bool isComplete() const override { return completed_; }

    bool isRunning() const { return running_; }
    void abortRun();
    void togglePause();

    QProgressBar* progressBar() const { return progress_; }
    QLabel* statusLabel() const { return status_; }
    QLabel* commandLabel() const { return current_; }
    QPushButton* pauseButton() const { return pause_; }
    QPushButton* abortButton() const { return abort_; }
    PlotView* livePlot() const { return live_; }
    std::size_t completedTests() const { return completed_tests_; }

signals:
    void runEnded(bool completed);

private:
    void start();
    void showProgress(const SweepProgress& p);
    void showOutage(bool lost, const QString& why);
    void finished(bool ok, const QString& message);
    void tick();

    SweepWizard* wizard_;
    // Its own: the page's destructor (which aborts a run) runs after the wizard's.
    RigSession* rig_;
    QLabel* status_;
    QLabel* current_;
    QProgressBar* progress_;
    QPushButton* pause_;
    QPushButton* abort_;
    PlotView* live_;
    QTimer* timer_;
    std::shared_ptr<SweepSession> sweep_session_;
    std::shared_ptr<SweepJob> job_;
    bool running_ = false;
    bool taring_ = false;  // the job's tare, until its first progress
    bool in_outage_ = false;  // a device is lost: the history's last command is stale
    bool completed_ = false;
    std::size_t completed_tests_ = 0;
    QMetaObject::Connection finished_connection_;
    QMetaObject::Connection outage_connection_;
};

}  // namespace finlab::ui
