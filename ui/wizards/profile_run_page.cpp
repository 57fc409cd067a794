#include "wizards/profile_run_page.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>

#include "experiments/profile_job.h"
#include "experiments/session_metadata.h"
#include "plot/plot_view.h"
#include "session/rig_session.h"
#include "wizards/outage_text.h"
#include "wizards/profile_wizard.h"

namespace finlab::ui {

ProfileRunPage::ProfileRunPage(ProfileWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard), rig_(wizard->rigSession())
{
    setTitle(tr("Run"));
    status_ = new QLabel;
    status_->setWordWrap(true);
    progress_ = new QProgressBar;
    progress_->setFormat(tr("%p %"));
    abort_ = new QPushButton(tr("Abort"));
    abort_->setStyleSheet(QStringLiteral("QPushButton:enabled { color: #b00020; font-weight: bold }"));
    live_ = new PlotView;
    live_->setTitle(tr("Cycle-averaged force"));
    live_->setSource(&wizard_->rigSession()->history(), QStringLiteral("t_s"),
                     {{QStringLiteral("forward_cycle_N"), tr("forward (N)")},
                      {QStringLiteral("lateral_cycle_N"), tr("lateral (N)")}});
    live_->setAxisTitles(tr("t (s)"), tr("N"));
    live_->setWindowSeconds(60.0);
    live_->setGapSeconds(kSampleGapS);
    auto* bar = new QHBoxLayout;
    bar->addWidget(progress_, 1);
    bar->addWidget(abort_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(bar);
    layout->addWidget(status_);
    layout->addWidget(live_, 1);
    timer_ = new QTimer(this);
    timer_->setInterval(100);
    connect(timer_, &QTimer::timeout, this, &ProfileRunPage::tick);
    connect(abort_, &QPushButton::clicked, this, &ProfileRunPage::abortRun);
    setCommitPage(true);
}

ProfileRunPage::~ProfileRunPage() { abortRun(); }

void ProfileRunPage::initializePage()
{
    completed_ = false;
    RigSession* rig = wizard_->rigSession();
    ProfileWizardState& state = wizard_->state();
    ForceMapping mapping;
    mapping.bar_length_m = rig->rigMetadata().value("bar_length_m").toDouble(mapping.bar_length_m);
    ProfileJobSpec spec;
    spec.command = wizard_->command();
    spec.dir = state.dir;
    spec.rig_options = rigOptionsRecord(rig->spec(), rig->rigMetadata(), mapping, rig->limits());
    spec.parameters = wizard_->parameters();
    if (wizard_->kind() == ProfileWizard::Kind::Step) {
        const StepProfile p = state.step;
        spec.profile = [p](double t) { return p.at(t); };
    } else {
        const ModulationProfile p = state.modulation;
        spec.profile = [p](double t) { return p.at(t); };
    }
    spec.duration_s = wizard_->durationS();
    spec.tare_s = state.tare_s;
    auto job = std::make_shared<ProfileJob>(spec);
    auto levels = std::make_shared<StepLevelMeter>(state.step);
    auto follow = std::make_shared<FollowMeter>();
    job->addConsumer(wizard_->kind() == ProfileWizard::Kind::Step ? static_cast<SampleConsumer*>(levels.get())
                                                                  : static_cast<SampleConsumer*>(follow.get()));
    // The folder's lock goes with the job, when the thread is done with it (not when the window closes).
    auto folder_lock = std::make_shared<OutputLock>(std::move(wizard_->folderLock()));
    ExperimentJob run = [job, levels, follow, folder_lock](AcquisitionLoop& loop, const std::atomic<bool>& stop,
                                                           QString* why) { return job->run(loop, &stop, why); };
    finished_connection_ = connect(rig, &RigSession::experimentFinished, this, &ProfileRunPage::finished);
    outage_connection_ = connect(rig, &RigSession::outageChanged, this, &ProfileRunPage::showOutage);
    QString error;
    if (!rig->startExperiment(std::move(run), &error)) {
        disconnect(finished_connection_);
        disconnect(outage_connection_);
        status_->setText(tr("Cannot start: %1").arg(error));  // the job, and the folder's lock with it, are gone
        abort_->setEnabled(false);
        return;
    }
    job_ = job;
    levels_ = levels;
    follow_ = follow;
    running_ = true;
    abort_->setEnabled(true);
    const PlotHistory& h = rig->history();
    const double before = lastSampleTime(h);
    t_start_ = (std::isfinite(before) ? before : 0.0) + state.tare_s;
    live_->setEarliestX(before);  // the run's samples only, not the live view's before it
    status_->setText(tr("Taring, then %1 s of %2 into %3.")
                         .arg(spec.duration_s)
                         .arg(wizard_->kind() == ProfileWizard::Kind::Step ? tr("step test") : tr("modulated sweep"))
                         .arg(state.dir));
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    timer_->start();
}

void ProfileRunPage::tick()
{
    live_->refresh();
    const PlotHistory& h = wizard_->rigSession()->history();
    const int t = h.column(QStringLiteral("t_s"));
    const double newest = lastSampleTime(h);  // -infinity while the history is empty
    if (rebasing_ && newest > rebase_after_t_) {
        const std::size_t first_back = h.range(t, rebase_after_t_, std::numeric_limits<double>::infinity()).first;
        const std::size_t row = h.values(t)[first_back] > rebase_after_t_ ? first_back : first_back + 1;
        t_start_ = h.values(t)[std::min(row, h.rows() - 1)] + wizard_->state().tare_s;
        rebasing_ = false;
    }
    if (running_ && std::isfinite(newest)) {
        const double fraction = (newest - t_start_) / std::max(1e-9, wizard_->durationS());
        progress_->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000));
    }
}

void ProfileRunPage::showOutage(bool lost, const QString& why)
{
    if (lost) {
        status_->setText(outageLostText(why, OutagePhase::Tare));
        return;
    }
    status_->setText(outageBackText(OutagePhase::Tare));
    // The run starts a tare after the first samples that came back, which reach the history after
    // this notice: tick() finds them past the last row before the outage.
    rebase_after_t_ = lastSampleTime(wizard_->rigSession()->history());
    rebasing_ = true;
}

void ProfileRunPage::abortRun()
{
    if (running_)
        rig_->abortExperiment();
}

void ProfileRunPage::finished(bool ok, const QString& message)
{
    disconnect(finished_connection_);
    disconnect(outage_connection_);
    running_ = false;
    timer_->stop();
    live_->refresh();
    abort_->setEnabled(false);
    ProfileWizardState& state = wizard_->state();
    state.samples_path = job_->hasSamplesFile() ? job_->samplesPath() : QString();
    state.rows = job_->rows();
    if (!ok) {
        status_->setText(tr("The run failed: %1. The tail is centred.").arg(message));
    } else if (job_->aborted() && !job_->hasSamplesFile()) {
        status_->setText(tr("Aborted during the tare; nothing was recorded. The tail is centred."));
    } else if (job_->aborted()) {
        status_->setText(tr("Aborted; the tail is centred and the %1 samples so far are in %2.")
                             .arg(state.rows).arg(state.samples_path));
    } else {
        state.levels = levels_->levels();
        state.forward_vs_a = follow_->forwardVsA();
        state.lateral_vs_b = follow_->lateralVsB();
        completed_ = true;
        progress_->setValue(progress_->maximum());
        status_->setText(tr("Recorded %1 samples to %2.").arg(state.rows).arg(state.samples_path));
    }
    emit completeChanged();
    emit runEnded(completed_);
}

}  // namespace finlab::ui
