#pragma once
// The tail's command theta = b + a sin(2 pi f t): a, b, f with spin boxes and sliders inside the
// rig's limits. The largest a the rig allows for the current b and f is shown; a command
// outside the limits is refused with RigLimits' message, never clamped. Start/stop flapping;
// the tow speed when a UR5 is configured.
#include <QWidget>

#include "signal/waveform.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class TailPanel : public QWidget {
    Q_OBJECT
public:
    explicit TailPanel(RigSession* session, QWidget* parent = nullptr);

    TailWaveform waveform() const;
    void setWaveform(const TailWaveform& w);
    // Tow speed in m/s; only meaningful when visible (a UR5 is configured).
    double towSpeed() const;
    bool towVisible() const;

    // Sends the waveform (Start / Apply). Returns false with the limit's message shown.
    bool start();
    void stop();

signals:
    void message(const QString& text);

protected:
    void changeEvent(QEvent* e) override;

private:
    struct Field {
        QLabel* label;
        QDoubleSpinBox* spin;
        QSlider* slider;
    };
    Field makeField(const char* name, double step, int decimals);
    void retranslate();
    void updateLimits();
    void updateState();

    RigSession* session_;
    Field a_, b_, f_;
    QLabel* limit_;
    QLabel* refusal_;
    QPushButton* start_;
    QPushButton* stop_;
    QLabel* tow_label_;
    QDoubleSpinBox* tow_;
};

}  // namespace finlab::ui
