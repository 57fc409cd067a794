#include "wizards/sweep_plan_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include "session/rig_session.h"
#include "wizards/run_folder.h"
#include "wizards/sweep_wizard.h"

namespace finlab::ui {

namespace {
QDoubleSpinBox* numberBox(double lo, double hi, int decimals, double step, const QString& suffix)
{
    auto* box = new QDoubleSpinBox;
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setSingleStep(step);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    return box;
}
}  // namespace

SweepPlanPage::SweepPlanPage(SweepWizard* wizard, const QString& default_dir) : QWizardPage(wizard), wizard_(wizard)
{
    setTitle(tr("Plan"));
    setSubTitle(tr("Choose a built-in plan or set the ranges; the rig's limits leave out the points they forbid."));

    preset_ = new QComboBox;
    preset_->addItem(tr("Custom"), QString());
    for (const QString& name : SweepPlan::presetNames())
        preset_->addItem(name, name);
    strategy_ = new QComboBox;
    strategy_->addItem(tr("Grid: every allowed point"), QStringLiteral("grid"));
    strategy_->addItem(tr("Adaptive: coarse scan, then refine"), QStringLiteral("adaptive"));
    ordering_ = new QComboBox;
    ordering_->addItem(tr("Serpentine"), QStringLiteral("serpentine"));
    ordering_->addItem(tr("Raster"), QStringLiteral("raster"));

    auto* ranges = new QGroupBox(tr("Ranges"));
    auto* grid = new QGridLayout(ranges);
    const QString heads[] = {tr("from"), tr("to"), tr("step")};
    for (int c = 0; c < 3; ++c)
        grid->addWidget(new QLabel(heads[c]), 0, c + 1, Qt::AlignCenter);
    const QString names[] = {tr("Amplitude a"), tr("Offset b"), tr("Frequency f")};
    for (int r = 0; r < 3; ++r) {
        grid->addWidget(new QLabel(names[r]), r + 1, 0);
        for (int c = 0; c < 3; ++c) {
            const bool f = r == 2;
            range_[r][c] = numberBox(c == 2 ? 0.0 : (r == 1 ? -90.0 : 0.0), f ? 50.0 : 90.0, f ? 2 : 1, f ? 0.1 : 1.0,
                                     f ? tr(" Hz") : tr(" deg"));
            grid->addWidget(range_[r][c], r + 1, c + 1);
        }
    }

    cycles_ = new QSpinBox;
    cycles_->setRange(0, 1000);
    settling_ = new QSpinBox;
    settling_->setRange(-1, 1000);
    min_settling_ = numberBox(-1.0, 1000.0, 1, 0.5, tr(" s"));
    auto* timing = new QGroupBox(tr("Each test"));
    auto* tf = new QFormLayout(timing);
    tf->addRow(tr("Measured cycles:"), cycles_);
    tf->addRow(tr("Settling cycles:"), settling_);
    tf->addRow(tr("Settle at least:"), min_settling_);
    tf->addRow(tr("Order:"), ordering_);

    limit_b_ = numberBox(0.0, 90.0, 1, 1.0, tr(" deg"));
    limit_sum_ = numberBox(0.0, 180.0, 1, 1.0, tr(" deg"));
    limit_speed_ = numberBox(0.0, 1000.0, 1, 1.0, tr(" deg·Hz"));
    limit_f_ = numberBox(0.0, 100.0, 2, 0.5, tr(" Hz"));
    auto* limits = new QGroupBox(tr("Limits (the plan may be stricter than the rig, never looser)"));
    auto* lf = new QFormLayout(limits);
    lf->addRow(tr("|b| at most:"), limit_b_);
    lf->addRow(tr("a + |b| at most:"), limit_sum_);
    lf->addRow(tr("a · f at most:"), limit_speed_);
    lf->addRow(tr("f at most:"), limit_f_);

    coarse_f_ = numberBox(0.0, 20.0, 2, 0.1, tr(" Hz"));
    refine_f_ = numberBox(0.0, 20.0, 2, 0.1, tr(" Hz"));
    adaptive_ = new QGroupBox(tr("Adaptive design"));
    auto* af = new QFormLayout(adaptive_);
    af->addRow(tr("Coarse frequency step:"), coarse_f_);
    af->addRow(tr("Refine around the best f by ±:"), refine_f_);

    tare_ = numberBox(0.0, 60.0, 1, 0.5, tr(" s"));
    samples_ = new QCheckBox(tr("Write every sample (samples.csv)"));
    samples_->setChecked(true);
    folder_ = new QLineEdit(default_dir);
    auto* browse = new QPushButton(tr("Browse…"));
    connect(browse, &QPushButton::clicked, this, &SweepPlanPage::browse);
    auto* folder_row = new QHBoxLayout;
    folder_row->addWidget(folder_, 1);
    folder_row->addWidget(browse);
    auto* output = new QGroupBox(tr("Session"));
    auto* of = new QFormLayout(output);
    of->addRow(tr("Folder:"), folder_row);
    of->addRow(tr("Tare before the first test:"), tare_);
    of->addRow(QString(), samples_);

    error_ = new QLabel;
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold"));

    auto* top = new QFormLayout;
    top->addRow(tr("Preset:"), preset_);
    top->addRow(tr("Strategy:"), strategy_);
    auto* layout = new QGridLayout(this);
    layout->addLayout(top, 0, 0, 1, 2);
    layout->addWidget(ranges, 1, 0);
    layout->addWidget(timing, 1, 1);
    layout->addWidget(limits, 2, 0);
    layout->addWidget(adaptive_, 2, 1);
    layout->addWidget(output, 3, 0, 1, 2);
    layout->addWidget(error_, 4, 0, 1, 2);
    layout->setRowStretch(5, 1);

    connect(preset_, &QComboBox::activated, this, &SweepPlanPage::applyPreset);
    connect(strategy_, &QComboBox::currentIndexChanged, this, &SweepPlanPage::updateAdaptiveGroup);
    // A changed field makes the plan a custom one.
    auto custom = [this] {
        if (!resumed_)
            plan_name_ = QStringLiteral("custom");
        error_->clear();
    };
    for (auto& row : range_)
        for (QDoubleSpinBox* b : row)
            connect(b, &QDoubleSpinBox::valueChanged, this, custom);
    for (QDoubleSpinBox* b : {min_settling_, limit_b_, limit_sum_, limit_speed_, limit_f_, coarse_f_, refine_f_})
        connect(b, &QDoubleSpinBox::valueChanged, this, custom);
    for (QSpinBox* b : {cycles_, settling_})
        connect(b, &QSpinBox::valueChanged, this, custom);

    // A small grid to start from: quick on the simulator, and a shape the operator can widen.
    SweepPlan start;
    start.a = {20.0, 60.0, 20.0};
    start.b = {-10.0, 10.0, 10.0};
    start.f = {1.0, 1.8, 0.4};
    start.limits = wizard_->rigSession()->limits();
    showPlan(start, default_dir, 2.0);
    resumed_ = false;
}

void SweepPlanPage::initializePage()
{
    if (!resumed_ && wizard_->rigSession()->isConnected()) {
        // The rig's limits, unless the operator made them stricter already.
        const RigLimits rig = wizard_->rigSession()->limits();
        limit_b_->setMaximum(rig.b_max_deg);
        limit_sum_->setMaximum(rig.amplitude_sum_max_deg);
        limit_speed_->setMaximum(rig.speed_limit_deg_hz);
        limit_f_->setMaximum(rig.f_max_hz);
    }
}

void SweepPlanPage::showPlan(const SweepPlan& plan, const QString& dir, double tare_s)
{
    const ParameterRange* ranges[] = {&plan.a, &plan.b, &plan.f};
    for (int r = 0; r < 3; ++r) {
        range_[r][0]->setValue(ranges[r]->from);
        range_[r][1]->setValue(ranges[r]->to);
        range_[r][2]->setValue(ranges[r]->step);
    }
    strategy_->setCurrentIndex(plan.strategy == SweepPlan::Strategy::Adaptive ? 1 : 0);
    ordering_->setCurrentIndex(plan.ordering == SweepPlan::Ordering::Serpentine ? 0 : 1);
    cycles_->setValue(plan.cycles_per_test);
    settling_->setValue(plan.settling_cycles);
    min_settling_->setValue(plan.min_settling_s);
    limit_b_->setValue(plan.limits.b_max_deg);
    limit_sum_->setValue(plan.limits.amplitude_sum_max_deg);
    limit_speed_->setValue(plan.limits.speed_limit_deg_hz);
    limit_f_->setValue(plan.limits.f_max_hz);
    coarse_f_->setValue(plan.adaptive.coarse_f_step_hz);
    refine_f_->setValue(plan.adaptive.refine_half_width_hz);
    tare_->setValue(tare_s);
    folder_->setText(dir);
    plan_name_ = plan.name;
    resumed_ = wizard_->state().resume;
    if (resumed_) {
        setSubTitle(tr("Resuming the session in %1 (tests done: %2). The plan is the session's own.")
                        .arg(dir)
                        .arg(wizard_->state().done.size()));
        for (QWidget* w : findChildren<QWidget*>())
            if (qobject_cast<QDoubleSpinBox*>(w) || qobject_cast<QSpinBox*>(w) || qobject_cast<QComboBox*>(w)
                || qobject_cast<QLineEdit*>(w) || qobject_cast<QPushButton*>(w))
                w->setEnabled(false);
    }
    const int preset = preset_->findData(plan.name);
    preset_->setCurrentIndex(preset >= 0 ? preset : 0);
    updateAdaptiveGroup();  // the index may not have changed, and then no signal told it
}

void SweepPlanPage::updateAdaptiveGroup()
{
    adaptive_->setEnabled(!resumed_ && strategy_->currentData() == QLatin1String("adaptive"));
}

void SweepPlanPage::applyPreset(int index)
{
    const QString name = preset_->itemData(index).toString();
    if (name.isEmpty())
        return;
    SweepPlan plan;
    QString error;
    if (!SweepPlan::preset(name, wizard_->rigSession()->limits(), &plan, &error)) {
        error_->setText(tr("The preset %1 does not fit this rig: %2").arg(name, error));
        return;
    }
    showPlan(plan, folder_->text(), tare_->value());
    error_->clear();
}

void SweepPlanPage::browse()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Session folder"), folder_->text());
    if (!dir.isEmpty())
        folder_->setText(dir);
}

