#include "tow_controls.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include "session/rig_session.h"

namespace finlab::ui {

TowControls::TowControls(RigSession* session, QWidget* parent) : QWidget(parent), session_(session)
{
    setObjectName("towControls");
    speed_label_ = new QLabel(this);
    speed_ = new QDoubleSpinBox(this);
    speed_->setObjectName("towSpeed");
    speed_->setRange(0.0, 1.0);  // what the rig takes is checked against its limits when towing
    speed_->setSingleStep(0.01);
    speed_->setDecimals(3);
    speed_->setValue(0.05);
    speed_->setSuffix(QStringLiteral(" m/s"));
    seconds_ = new QDoubleSpinBox(this);
    seconds_->setObjectName("towSeconds");
    seconds_->setRange(0.1, 600.0);
    seconds_->setDecimals(1);
    seconds_->setValue(5.0);
    seconds_->setSuffix(QStringLiteral(" s"));
    travel_ = new QLabel(this);
    travel_->setObjectName("towTravel");
    travel_->setWordWrap(true);
    button_ = new QPushButton(this);
    button_->setObjectName("towButton");

    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(speed_label_, 0, 0);
    grid->addWidget(speed_, 0, 1);
    grid->addWidget(seconds_, 0, 2);
    grid->addWidget(button_, 0, 3);
    grid->addWidget(travel_, 1, 0, 1, 4);
    grid->setColumnStretch(3, 1);

    connect(speed_, &QDoubleSpinBox::valueChanged, this, &TowControls::updateState);
    connect(seconds_, &QDoubleSpinBox::valueChanged, this, &TowControls::updateState);
    connect(button_, &QPushButton::clicked, this, &TowControls::toggle);
    connect(session_, &RigSession::connectionChanged, this, &TowControls::updateState);
    connect(session_, &RigSession::towingChanged, this, &TowControls::updateState);
    connect(session_, &RigSession::outageChanged, this, &TowControls::updateState);
    retranslate();
}

double TowControls::speed() const { return speed_->value(); }
double TowControls::seconds() const { return seconds_->value(); }

void TowControls::setTow(double speed_m_s, double seconds)
{
    speed_->setValue(speed_m_s);
    seconds_->setValue(seconds);
}

bool TowControls::toggle()
{
    if (session_->isTowing()) {
        session_->stopTow();
        emit message(tr("Tow stopped"));
        return true;
    }
    QString error;
    if (!session_->tow({{speed(), 0.0, 0.0}, seconds()}, &error)) {
        travel_->setText(error);
        travel_->setStyleSheet("color: #b00020");
        emit message(tr("Tow refused: %1").arg(error));
        return false;
    }
    emit message(tr("Towing at %1 m/s for %2 s").arg(speed()).arg(seconds()));
    return true;
}

void TowControls::updateState()
{
    setVisible(session_->canTow());
    const bool towing = session_->isTowing();
    button_->setText(towing ? tr("Stop tow") : tr("Tow"));
    speed_->setEnabled(!towing);
    seconds_->setEnabled(!towing);
    const TowLimits limits = session_->limits().tow;
    const QString why = limits.check({{speed(), 0.0, 0.0}, seconds()});
    travel_->setStyleSheet(why.isEmpty() ? QString() : QStringLiteral("color: #b00020"));
    travel_->setText(why.isEmpty() ? tr("Travels %1 m of the tank's %2 m").arg(speed() * seconds(), 0, 'f', 3).arg(limits.max_travel_m)
                                   : why);
}

void TowControls::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(e);
}

void TowControls::retranslate()
{
    speed_label_->setText(tr("Tow"));
    speed_->setToolTip(tr("Speed along the fish's heading at which the rig is towed through the tank (a simulated current)"));
    seconds_->setToolTip(tr("How long the tow lasts; it stops by itself then"));
    button_->setToolTip(tr("Tow the rig at this speed for this time, or stop the tow"));
    travel_->setToolTip(tr("How far the tow takes the fish, against the tank's length"));
    updateState();
}

}  // namespace finlab::ui
