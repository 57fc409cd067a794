#pragma once
// Runs a modulated sweep or step test as a ProfileJob on the rig session's acquisition thread,
// with the live cycle-averaged force magnitude, a progress bar and Abort (the tail is centred;
// the samples so far stay in the folder).
#include <QWizardPage>
#include <memory>

class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;

namespace finlab {
class ProfileJob;
class RigSession;
class StepLevelMeter;
class FollowMeter;
}

namespace finlab::ui {

class PlotView;
class ProfileWizard;

class ProfileRunPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ProfileRunPage(ProfileWizard* wizard);
    ~ProfileRunPage() override;
    void initializePage() override;
    bool isComplete() const override { return completed_; }

    bool isRunning() const { return running_; }
    void abortRun();
    QLabel* statusLabel() const { return status_; }
    QPushButton* abortButton() const { return abort_; }
    PlotView* livePlot() const { return live_; }

signals:
    void runEnded(bool completed);

private:
    void finished(bool ok, const QString& message);
    void tick();
    // A device lost during the tare (the job waits it out and tares again; one lost later ends
    // the run, which finished() reports).
    void showOutage(bool lost, const QString& why);

    ProfileWizard* wizard_;
    // Its own: the page's destructor (which aborts a run) runs after the wizard's.
    RigSession* rig_;
    QLabel* status_;
    QProgressBar* progress_;
    QPushButton* abort_;
    PlotView* live_;
    QTimer* timer_;
    std::shared_ptr<ProfileJob> job_;
    std::shared_ptr<StepLevelMeter> levels_;
    std::shared_ptr<FollowMeter> follow_;
    double t_start_ = 0.0;  // rig time the profile starts at, for the progress bar
    bool rebasing_ = false;  // a tare after an outage: t_start_ follows the first samples back
    double rebase_after_t_ = 0.0;
    bool running_ = false;
    bool completed_ = false;
    QMetaObject::Connection finished_connection_;
    QMetaObject::Connection outage_connection_;
};

}  // namespace finlab::ui
