#pragma once
// The run's result from its samples.csv: the cycle-averaged force magnitude and angle over time
// with the commanded a and b, and the settled levels around each step (step tests) or how closely
// the forces followed a and b (modulated sweeps).
#include <QWizardPage>
#include <memory>

#include "plot/plot_history.h"

class QLabel;
class QTableWidget;
class QTimer;

namespace finlab::ui {

class PlotView;
class ProfileWizard;

class ProfileResultPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ProfileResultPage(ProfileWizard* wizard);
    void initializePage() override;

    const PlotHistory& data() const { return data_; }
    PlotView* magnitudePlot() const { return magnitude_; }
    PlotView* anglePlot() const { return angle_; }
    QTableWidget* levelsTable() const { return levels_; }
    QLabel* summaryLabel() const { return summary_; }

private:
    ProfileWizard* wizard_;
    PlotHistory data_;
    QLabel* summary_;
    PlotView* magnitude_;
    PlotView* angle_;
    QTableWidget* levels_;
    QTimer* refresh_;
};

}  // namespace finlab::ui
