#pragma once
// The tail's command theta = b + a sin(2 pi f t): a, b, f with spin boxes and sliders inside the
// rig's limits. The largest a the rig allows for the current b and f is shown; a command
// outside the limits is refused with RigLimits' message, never clamped. Start/stop flapping;
// below them the tow, for a rig that can tow (TowControls).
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

class TowControls;

class TailPanel : public QWidget {
    Q_OBJECT
public:
    explicit TailPanel(RigSession* session, QWidget* parent = nullptr);

    TailWaveform waveform() const;
    void setWaveform(const TailWaveform& w);
    TowControls* towControls() const { return tow_; }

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
    TowControls* tow_;
};

}  // namespace finlab::ui
