#include "tuning/rig_run_box.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "session/rig_session.h"

namespace finlab::ui {

RigRunBox::RigRunBox(RigSession* session, RigRunControllerSource controller, QWidget* parent)
    : QGroupBox(parent), session_(session), controller_(std::move(controller))
{
    setObjectName("rigRunBox");
    reference_label_ = new QLabel(this);
    duration_label_ = new QLabel(this);
    b_label_ = new QLabel(this);
    f_label_ = new QLabel(this);
    reference_ = new QLineEdit(QStringLiteral("half-sine:min=0.2,max=0.45,period=10"), this);
    reference_->setObjectName("runReference");
    duration_ = new QDoubleSpinBox(this);
    duration_->setObjectName("runDuration");
    duration_->setRange(1.0, 3600.0);
    duration_->setValue(30.0);
    duration_->setSuffix(QStringLiteral(" s"));
    b_ = new QDoubleSpinBox(this);
    b_->setObjectName("runOffset");
    b_->setRange(-20.0, 20.0);
    b_->setSuffix(QStringLiteral(" °"));
    f_ = new QDoubleSpinBox(this);
    f_->setObjectName("runFrequency");
    f_->setRange(0.1, 5.0);
    f_->setSingleStep(0.1);
    f_->setValue(1.4);
    f_->setSuffix(QStringLiteral(" Hz"));
    run_ = new QPushButton(this);
    run_->setObjectName("runOnRig");
    stop_ = new QPushButton(this);
    stop_->setObjectName("stopRun");
    stop_->setEnabled(false);
    status_ = new QLabel(this);
    status_->setObjectName("runStatus");
    status_->setWordWrap(true);
    auto* form = new QFormLayout(this);
    form->addRow(reference_label_, reference_);
    form->addRow(duration_label_, duration_);
    form->addRow(b_label_, b_);
    form->addRow(f_label_, f_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(stop_);
    form->addRow(buttons);
    form->addRow(status_);

    connect(run_, &QPushButton::clicked, this, [this] {
        QString e;
        if (!runOnRig(reference_->text(), duration_->value(), b_->value(), f_->value(), &e))
            status_->setText(e);
    });
    connect(stop_, &QPushButton::clicked, this, [this] { session_->abortExperiment(); });
    connect(session_, &RigSession::experimentFinished, this, &RigRunBox::takeResult);
    retranslate();
}

bool RigRunBox::runOnRig(const QString& reference, double duration_s, double b_deg, double f_hz, QString* error)
{
    if (pending_) {
        *error = tr("A run is already going");
        return false;
    }
    if (!session_->isConnected()) {
        *error = tr("Connect a rig first (Rig > Connect)");
        return false;
    }
    TrackingConfig c;
    if (!ForceReference::parse(reference, &c.reference, error))
        return false;
    c.duration_s = duration_s;
    c.b_deg = b_deg;
    c.f_hz = f_hz;
    c.limits = session_->limits();
    const QString limit = c.limits.check({0.0, b_deg, f_hz});
    if (!limit.isEmpty()) {
        *error = limit;
        return false;
    }
    RigRunController controller;
    if (!controller_(c.limits, &controller, error))
        return false;
    c.pid.gains = controller.gains;
    c.pid.Tf_s = controller.Tf_s;
    c.feedforward = controller.feedforward;
    c.smith = controller.smith;
    const QString reach = referenceOutOfReach(c, c.feedforward.get(), controller.plant ? &*controller.plant : nullptr);
    if (!reach.isEmpty()) {
        *error = tr("The %1").arg(reach);
        return false;
    }
    auto result = std::make_shared<TrackingJobResult>();
    ExperimentJob job = [c, result](AcquisitionLoop& loop, const std::atomic<bool>& stop, QString* e) {
        const bool ok = runTracking(loop.rig(), loop, c, 0.0, nullptr, [&stop] { return stop.load(); }, result.get());
        if (!ok)
            *e = result->interrupted ? QStringLiteral("stopped") : result->error;
        return ok;
    };
    if (!session_->startExperiment(std::move(job), error))
        return false;
    pending_ = result;
    reference_->setText(c.reference.spec());  // the form shows what runs, however it was started
    duration_->setValue(duration_s);
    b_->setValue(b_deg);
    f_->setValue(f_hz);
    pending_record_ = TrackingRunRecord{};
    pending_record_.name = controller.name;
    pending_record_.info = TrackingRunInfo{session_->rigMetadata(), controller.controller, controller.gains_source, 0.0};
    pending_record_.config = c;
    run_->setEnabled(false);
    stop_->setEnabled(true);
    status_->setText(tr("Running %1 on %2 for %3 s…").arg(controller.name, c.reference.spec()).arg(duration_s));
    return true;
}

void RigRunBox::takeResult(bool ok, const QString& message)
{
    if (!pending_)
        return;  // another panel's experiment
    pending_record_.result = *pending_;
    pending_.reset();
    run_->setEnabled(true);
    stop_->setEnabled(false);
    const TrackingMetrics& m = pending_record_.result.metrics;
    if (!pending_record_.result.rows.empty())
        emit runRecorded(pending_record_);
    const QString text = ok ? tr("%1: RMSE %2 N, max |error| after the first cycle %3 N")
                                  .arg(pending_record_.name, QString::number(m.rmse_N, 'f', 4),
                                       QString::number(m.max_abs_error_N, 'f', 4))
                            : tr("%1 ended early: %2; the tail is centred").arg(pending_record_.name, message);
    status_->setText(text);
    emit runFinished(ok, text);
}

void RigRunBox::changeEvent(QEvent* e)
{
    QGroupBox::changeEvent(e);
    if (e->type() == QEvent::LanguageChange)
        retranslate();
}

void RigRunBox::retranslate()
{
    setTitle(tr("Run on the rig"));
    reference_label_->setText(tr("Reference"));
    reference_->setToolTip(tr("half-sine:min=N,max=N,period=S | step:to=N[,from=N,at=S] | ramp:from=N,to=N,duration=S[,at=S] | csv:FILE"));
    duration_label_->setText(tr("Duration"));
    b_label_->setText(tr("Offset b"));
    f_label_->setText(tr("Frequency f"));
    run_->setText(tr("Run on rig"));
    stop_->setText(tr("Stop"));
    duration_->setToolTip(tr("Tracking time on the rig"));
    b_->setToolTip(tr("Tail offset held during the run"));
    f_->setToolTip(tr("Flapping frequency held during the run"));
    run_->setToolTip(tr("Track the reference on the connected rig with the controller shown, as finlab track"));
    stop_->setToolTip(tr("Abort the run; the tail is centred"));
}

}  // namespace finlab::ui
