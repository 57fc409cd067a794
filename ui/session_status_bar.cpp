#include "session_status_bar.h"

#include <QEvent>
#include <QLabel>

#include "session/rig_session.h"

namespace finlab::ui {

SessionStatusBar::SessionStatusBar(const RigSession* session, QWidget* parent) : QStatusBar(parent), session_(session)
{
    setObjectName("statusBar");
    setStyleSheet("QStatusBar QLabel { padding: 0 6px; border-left: 1px solid #b0b0b0; }");
    for (QLabel** l : {&rig_, &connection_, &rate_, &errors_, &recording_, &elapsed_}) {
        *l = new QLabel(this);
        addPermanentWidget(*l);
    }
    rig_->setObjectName("statusRig");
    connection_->setObjectName("statusConnection");
    rate_->setObjectName("statusRate");
    errors_->setObjectName("statusErrors");
    recording_->setObjectName("statusRecording");
    elapsed_->setObjectName("statusElapsed");
    update();
}

void SessionStatusBar::update()
{
    const RigSession& s = *session_;
    const bool on = s.isConnected();
    rig_->setText(on ? (s.spec().simulated ? tr("Simulated rig") : tr("Hardware rig: %1").arg(s.spec().toString()))
                     : (s.replayPath().isEmpty() ? tr("No rig") : tr("Replay")));
    connection_->setText(on ? tr("connected") : tr("disconnected"));
    const StreamHealth h = s.health();
    rate_->setText(tr("%1 samples/s").arg(on ? s.measuredRateHz() : 0.0, 0, 'f', 0));
    errors_->setText(streamText(h));
    recording_->setText(s.isRecording() ? tr("● recording (%1 samples)").arg(s.recordedRows()) : tr("not recording"));
    recording_->setStyleSheet(s.isRecording() ? "color: #b00020; font-weight: bold" : QString());
    const int secs = static_cast<int>(s.elapsedSeconds());
    elapsed_->setText(tr("elapsed %1:%2:%3").arg(secs / 3600).arg(secs / 60 % 60, 2, 10, QLatin1Char('0')).arg(secs % 60, 2, 10, QLatin1Char('0')));
    rig_->setToolTip(tr("The rig in use"));
    connection_->setToolTip(tr("Whether the rig is open and streaming"));
    rate_->setToolTip(tr("Samples received per second (real time)"));
    errors_->setToolTip(tr("Frames lost (10 ms slots with no frame), frames rejected by their CRC, pauses the stream "
                           "recovered from, and the times the sensor was lost and how long it was away in all"));
    recording_->setToolTip(tr("Recording state"));
    elapsed_->setToolTip(tr("Time since the recording started, or since connecting"));
}

QString SessionStatusBar::streamText(const StreamHealth& h)
{
    QString text = tr("frames lost %1 · CRC errors %2 · stalls %3").arg(h.gaps).arg(h.crc_errors).arg(h.stalls);
    if (h.sensor_losses > 0)
        text += tr(" · sensor lost %1× for %2 s").arg(h.sensor_losses).arg(h.sensor_out_s, 0, 'f', 1);
    return text;
}

QString SessionStatusBar::summary() const
{
    return QStringList{rig_->text(), connection_->text(), rate_->text(), errors_->text(), recording_->text(), elapsed_->text()}.join(" | ");
}

void SessionStatusBar::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        update();
    QStatusBar::changeEvent(e);
}

}  // namespace finlab::ui
