#pragma once
// File > Sessions…: a window beside the main one with the sessions browser and the fin
// comparison as tabs. The folders the operator adds are kept in the settings
// (sessions/folders); the Recording panel's folder is always searched.
#include <QDialog>

class QSettings;
class QStatusBar;
class QTabWidget;

namespace finlab::ui {

class FinComparisonView;
class SessionsBrowser;

class SessionsWindow : public QDialog {
    Q_OBJECT
public:
    // `settings` outlives the window.
    explicit SessionsWindow(QSettings* settings, QWidget* parent = nullptr);

    SessionsBrowser* browser() const { return browser_; }
    FinComparisonView* finComparison() const { return fins_; }
    QStatusBar* statusBar() const { return status_; }
    // Lists the sessions of `recording_folder` and of the added folders, and shows the window.
    void showFor(const QString& recording_folder);
    // Compares the given sweep sessions and shows the fin table.
    bool compareFins(const QStringList& dirs);

protected:
    void changeEvent(QEvent* e) override;

private:
    void retranslate();

    QSettings* settings_;
    QTabWidget* tabs_;
    SessionsBrowser* browser_;
    FinComparisonView* fins_;
    QStatusBar* status_;
};

}  // namespace finlab::ui
