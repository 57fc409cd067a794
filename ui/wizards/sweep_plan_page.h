#pragma once
// The sweep's plan: a built-in preset or custom ranges and steps for a, b, f, cycles per test,
// settling, limits, grid or adaptive, and the session folder. Checked by SweepPlan's own
// validation when Next is pressed; a refused plan shows the reason and goes no further.
#include <QWizardPage>

#include "experiments/sweep_plan.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace finlab::ui {

class SweepWizard;

class SweepPlanPage : public QWizardPage {
    Q_OBJECT
public:
    SweepPlanPage(SweepWizard* wizard, const QString& default_dir);

    // Fills the fields (e.g. from a preset or a session to resume); a resumed plan is read-only.
    void showPlan(const SweepPlan& plan, const QString& dir, double tare_s);
    // The plan the fields describe, checked against the rig's limits; false with *error (the
    // field and the reason) when it is refused.
    bool readPlan(SweepPlan* plan, QString* error) const;

    // For tests and the preset menu.
    QComboBox* presetBox() const { return preset_; }
    QComboBox* strategyBox() const { return strategy_; }
    QDoubleSpinBox* rangeBox(int parameter, int part) const { return range_[parameter][part]; }  // a b f; from to step
    QSpinBox* cyclesBox() const { return cycles_; }
    QSpinBox* settlingBox() const { return settling_; }
    QDoubleSpinBox* minSettlingBox() const { return min_settling_; }
    QDoubleSpinBox* tareBox() const { return tare_; }
    QLineEdit* folderEdit() const { return folder_; }
    QLabel* errorLabel() const { return error_; }
    QGroupBox* adaptiveGroup() const { return adaptive_; }  // enabled for the adaptive strategy only

    void initializePage() override;
    bool validatePage() override;

private:
    void applyPreset(int index);
    void browse();
    void updateAdaptiveGroup();

    SweepWizard* wizard_;
    QComboBox* preset_;
    QComboBox* strategy_;
    QComboBox* ordering_;
    QDoubleSpinBox* range_[3][3];
    QSpinBox* cycles_;
    QSpinBox* settling_;
    QDoubleSpinBox* min_settling_;
    QDoubleSpinBox* limit_b_;
    QDoubleSpinBox* limit_sum_;
    QDoubleSpinBox* limit_speed_;
    QDoubleSpinBox* limit_f_;
    QDoubleSpinBox* coarse_f_;
    QDoubleSpinBox* refine_f_;
    QGroupBox* adaptive_;
    QDoubleSpinBox* tare_;
    QCheckBox* samples_;
    QLineEdit* folder_;
    QLabel* error_;
    QString plan_name_ = QStringLiteral("custom");
    bool resumed_ = false;
};

}  // namespace finlab::ui
