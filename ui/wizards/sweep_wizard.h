#pragma once
// Experiments > Sweep…: plan -> preview -> run -> results. The run is a SweepJob on the rig
// session's acquisition thread, writing the same session folder as `finlab sweep`, so either can
// resume what the other started. Experiments > Resume a session… opens the wizard on an
// interrupted session (openForResume).
#include <QWizard>
#include <memory>
#include <vector>

#include "experiments/sweep_plan.h"
#include "experiments/sweep_result.h"
#include "session/output_lock.h"

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class SweepPlanPage;
class SweepPreviewPage;
class SweepRunPage;
class SweepResultsPage;

// What the pages share: the plan, where it goes, what has been measured.
struct SweepWizardState {
    SweepPlan plan;
    QString dir;
    double tare_s = 2.0;
    bool record_samples = true;
    bool resume = false;
    std::vector<TestResult> done;     // tests the session held when the run started
    std::vector<TestResult> results;  // every test once the run has completed
    SweepSummary summary;
};

class SweepWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId { Plan, Preview, Run, Results };

    SweepWizard(RigSession* session, const QString& default_dir, QWidget* parent = nullptr);
    ~SweepWizard() override;

    // Continue the interrupted session in `dir`: the plan comes from its metadata.json and the
    // connected rig must be the one it was started on. False with *error otherwise, and for a
    // complete session (SweepSession::isComplete: nothing is left to run), which is not touched.
    bool openForResume(const QString& dir, QString* error);
    // Shows the results of the session in `dir` (complete, or what an interrupted one holds) on
    // the results page, without a rig. False with *error when the folder is not a sweep session.
    bool openResults(const QString& dir, QString* error);

    RigSession* rigSession() const { return session_; }
    SweepWizardState& state() { return state_; }
    // DIR.lock of the session folder, from the plan page's Next (or openForResume) until the run
    // starts; the run's job holds it from there to its end.
    OutputLock& folderLock() { return folder_lock_; }
    SweepPlanPage* planPage() const { return plan_page_; }
    SweepPreviewPage* previewPage() const { return preview_page_; }
    SweepRunPage* runPage() const { return run_page_; }
    SweepResultsPage* resultsPage() const { return results_page_; }

    void reject() override;

private:
    RigSession* session_;
    SweepWizardState state_;
    OutputLock folder_lock_;
    SweepPlanPage* plan_page_;
    SweepPreviewPage* preview_page_;
    SweepRunPage* run_page_;
    SweepResultsPage* results_page_;
};

}  // namespace finlab::ui
