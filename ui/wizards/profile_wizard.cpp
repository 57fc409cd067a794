#include "wizards/profile_wizard.h"

#include "wizards/profile_params_page.h"
#include "wizards/profile_result_page.h"
#include "wizards/profile_run_page.h"
#include "screen_fit.h"

namespace finlab::ui {

ProfileWizard::ProfileWizard(Kind kind, RigSession* session, const QString& default_dir, QWidget* parent)
    : QWizard(parent), kind_(kind), session_(session)
{
    setWindowTitle(kind == Kind::Step ? tr("Step test") : tr("Modulated sweep"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage);
    setOption(QWizard::NoCancelButtonOnLastPage);
    state_.step.kind = StepProfile::Kind::Amplitude;
    state_.step.from = 20.0;
    state_.step.to = 40.0;
    state_.step.operating_point = {0.0, 0.0, 1.4};
    params_ = new ProfileParamsPage(this, default_dir);
    run_ = new ProfileRunPage(this);
    result_ = new ProfileResultPage(this);
    setPage(Params, params_);
    setPage(Run, run_);
    setPage(Result, result_);
    resizeWithinScreen(this, {1100, 760});
}

QJsonObject ProfileWizard::parameters() const
{
    return kind_ == Kind::Step ? state_.step.toJson() : state_.modulation.toJson();
}

double ProfileWizard::durationS() const
{
    return kind_ == Kind::Step ? state_.step.durationS() : state_.modulation.duration_s;
}

void ProfileWizard::reject()
{
    run_->abortRun();  // the tail is centred; the samples so far stay in the folder
    QWizard::reject();
}

}  // namespace finlab::ui
