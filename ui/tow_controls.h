#pragma once
// Tows the rig through the tank at a constant speed for a time, to simulate a current: speed,
// time, the travel against the tank's length, and Tow / Stop tow. Shown only for a rig that
// can tow (the simulator, or the hardware rig with a UR5); a tow outside the limits is refused
// with the reason, never shortened.
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class TowControls : public QWidget {
    Q_OBJECT
public:
    explicit TowControls(RigSession* session, QWidget* parent = nullptr);

    double speed() const;
    double seconds() const;
    void setTow(double speed_m_s, double seconds);
    // Starts the tow (or, while towing, stops it). False with the reason shown when refused.
    bool toggle();

signals:
    void message(const QString& text);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void updateState();

    RigSession* session_;
    QLabel* speed_label_;
    QDoubleSpinBox* speed_;
    QDoubleSpinBox* seconds_;
    QLabel* travel_;
    QPushButton* button_;
};

}  // namespace finlab::ui
