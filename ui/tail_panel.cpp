#include "tail_panel.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "session/rig_session.h"
#include "tow_controls.h"

namespace finlab::ui {

namespace {
constexpr int kSliderScale = 100;  // sliders move in hundredths of the spin box unit
}

TailPanel::Field TailPanel::makeField(const char* name, double step, int decimals)
{
    Field f{new QLabel(this), new QDoubleSpinBox(this), new QSlider(Qt::Horizontal, this)};
    f.spin->setObjectName(QStringLiteral("%1Spin").arg(name));
    f.slider->setObjectName(QStringLiteral("%1Slider").arg(name));
    f.spin->setSingleStep(step);
    f.spin->setDecimals(decimals);
    f.spin->setKeyboardTracking(false);
    connect(f.spin, &QDoubleSpinBox::valueChanged, this, [this, f](double v) {
        const QSignalBlocker block(f.slider);
        f.slider->setValue(static_cast<int>(std::lround(v * kSliderScale)));
        updateLimits();
    });
    connect(f.slider, &QSlider::valueChanged, this, [f](int v) { f.spin->setValue(double(v) / kSliderScale); });
    return f;
}

TailPanel::TailPanel(RigSession* session, QWidget* parent) : QWidget(parent), session_(session)
{
    setObjectName("tailPanel");
    a_ = makeField("a", 1.0, 1);
    b_ = makeField("b", 1.0, 1);
    f_ = makeField("f", 0.1, 2);
    limit_ = new QLabel(this);
    limit_->setObjectName("limitLabel");
    limit_->setWordWrap(true);
    refusal_ = new QLabel(this);
    refusal_->setObjectName("refusalLabel");
    refusal_->setWordWrap(true);
    refusal_->setStyleSheet("color: #b00020");
    start_ = new QPushButton(this);
    start_->setObjectName("startFlappingButton");
    stop_ = new QPushButton(this);
    stop_->setObjectName("stopFlappingButton");
    tow_ = new TowControls(session_, this);
    connect(tow_, &TowControls::message, this, &TailPanel::message);

    auto* grid = new QGridLayout;
    int row = 0;
    for (const Field* f : {&a_, &b_, &f_}) {
        grid->addWidget(f->label, row, 0);
        grid->addWidget(f->spin, row, 1);
        grid->addWidget(f->slider, row, 2);
        ++row;
    }
    grid->setColumnStretch(2, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(start_);
    buttons->addWidget(stop_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(grid);
    layout->addWidget(limit_);
    layout->addWidget(refusal_);
    layout->addLayout(buttons);
    layout->addWidget(tow_);
    layout->addStretch();

    connect(start_, &QPushButton::clicked, this, &TailPanel::start);
    connect(stop_, &QPushButton::clicked, this, &TailPanel::stop);
    connect(session_, &RigSession::connectionChanged, this, [this] {
        updateLimits();
        updateState();
    });
    connect(session_, &RigSession::flappingChanged, this, &TailPanel::updateState);
    updateLimits();
    setWaveform({60.0, 0.0, 1.4});
    retranslate();
}

TailWaveform TailPanel::waveform() const { return {a_.spin->value(), b_.spin->value(), f_.spin->value()}; }

void TailPanel::setWaveform(const TailWaveform& w)
{
    a_.spin->setValue(w.a_deg);
    b_.spin->setValue(w.b_deg);
    f_.spin->setValue(w.f_hz);
    updateLimits();
}

void TailPanel::updateLimits()
{
    const RigLimits l = session_->limits();
    // The spin boxes span what the rig could ever accept; combinations are checked below.
    const std::pair<Field*, std::pair<double, double>> ranges[] = {
        {&a_, {0.0, l.amplitude_sum_max_deg}}, {&b_, {-l.b_max_deg, l.b_max_deg}}, {&f_, {0.0, l.f_max_hz}}};
    for (const auto& [f, r] : ranges) {
        const QSignalBlocker block_spin(f->spin);
        const QSignalBlocker block_slider(f->slider);
        f->spin->setRange(r.first, r.second);
        f->slider->setRange(static_cast<int>(std::lround(r.first * kSliderScale)),
                            static_cast<int>(std::lround(r.second * kSliderScale)));
        f->slider->setValue(static_cast<int>(std::lround(f->spin->value() * kSliderScale)));
    }
    const TailWaveform w = waveform();
    limit_->setText(tr("Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)")
                        .arg(w.b_deg, 0, 'f', 1)
                        .arg(w.f_hz, 0, 'f', 2)
                        .arg(l.maxAmplitude(w.b_deg, w.f_hz), 0, 'f', 1)
                        .arg(l.amplitude_sum_max_deg, 0, 'g', 4)
                        .arg(l.speed_limit_deg_hz, 0, 'g', 4));
    refusal_->setText(l.check(w));
    refusal_->setVisible(!refusal_->text().isEmpty());
}

bool TailPanel::start()
{
    QString error;
    if (!session_->setWaveform(waveform(), &error)) {
        refusal_->setText(error);
        refusal_->setVisible(true);
        emit message(tr("Refused: %1").arg(error));
        return false;
    }
    emit message(tr("Flapping: a = %1°, b = %2°, f = %3 Hz").arg(waveform().a_deg).arg(waveform().b_deg).arg(waveform().f_hz));
    return true;
}

void TailPanel::stop()
{
    session_->stop();
    emit message(tr("Tail centred"));
}

void TailPanel::updateState()
{
    const bool connected = session_->isConnected();
    const bool drives_tail = connected && session_->spec().drivesTail();
    start_->setEnabled(drives_tail);
    stop_->setEnabled(connected);
    start_->setText(session_->isFlapping() ? tr("Apply") : tr("Start flapping"));
}

void TailPanel::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(e);
}

void TailPanel::retranslate()
{
    a_.label->setText(tr("a (deg)"));
    b_.label->setText(tr("b (deg)"));
    f_.label->setText(tr("f (Hz)"));
    a_.spin->setToolTip(tr("Amplitude of the tail's oscillation"));
    a_.slider->setToolTip(a_.spin->toolTip());
    b_.spin->setToolTip(tr("Offset of the oscillation: steers the robot left or right"));
    b_.slider->setToolTip(b_.spin->toolTip());
    f_.spin->setToolTip(tr("Flapping frequency"));
    f_.slider->setToolTip(f_.spin->toolTip());
    limit_->setToolTip(tr("The rig's limits for the current offset and frequency"));
    refusal_->setToolTip(tr("Why the rig would refuse this command"));
    stop_->setText(tr("Stop flapping"));
    stop_->setToolTip(tr("Stop flapping and centre the tail"));
    start_->setToolTip(tr("Send a, b, f to the tail (phase-continuous when already flapping)"));
    updateLimits();
    updateState();
}

}  // namespace finlab::ui
