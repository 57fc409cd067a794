#pragma once
// Experiments > Modulated sweep… and Step test…: parameters (as `finlab modulate` and `finlab
// step` take them) -> run with a live plot -> the force magnitude and angle traces. The run is a
// ProfileJob on the rig session's acquisition thread and writes the folder the commands write,
// so `finlab fit` and `finlab fit-step --in` read it.
#include <QWizard>
#include <vector>

#include "experiments/profile_runner.h"
#include "session/output_lock.h"

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class ProfileParamsPage;
class ProfileRunPage;
class ProfileResultPage;

struct ProfileWizardState {
    ModulationProfile modulation = ModulationProfile::amplitude();
    StepProfile step;
    QString dir;
    double tare_s = 2.0;
    // Filled by the run.
    QString samples_path;
    quint64 rows = 0;
    std::vector<StepLevels> levels;           // step tests
    double forward_vs_a = 0.0, lateral_vs_b = 0.0;  // modulated runs
};

class ProfileWizard : public QWizard {
    Q_OBJECT
public:
    enum class Kind { Modulation, Step };
    enum PageId { Params, Run, Result };

    ProfileWizard(Kind kind, RigSession* session, const QString& default_dir, QWidget* parent = nullptr);

    Kind kind() const { return kind_; }
    RigSession* rigSession() const { return session_; }
    ProfileWizardState& state() { return state_; }
    // DIR.lock of the output folder, from the parameters page's Next until the run starts; the
    // run's job holds it from there to its end.
    OutputLock& folderLock() { return folder_lock_; }
    ProfileParamsPage* paramsPage() const { return params_; }
    ProfileRunPage* runPage() const { return run_; }
    ProfileResultPage* resultPage() const { return result_; }

    // "modulate" or "step": the command whose folder this wizard writes.
    QString command() const { return kind_ == Kind::Step ? QStringLiteral("step") : QStringLiteral("modulate"); }
    QJsonObject parameters() const;
    double durationS() const;

    void reject() override;

private:
    Kind kind_;
    RigSession* session_;
    ProfileWizardState state_;
    OutputLock folder_lock_;
    ProfileParamsPage* params_;
    ProfileRunPage* run_;
    ProfileResultPage* result_;
};

}  // namespace finlab::ui
