#pragma once
// The status bar: rig, connection state, sample rate, dropped frames and CRC errors, recording
// state, elapsed time; updated by the window's refresh timer.
#include <QStatusBar>

class QLabel;

namespace finlab {
class RigSession;
}

namespace finlab::ui {

class SessionStatusBar : public QStatusBar {
    Q_OBJECT
public:
    explicit SessionStatusBar(const RigSession* session, QWidget* parent = nullptr);
    void update();
    QString summary() const;  // all fields, for tests and logs

protected:
    void changeEvent(QEvent* e) override;

private:
    const RigSession* session_;
    QLabel* rig_;
    QLabel* connection_;
    QLabel* rate_;
    QLabel* errors_;
    QLabel* recording_;
    QLabel* elapsed_;
};

}  // namespace finlab::ui
