#pragma once
#include <QMainWindow>
#include <memory>

class QApplication;

namespace finlab {
class Rig;
}

namespace finlab::ui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(std::unique_ptr<Rig> rig, QWidget* parent = nullptr);
    ~MainWindow() override;

private:
    std::unique_ptr<Rig> rig_;
};

// Builds the window on the simulated rig and runs the event loop.
int runMainWindow(QApplication& app);

}  // namespace finlab::ui
