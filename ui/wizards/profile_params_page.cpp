#include "wizards/profile_params_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "session/rig_session.h"
#include "wizards/profile_wizard.h"
#include "wizards/run_folder.h"

namespace finlab::ui {

namespace {
QDoubleSpinBox* numberBox(double lo, double hi, int decimals, const QString& suffix)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    return box;
}
}  // namespace

ProfileParamsPage::ProfileParamsPage(ProfileWizard* wizard, const QString& default_dir)
    : QWizardPage(wizard), wizard_(wizard)
{
    const bool step = wizard->kind() == ProfileWizard::Kind::Step;
    setTitle(tr("Parameters"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    const QString deg = tr(" deg"), hz = tr(" Hz"), s = tr(" s");
    if (!step) {
        setSubTitle(tr("At a fixed frequency the amplitude (and the offset) follow slow sines: the data for the "
                       "least-squares model of the forces."));
        mod_kind_ = new QComboBox;
        mod_kind_->addItem(tr("Amplitude: b = 0, a = base + |swing · sin(2π a_mod t)|"), QStringLiteral("amplitude"));
        mod_kind_->addItem(tr("Amplitude and offset: b = b_amp · sin(2π b_mod t), a = base + |(swing − |b|) · sin(2π a_mod t)|"),
                           QStringLiteral("amplitude-offset"));
        mod_[ModF] = numberBox(0.0, 50.0, 2, hz);
        mod_[ModABase] = numberBox(0.0, 90.0, 1, deg);
        mod_[ModASwing] = numberBox(0.0, 90.0, 1, deg);
        mod_[ModAMod] = numberBox(0.0, 10.0, 4, hz);
        mod_[ModBAmp] = numberBox(0.0, 90.0, 1, deg);
        mod_[ModBMod] = numberBox(0.0, 10.0, 4, hz);
        mod_[ModDuration] = numberBox(0.0, 100000.0, 1, s);
        addField(form, tr("Profile:"), mod_kind_, "profile");
        const QString labels[] = {tr("Frequency f:"),       tr("Smallest amplitude:"), tr("Amplitude swing:"),
                                  tr("Amplitude modulation:"), tr("Offset amplitude:"),   tr("Offset modulation:"),
                                  tr("Duration:")};
        const char* options[] = {"f", "a-base", "a-swing", "a-mod", "b-amp", "b-mod", "duration"};
        for (int i = 0; i < ModFields; ++i)
            addField(form, labels[i], mod_[i], options[i]);
        connect(mod_kind_, &QComboBox::activated, this, &ProfileParamsPage::resetModulation);
        resetModulation();
    } else {
        setSubTitle(tr("Step the amplitude or the offset at an operating point; each repeat holds the first value, "
                       "then the second: the data for the FOPDT fits of the force magnitude and angle."));
        step_kind_ = new QComboBox;
        step_kind_->addItem(tr("Amplitude steps (a)"), QStringLiteral("amplitude"));
        step_kind_->addItem(tr("Offset steps (b)"), QStringLiteral("offset"));
        step_[StepFrom] = numberBox(-90.0, 90.0, 1, deg);
        step_[StepTo] = numberBox(-90.0, 90.0, 1, deg);
        step_[StepA] = numberBox(0.0, 90.0, 1, deg);
        step_[StepB] = numberBox(-90.0, 90.0, 1, deg);
        step_[StepF] = numberBox(0.0, 50.0, 2, hz);
        step_[StepPre] = numberBox(0.0, 100000.0, 1, s);
        step_[StepPost] = numberBox(0.0, 100000.0, 1, s);
        repeats_ = new QSpinBox;
        repeats_->setRange(0, 10000);
        addField(form, tr("Kind:"), step_kind_, "kind");
        const QString labels[] = {tr("Before the step:"), tr("After the step:"), tr("Amplitude a:"),
                                  tr("Offset b:"),        tr("Frequency f:"),    tr("Seconds before:"),
                                  tr("Seconds after:")};
        const char* options[] = {"from", "to", "a", "b", "f", "pre", "post"};
        for (int i = 0; i < StepFields; ++i)
            addField(form, labels[i], step_[i], options[i]);
        addField(form, tr("Repeats:"), repeats_, "repeats");
        const StepProfile& p = wizard->state().step;
        step_[StepFrom]->setValue(p.from);
        step_[StepTo]->setValue(p.to);
        step_[StepA]->setValue(40.0);
        step_[StepB]->setValue(p.operating_point.b_deg);
        step_[StepF]->setValue(p.operating_point.f_hz);
        step_[StepPre]->setValue(p.pre_s);
        step_[StepPost]->setValue(p.post_s);
        repeats_->setValue(p.repeats);
        connect(step_kind_, &QComboBox::currentIndexChanged, this, &ProfileParamsPage::updateStepFields);
        updateStepFields();
    }
    tare_ = numberBox(0.0, 60.0, 1, s);
    tare_->setValue(2.0);
    addField(form, tr("Tare first:"), tare_, "tare");
    folder_ = new QLineEdit(default_dir);
    auto* browse = new QPushButton(tr("Browse…"));
    connect(browse, &QPushButton::clicked, this, &ProfileParamsPage::browse);
    auto* row = new QHBoxLayout;
    row->addWidget(folder_, 1);
    row->addWidget(browse);
    addField(form, tr("Folder:"), folder_, "out", row);
    error_ = new QLabel;
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold"));
    layout->addLayout(form);
    layout->addWidget(error_);
    layout->addStretch(1);
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Run"));
}

void ProfileParamsPage::addField(QFormLayout* form, const QString& label, QWidget* field, const char* option,
                                 QLayout* row)
{
    // The label is the operator's word; the tooltip names the headless command's option, so a
    // run set up here can be repeated from a script.
    const QString command = wizard_->kind() == ProfileWizard::Kind::Step ? QStringLiteral("step")
                                                                          : QStringLiteral("modulate");
    field->setToolTip(tr("On the command line: finlab %1 --%2").arg(command, QLatin1String(option)));
    if (row)
        form->addRow(label, row);
    else
        form->addRow(label, field);
}

void ProfileParamsPage::resetModulation()
{
    const bool offset = mod_kind_->currentData() == "amplitude-offset";
    const ModulationProfile p = offset ? ModulationProfile::amplitudeOffset() : ModulationProfile::amplitude();
    const double values[] = {p.f_hz, p.a_base_deg, p.a_swing_deg, p.a_mod_hz, p.b_amp_deg, p.b_mod_hz, p.duration_s};
    for (int i = 0; i < ModFields; ++i)
        mod_[i]->setValue(values[i]);
    mod_[ModBAmp]->setEnabled(offset);
    mod_[ModBMod]->setEnabled(offset);
}

void ProfileParamsPage::updateStepFields()
{
    const bool amplitude = step_kind_->currentData() == "amplitude";
    // The stepped parameter is set by from and to (as --a / --b are refused for it on the command line).
    step_[StepA]->setEnabled(!amplitude);
    step_[StepB]->setEnabled(amplitude);
}

void ProfileParamsPage::browse()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Output folder"), folder_->text());
    if (!dir.isEmpty())
        folder_->setText(dir);
}

bool ProfileParamsPage::validatePage()
{
    ProfileWizardState& state = wizard_->state();
    RigSession* rig = wizard_->rigSession();
    auto refuse = [this](const QString& why) {
        error_->setText(why);
        return false;
    };
    if (!rig->isConnected())
        return refuse(tr("No rig is connected: connect one in the Rig panel first."));
    if (rig->isExperimentRunning())
        return refuse(tr("Another experiment is running: wait for it to end or abort it first."));
    QString why;
    if (mod_kind_) {
        ModulationProfile p;
        ModulationProfile::parseKind(mod_kind_->currentData().toString(), &p.kind);
        p.f_hz = mod_[ModF]->value();
        p.a_base_deg = mod_[ModABase]->value();
        p.a_swing_deg = mod_[ModASwing]->value();
        p.a_mod_hz = mod_[ModAMod]->value();
        p.b_amp_deg = mod_[ModBAmp]->value();
        p.b_mod_hz = mod_[ModBMod]->value();
        p.duration_s = mod_[ModDuration]->value();
        why = p.check(rig->limits());
        if (why.isEmpty())
            state.modulation = p;
    } else {
        StepProfile p;
        StepProfile::parseKind(step_kind_->currentData().toString(), &p.kind);
        p.from = step_[StepFrom]->value();
        p.to = step_[StepTo]->value();
        const bool amplitude = p.kind == StepProfile::Kind::Amplitude;
        p.operating_point = {amplitude ? 0.0 : step_[StepA]->value(), amplitude ? step_[StepB]->value() : 0.0,
                             step_[StepF]->value()};
        p.pre_s = step_[StepPre]->value();
        p.post_s = step_[StepPost]->value();
        p.repeats = repeats_->value();
        why = p.check(rig->limits());
        if (why.isEmpty())
            state.step = p;
    }
    if (!why.isEmpty())
        return refuse(tr("Refused: %1").arg(why));
    const QString dir = folder_->text().trimmed();
    if (dir.isEmpty())
        return refuse(tr("Folder: give the output folder."));
    // Held to the run's end, so that no other run (a window's or a command's) writes the folder.
    if (const QString taken = claimRunFolder(dir, RunFolderUse::NewSession, &wizard_->folderLock()); !taken.isEmpty())
        return refuse(taken);
    state.dir = dir;
    state.tare_s = tare_->value();
    error_->clear();
    return true;
}

}  // namespace finlab::ui
