#include "rig_panel.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QJsonValue>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "rig/sim/fin_preset.h"
#include "session/rig_session.h"
#include "session/system_info.h"

namespace finlab::ui {

RigPanel::RigPanel(RigSession* session, QWidget* parent) : QWidget(parent), session_(session)
{
    setObjectName("rigPanel");
    kind_label_ = new QLabel(this);
    kind_ = new QComboBox(this);
    kind_->setObjectName("rigKind");
    kind_->addItem(QString(), "sim");
    kind_->addItem(QString(), "hardware");

    sim_box_ = new QGroupBox(this);
    fin_label_ = new QLabel(sim_box_);
    fin_ = new QComboBox(sim_box_);
    fin_->setObjectName("finPreset");
    for (const FinPreset& p : finPresets())
        fin_->addItem(p.label, p.name);
    fin_->setCurrentIndex(fin_->findData(defaultFinPreset().name));
    // The fin's long names show whole in the open list; closed, the box keeps the dock narrow.
    fin_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    fin_->setMinimumContentsLength(16);
    seed_label_ = new QLabel(sim_box_);
    seed_ = new QSpinBox(sim_box_);
    seed_->setObjectName("simSeed");
    seed_->setRange(0, 1000000000);
    seed_->setValue(1);
    speed_label_ = new QLabel(sim_box_);
    speed_ = new QComboBox(sim_box_);
    speed_->setObjectName("simSpeed");
    for (int s : {1, 5, 20})
        speed_->addItem(QStringLiteral("×%1").arg(s), double(s));
    auto* sim_form = new QFormLayout(sim_box_);
    sim_form->addRow(fin_label_, fin_);
    sim_form->addRow(seed_label_, seed_);
    sim_form->addRow(speed_label_, speed_);

    hw_box_ = new QGroupBox(this);
    ft300_label_ = new QLabel(hw_box_);
    ft300_ = new QComboBox(hw_box_);
    ft300_->setObjectName("ft300Port");
    ft300_->setEditable(true);
    servo_label_ = new QLabel(hw_box_);
    servo_ = new QComboBox(hw_box_);
    servo_->setObjectName("servoPort");
    servo_->setEditable(true);
    ur5_label_ = new QLabel(hw_box_);
    ur5_ = new QLineEdit(hw_box_);
    ur5_->setObjectName("ur5Host");
    auto* hw_form = new QFormLayout(hw_box_);
    hw_form->addRow(ft300_label_, ft300_);
    hw_form->addRow(servo_label_, servo_);
    hw_form->addRow(ur5_label_, ur5_);

    connect_ = new QPushButton(this);
    connect_->setObjectName("connectButton");
    tare_ = new QPushButton(this);
    tare_->setObjectName("tareButton");
    identity_ = new QLabel(this);
    identity_->setObjectName("identityLabel");
    identity_->setWordWrap(true);
    identity_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    health_ = new QLabel(this);
    health_->setObjectName("healthLabel");
    health_->setWordWrap(true);

    auto* kind_row = new QHBoxLayout;
    kind_row->addWidget(kind_label_);
    kind_row->addWidget(kind_, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connect_);
    buttons->addWidget(tare_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(kind_row);
    layout->addWidget(sim_box_);
    layout->addWidget(hw_box_);
    layout->addLayout(buttons);
    layout->addWidget(identity_);
    layout->addWidget(health_);
    layout->addStretch();

    port_timer_ = new QTimer(this);
    port_timer_->setInterval(2000);
    connect(port_timer_, &QTimer::timeout, this, &RigPanel::refreshPorts);
    port_timer_->start();
    refreshPorts();

    connect(kind_, &QComboBox::currentIndexChanged, this, &RigPanel::updateState);
    connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
        if (session_->isConnected() && session_->spec().simulated)
            session_->setSimSpeed(simSpeed());
    });
    connect(connect_, &QPushButton::clicked, this, [this] {
        if (session_->isConnected())
            session_->disconnectRig();
        else
            connectRig();
    });
    connect(tare_, &QPushButton::clicked, this, [this] {
        session_->tare(2.0);
        emit message(tr("Taring: the tail is held still for 2 s"));
    });
    connect(session_, &RigSession::connectionChanged, this, &RigPanel::updateState);
    connect(session_, &RigSession::tareFinished, this, [this](bool ok, const QString& why) {
        emit message(ok ? tr("Tare done") : tr("Tare failed: %1").arg(why));
        updateState();
    });
    retranslate();
}

RigSpec RigPanel::spec() const
{
    RigSpec s;
    s.simulated = kind_->currentData().toString() == QLatin1String("sim");
    if (!s.simulated) {
        s.ft300_port = ft300_->currentText().trimmed();
        s.servo_port = servo_->currentData().toString() == QLatin1String("none") ? QString() : servo_->currentText().trimmed();
        s.ur5_host = ur5_->text().trimmed();
    }
    return s;
}

SimRigConfig RigPanel::simConfig() const
{
    SimRigConfig c;
    if (const FinPreset* p = findFinPreset(fin_->currentData().toString()))
        c.fin = *p;
    c.seed = static_cast<quint64>(seed_->value());
    c.speed = simSpeed();
    return c;
}

double RigPanel::simSpeed() const { return speed_->currentData().toDouble(); }

