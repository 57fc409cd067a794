#pragma once
// Choosing and connecting the rig: the simulated tank (fin preset, seed, speed x1/x5/x20) or the
// hardware (FT300 port, servo port, UR5 host; serial ports re-listed every two seconds, so a
// device plugged in shows up). Tare, the sensor's identity and the stream's health.
#include <QWidget>

#include "rig/rig_spec.h"
#include "rig/sim/sim_rig.h"

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTimer;

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class RigPanel : public QWidget {
    Q_OBJECT
public:
    explicit RigPanel(RigSession* session, QWidget* parent = nullptr);

    RigSpec spec() const;
    SimRigConfig simConfig() const;
    // Restores the choices (as saved in the settings).
    void setChoices(const RigSpec& spec, const QString& fin, quint64 seed, double speed);
    double simSpeed() const;

    // Connects or disconnects, as the button does. Returns false with the reason shown.
    bool connectRig();
    void refreshPorts();
    void updateHealth();

signals:
    void message(const QString& text);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void updateState();

    RigSession* session_;
    QLabel* kind_label_;
    QComboBox* kind_;
    QGroupBox* sim_box_;
    QLabel* fin_label_;
    QComboBox* fin_;
    QLabel* seed_label_;
    QSpinBox* seed_;
    QLabel* speed_label_;
    QComboBox* speed_;
    QGroupBox* hw_box_;
    QLabel* ft300_label_;
    QComboBox* ft300_;
    QLabel* servo_label_;
    QComboBox* servo_;
    QLabel* ur5_label_;
    QLineEdit* ur5_;
    QPushButton* connect_;
    QPushButton* tare_;
    QLabel* identity_;
    QLabel* health_;
    QTimer* port_timer_;
    QStringList ports_;
};

}  // namespace finlab::ui
