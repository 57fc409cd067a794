#include "wizards/sweep_run_page.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "experiments/session_metadata.h"
#include "experiments/sweep_job.h"
#include "experiments/sweep_session.h"
#include "plot/plot_view.h"
#include "session/rig_session.h"
#include "wizards/outage_text.h"
#include "wizards/sweep_preview_page.h"
#include "wizards/sweep_wizard.h"

namespace finlab::ui {

SweepRunPage::SweepRunPage(SweepWizard* wizard)
    : QWizardPage(wizard), wizard_(wizard), rig_(wizard->rigSession())
{
    setTitle(tr("Run"));
    setSubTitle(tr("Each test settles, then its forward and side force are averaged over whole cycles and journalled."));
    status_ = new QLabel;
    status_->setWordWrap(true);
    current_ = new QLabel;
    progress_ = new QProgressBar;
    progress_->setFormat(tr("%v of %m tests"));
    pause_ = new QPushButton(tr("Pause"));
    abort_ = new QPushButton(tr("Abort"));
    abort_->setStyleSheet(QStringLiteral("QPushButton:enabled { color: #b00020; font-weight: bold }"));
    live_ = new PlotView;
    live_->setTitle(tr("Forward force of the test in progress"));
    live_->setSource(&wizard_->rigSession()->history(), QStringLiteral("t_s"),
                     {{QStringLiteral("forward_N"), tr("forward (N)")},
                      {QStringLiteral("forward_cycle_N"), tr("cycle mean (N)")}});
    live_->setAxisTitles(tr("t (s)"), tr("N"));
    live_->setWindowSeconds(10.0);
    live_->setGapSeconds(kSampleGapS);  // no line across the tare or an outage
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(progress_, 1);
    buttons->addWidget(pause_);
    buttons->addWidget(abort_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addWidget(status_);
    layout->addWidget(current_);
    layout->addWidget(live_, 1);
    timer_ = new QTimer(this);
    timer_->setInterval(100);
    connect(timer_, &QTimer::timeout, this, &SweepRunPage::tick);
    connect(pause_, &QPushButton::clicked, this, &SweepRunPage::togglePause);
    connect(abort_, &QPushButton::clicked, this, &SweepRunPage::abortRun);
    setCommitPage(true);
}

SweepRunPage::~SweepRunPage() { abortRun(); }

void SweepRunPage::initializePage()
{
    completed_ = false;
    start();
}

void SweepRunPage::start()
{
    RigSession* rig = wizard_->rigSession();
    SweepWizardState& state = wizard_->state();
    auto session = std::make_shared<SweepSession>();
    QString error;
    bool ok = false;
    if (state.resume) {
        ok = session->resume(state.dir, &error);
    } else {
        ForceMapping mapping;
        mapping.bar_length_m = rig->rigMetadata().value("bar_length_m").toDouble(mapping.bar_length_m);
        const QJsonObject options = rigOptionsRecord(rig->spec(), rig->rigMetadata(), mapping, rig->limits());
        ok = session->create(state.dir, sweepSessionMetadata(rig->rigMetadata(), options, state.plan, state.tare_s), &error);
    }
    if (!ok) {
        wizard_->folderLock().release();
        status_->setText(tr("Cannot start: %1").arg(error));
        pause_->setEnabled(false);
        abort_->setEnabled(false);
        return;
    }
    state.done = session->completed();
    auto job = std::make_shared<SweepJob>(*session, state.plan, SweepJobOptions{state.tare_s, state.record_samples, state.resume});
    QPointer<SweepRunPage> self(this);
    auto toGui = [self](auto f) {
        QMetaObject::invokeMethod(self, [self, f] { if (self) f(self.data()); }, Qt::QueuedConnection);
    };
    SweepJob::Callbacks callbacks;
    callbacks.started = [toGui](const SweepProgress& p) { toGui([p](SweepRunPage* page) { page->showProgress(p); }); };
    callbacks.progress = callbacks.started;
    job->setCallbacks(callbacks);
    // The job owns nothing of the page: it keeps the session alive, and the folder's lock held,
    // until the thread is done with them (a window closed mid-run lets go of neither before).
    auto folder_lock = std::make_shared<OutputLock>(std::move(wizard_->folderLock()));
    ExperimentJob run = [job, session, folder_lock](AcquisitionLoop& loop, const std::atomic<bool>& stop, QString* why) {
        return job->run(loop, &stop, why);
    };
    disconnect(finished_connection_);
    disconnect(outage_connection_);
    finished_connection_ = connect(rig, &RigSession::experimentFinished, this, &SweepRunPage::finished);
    outage_connection_ = connect(rig, &RigSession::outageChanged, this, &SweepRunPage::showOutage);
    if (!rig->startExperiment(std::move(run), &error)) {
        disconnect(finished_connection_);
        disconnect(outage_connection_);
        QString ignored;
        session->close(&ignored);  // the job, and the folder's lock with it, are gone
        status_->setText(tr("Cannot start: %1").arg(error));
        return;
    }
    sweep_session_ = session;
    job_ = job;
    running_ = true;
    taring_ = state.tare_s > 0.0;
    in_outage_ = false;
    completed_tests_ = state.done.size();
    pause_->setEnabled(true);
    pause_->setText(tr("Pause"));
    abort_->setEnabled(true);
    status_->setText(tr("Taring and starting in %1…").arg(state.dir));
    live_->setEarliestX(lastSampleTime(rig->history()));  // the run's samples only, not the live view's before it
    live_->invalidate();
    timer_->start();
}

void SweepRunPage::showProgress(const SweepProgress& p)
{
    taring_ = false;
    completed_tests_ = p.completed;
    progress_->setMaximum(static_cast<int>(std::max<std::size_t>(1, p.planned)));
    progress_->setValue(static_cast<int>(p.completed));
    QString text = tr("%1 of %2 tests; tank time %3, about %4 left.")
                       .arg(p.completed)
                       .arg(p.planned)
                       .arg(formatTankTime(p.elapsed_s), formatTankTime(p.remaining_s));
    if (p.completed > 0) {
        const TestResult& r = p.last;
        text += QLatin1Char(' ') + tr("Last: a %1, b %2, f %3 → forward %4 N, lateral %5 N.")
                                       .arg(r.waveform.a_deg)
                                       .arg(r.waveform.b_deg)
                                       .arg(r.waveform.f_hz)
                                       .arg(r.forward_N, 0, 'f', 4)
                                       .arg(r.lateral_N, 0, 'f', 4);
    }
    if (job_ && job_->isPaused())
        text += QLatin1Char(' ') + tr("Paused: the tail is centred.");
    status_->setText(text);
}

void SweepRunPage::showOutage(bool lost, const QString& why)
{
    in_outage_ = lost;
    tick();
    const OutagePhase phase = taring_ ? OutagePhase::Tare : OutagePhase::Test;
    status_->setText(lost ? outageLostText(why, phase) : outageBackText(phase));
}

void SweepRunPage::tick()
{
    live_->refresh();
    const PlotHistory& h = wizard_->rigSession()->history();
    const int a = h.column(QStringLiteral("a_deg")), b = h.column(QStringLiteral("b_deg")), f = h.column(QStringLiteral("f_Hz"));
    if (in_outage_)
        current_->setText(tr("Commanded now: nothing; the rig stopped the tail and it stays centred until the device is back."));
    else if (h.rows() > 0 && a >= 0 && b >= 0 && f >= 0)
        current_->setText(tr("Commanded now: a = %1 deg, b = %2 deg, f = %3 Hz")
                              .arg(h.values(a).back(), 0, 'f', 1)
                              .arg(h.values(b).back(), 0, 'f', 1)
                              .arg(h.values(f).back(), 0, 'f', 2));
}

void SweepRunPage::togglePause()
{
    if (!job_ || !running_)
        return;
    if (job_->isPaused()) {
        job_->resume();
        pause_->setText(tr("Pause"));
    } else {
        job_->pause();
        pause_->setText(tr("Resume"));
        status_->setText(status_->text() + QLatin1Char(' ') + tr("Paused: the tail is centred."));
    }
}

void SweepRunPage::abortRun()
{
    if (running_)
        rig_->abortExperiment();
}

void SweepRunPage::finished(bool ok, const QString& message)
{
    disconnect(finished_connection_);
    disconnect(outage_connection_);
    running_ = false;
    timer_->stop();
    tick();
    pause_->setEnabled(false);
    abort_->setEnabled(false);
    SweepWizardState& state = wizard_->state();
    const std::size_t done = sweep_session_ ? sweep_session_->completed().size() : 0;
    if (!ok) {
        status_->setText(tr("The sweep failed: %1. The tail is centred; %2 tests are kept in %3.")
                             .arg(message).arg(done).arg(state.dir));
    } else if (job_->outcome() == SweepJob::Outcome::Interrupted) {
        status_->setText(tr("Interrupted after %1 tests; the tail is centred. Continue with Experiments > Resume a "
                            "session… or: finlab sweep --out %2 --resume")
                             .arg(done).arg(state.dir));
    } else {
        state.results = sweep_session_->completed();
        state.summary = job_->summary();
        completed_ = true;
        status_->setText(tr("Completed: %1 tests in %2.").arg(done).arg(state.dir));
        progress_->setValue(progress_->maximum());
    }
    completed_tests_ = done;
    emit completeChanged();
    emit runEnded(completed_);
}

}  // namespace finlab::ui
