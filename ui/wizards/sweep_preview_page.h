#pragma once
// What the plan will do before the tank is used: the number of tests, the estimated tank time
// (the runner's own estimate) and the planned tests over the a-f plane, one chart per offset b.
#include <QWizardPage>

class QLabel;
class QTabWidget;

namespace finlab::ui {

class ScatterView;
class SweepWizard;

class SweepPreviewPage : public QWizardPage {
    Q_OBJECT
public:
    explicit SweepPreviewPage(SweepWizard* wizard);
    void initializePage() override;

    std::size_t plannedTests() const { return planned_; }
    double estimatedS() const { return estimated_s_; }
    QTabWidget* charts() const { return tabs_; }
    QLabel* summaryLabel() const { return summary_; }

private:
    SweepWizard* wizard_;
    QLabel* summary_;
    QTabWidget* tabs_;
    std::size_t planned_ = 0;
    double estimated_s_ = 0.0;
};

// "1:02:03" or "42.0 s", as the command line prints durations.
QString formatTankTime(double seconds);

}  // namespace finlab::ui
