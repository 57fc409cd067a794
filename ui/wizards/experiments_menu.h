#pragma once
// The window's Experiments menu: Sweep…, Resume a session…, Modulated sweep…, Step test…. Each
// opens its wizard on the window's rig session; the wizards run their experiment through
// RigSession::startExperiment.
#include <QMenu>
#include <functional>

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class ExperimentsMenu : public QMenu {
    Q_OBJECT
public:
    // sessions_folder: the window's sessions folder at the time a wizard opens (the Recording
    // panel's), so experiments and recordings land side by side in the Sessions browser.
    ExperimentsMenu(RigSession* session, std::function<QString()> sessions_folder, QWidget* parent);

    QAction* sweepAction() const { return sweep_; }
    QAction* resumeAction() const { return resume_; }
    QAction* modulationAction() const { return modulation_; }
    QAction* stepAction() const { return step_; }

    void openSweep();
    // Asks for the folder and opens the sweep wizard on it; says why when it cannot be resumed.
    void openResume();
    // The results page of the sweep session in `dir` (from the sessions browser).
    void openSweepResults(const QString& dir);
    void openModulation();
    void openStep();

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    // A new folder under the sessions folder, named after `kind` and the time.
    QString newFolder(const QString& kind) const;

    RigSession* session_;
    std::function<QString()> sessions_folder_;
    QAction* sweep_;
    QAction* resume_;
    QAction* modulation_;
    QAction* step_;
};

}  // namespace finlab::ui