void RigPanel::setChoices(const RigSpec& spec, const QString& fin, quint64 seed, double speed)
{
    kind_->setCurrentIndex(spec.simulated ? 0 : 1);
    if (!spec.simulated) {
        ft300_->setCurrentText(spec.ft300_port);
        if (!spec.servo_port.isEmpty())
            servo_->setCurrentText(spec.servo_port);
        ur5_->setText(spec.ur5_host);
    }
    if (const int i = fin_->findData(fin); i >= 0)
        fin_->setCurrentIndex(i);
    seed_->setValue(static_cast<int>(seed));
    if (const int i = speed_->findData(speed); i >= 0)
        speed_->setCurrentIndex(i);
}

bool RigPanel::connectRig()
{
    const RigSpec s = spec();
    if (!s.simulated && s.ft300_port.isEmpty()) {
        emit message(tr("Choose the FT300's serial port first"));
        return false;
    }
    QString error;
    if (!session_->connectRig(s, simConfig(), &error)) {
        emit message(tr("Cannot connect: %1").arg(error));
        return false;
    }
    emit message(tr("Connected: %1").arg(session_->rigDescription()));
    return true;
}

void RigPanel::refreshPorts()
{
    const QStringList ports = availableSerialPorts();
    if (ports == ports_ && ft300_->count() > 0)
        return;
    ports_ = ports;
    const QString ft = ft300_->currentText(), sv = servo_->currentText();
    ft300_->clear();
    ft300_->addItems(ports);
    ft300_->setCurrentText(ft);
    servo_->clear();
    servo_->addItem(tr("(none)"), "none");
    servo_->addItems(ports);
    if (!sv.isEmpty())
        servo_->setCurrentText(sv);
}

void RigPanel::updateHealth()
{
    if (!session_->isConnected()) {
        health_->setText(tr("Not connected"));
        return;
    }
    const StreamHealth h = session_->health();
    QString text = tr("Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps, %6 stalls")
                       .arg(h.frames)
                       .arg(session_->measuredRateHz(), 0, 'f', 0)
                       .arg(h.crc_errors)
                       .arg(h.resyncs)
                       .arg(h.gaps)
                       .arg(h.stalls);
    if (!h.warning.isEmpty())
        text += QStringLiteral("\n") + h.warning;
    health_->setText(text);
}

void RigPanel::updateState()
{
    const bool connected = session_->isConnected();
    const bool sim = kind_->currentData().toString() == QLatin1String("sim");
    sim_box_->setVisible(sim);
    hw_box_->setVisible(!sim);
    kind_->setEnabled(!connected);
    fin_->setEnabled(!connected);
    seed_->setEnabled(!connected);
    hw_box_->setEnabled(!connected);
    tare_->setEnabled(connected);
    connect_->setText(connected ? tr("Disconnect") : tr("Connect"));
    // One readable line; everything the rig reports (what each recording's header holds) in the
    // tooltip, one field a line.
    QStringList identity;
    const QJsonObject meta = session_->rigMetadata();
    for (auto it = meta.begin(); it != meta.end(); ++it)
        identity << QStringLiteral("%1: %2").arg(it.key(), it.value().isDouble() ? QString::number(it.value().toDouble())
                                                                                   : it.value().toVariant().toString());
    identity_->setText(connected ? session_->rigDescription() : QString());
    identity_->setToolTip(tr("What the rig reports about itself; written into every recording") + (connected ? "\n" + identity.join('\n') : QString()));
    updateHealth();
}

void RigPanel::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(e);
}

void RigPanel::retranslate()
{
    kind_label_->setText(tr("Rig:"));
    kind_->setItemText(0, tr("Simulated tank"));
    kind_->setItemText(1, tr("Hardware (FT300, servo, UR5)"));
    kind_->setToolTip(tr("The simulated tank rig, or the hardware on serial ports and the network"));
    sim_box_->setTitle(tr("Simulator"));
    fin_label_->setText(tr("Fin:"));
    fin_->setToolTip(tr("The fin design the simulated tank reproduces (the paper's fin table)"));
    seed_label_->setText(tr("Seed:"));
    seed_->setToolTip(tr("Seed of the simulated sensor noise: the same seed gives the same run"));
    speed_label_->setText(tr("Speed:"));
    speed_->setToolTip(tr("How much faster than real time the simulated rig runs"));
    hw_box_->setTitle(tr("Hardware"));
    ft300_label_->setText(tr("FT300 port:"));
    ft300_->setToolTip(tr("Serial port of the Robotiq FT300 force-torque sensor"));
    servo_label_->setText(tr("Servo port:"));
    servo_->setToolTip(tr("Serial port of the Arduino driving the tail servo (none: sensor only)"));
    if (servo_->count() > 0)
        servo_->setItemText(0, tr("(none)"));
    ur5_label_->setText(tr("UR5 host:"));
    ur5_->setPlaceholderText(tr("none"));
    ur5_->setToolTip(tr("Host name or address of the UR5 arm that tows the rig (empty: no tow)"));
    connect_->setToolTip(tr("Open the rig and start acquiring, or centre the tail and close it"));
    tare_->setText(tr("Tare"));
    tare_->setToolTip(tr("Hold the tail still for 2 s and take the mean as the sensor's zero"));
    health_->setToolTip(tr("Frames received, rate, frames rejected by their CRC, bytes skipped to find a frame, 10 ms slots with no frame, and pauses the stream recovered from"));
    updateState();
}

}  // namespace finlab::ui
