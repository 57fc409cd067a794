#pragma once
// The parameters of a modulated sweep or a step test, the same as `finlab modulate` and `finlab
// step` take, checked against the rig's limits (the profile's own check) before the run.
#include <QWizardPage>

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QLayout;
class QLineEdit;
class QSpinBox;

namespace finlab::ui {

class ProfileWizard;

class ProfileParamsPage : public QWizardPage {
    Q_OBJECT
public:
    ProfileParamsPage(ProfileWizard* wizard, const QString& default_dir);
    bool validatePage() override;

    // Modulation: profile kind, f, a base, a swing, a mod, b amp, b mod, duration.
    QComboBox* modulationKindBox() const { return mod_kind_; }
    QDoubleSpinBox* modulationBox(int i) const { return mod_[i]; }
    // Step: kind, from, to, a, b, f, pre, post; repeats.
    QComboBox* stepKindBox() const { return step_kind_; }
    QDoubleSpinBox* stepBox(int i) const { return step_[i]; }
    QSpinBox* repeatsBox() const { return repeats_; }
    QDoubleSpinBox* tareBox() const { return tare_; }
    QLineEdit* folderEdit() const { return folder_; }
    QLabel* errorLabel() const { return error_; }

    enum ModulationField { ModF, ModABase, ModASwing, ModAMod, ModBAmp, ModBMod, ModDuration, ModFields };
    enum StepField { StepFrom, StepTo, StepA, StepB, StepF, StepPre, StepPost, StepFields };

private:
    void addField(QFormLayout* form, const QString& label, QWidget* field, const char* option,
                  QLayout* row = nullptr);
    void resetModulation();
    void updateStepFields();
    void browse();

    ProfileWizard* wizard_;
    QComboBox* mod_kind_ = nullptr;
    QDoubleSpinBox* mod_[ModFields] = {};
    QComboBox* step_kind_ = nullptr;
    QDoubleSpinBox* step_[StepFields] = {};
    QSpinBox* repeats_ = nullptr;
    QDoubleSpinBox* tare_;
    QLineEdit* folder_;
    QLabel* error_;
};

}  // namespace finlab::ui
