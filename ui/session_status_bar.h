#pragma once
// The status bar: rig, connection state, sample rate, dropped frames and CRC errors (and sensor
// losses, with the time away), recording state, elapsed time; updated by the window's refresh
// timer.
#include <QStatusBar>

#include "rig/rig.h"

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
    // The stream's field: "frames lost 3 · CRC errors 0 · stalls 1[ · sensor lost 2× for 3.5 s]".
    static QString streamText(const StreamHealth& h);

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