bool SweepPlanPage::readPlan(SweepPlan* plan, QString* error) const
{
    auto range = [this](int r) {
        return QJsonObject{{"from", range_[r][0]->value()}, {"to", range_[r][1]->value()}, {"step", range_[r][2]->value()}};
    };
    QJsonObject json{{"name", plan_name_},
                     {"strategy", strategy_->currentData().toString()},
                     {"a_deg", range(0)},
                     {"b_deg", range(1)},
                     {"f_Hz", range(2)},
                     {"cycles_per_test", cycles_->value()},
                     {"settling_cycles", settling_->value()},
                     {"min_settling_s", min_settling_->value()},
                     {"ordering", ordering_->currentData().toString()},
                     {"limits", QJsonObject{{"b_max_deg", limit_b_->value()},
                                            {"amplitude_sum_max_deg", limit_sum_->value()},
                                            {"speed_limit_deg_Hz", limit_speed_->value()},
                                            {"f_max_Hz", limit_f_->value()}}}};
    if (strategy_->currentData() == "adaptive")
        json["adaptive"] = QJsonObject{{"coarse_f_step_Hz", coarse_f_->value()}, {"refine_half_width_Hz", refine_f_->value()}};
    // The same validation as a plan file: the message names the field and the reason.
    return SweepPlan::fromJson(json, wizard_->rigSession()->limits(), plan, error);
}

bool SweepPlanPage::validatePage()
{
    SweepWizardState& state = wizard_->state();
    auto refuse = [this](const QString& why) {
        error_->setText(why);
        return false;
    };
    if (!wizard_->rigSession()->isConnected())
        return refuse(tr("No rig is connected: connect one in the Rig panel first."));
    if (wizard_->rigSession()->isExperimentRunning())
        return refuse(tr("Another experiment is running: wait for it to end or abort it first."));
    if (state.resume)
        return true;  // the session's own plan, checked when it was opened
    SweepPlan plan;
    QString error;
    if (!readPlan(&plan, &error))
        return refuse(tr("The plan is refused: %1").arg(error));
    const QString dir = folder_->text().trimmed();
    if (dir.isEmpty())
        return refuse(tr("Folder: give the session folder."));
    // Held to the run's end, so that no other run (a window's or a command's) writes the folder.
    if (const QString why = claimRunFolder(dir, RunFolderUse::NewSession, &wizard_->folderLock()); !why.isEmpty())
        return refuse(why);
    state.plan = plan;
    state.dir = dir;
    state.tare_s = tare_->value();
    state.record_samples = samples_->isChecked();
    state.done.clear();
    error_->clear();
    return true;
}

}  // namespace finlab::ui
