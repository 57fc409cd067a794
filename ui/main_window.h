#pragma once
// The operators' main window: wires the panels (each in its own dock and file) to one
// RigSession, which owns the rig and its acquisition thread. The window itself keeps only the
// menus, shortcuts, the always-visible Stop, the ~30 Hz plot refresh and the settings.
#include <QMainWindow>

#include "session/rig_session.h"

class QApplication;
class QActionGroup;
class QDockWidget;
class QSettings;
class QTimer;
class QToolBar;
class QToolButton;

namespace finlab::ui {

class Language;
class PlotsPanel;
class PolarView;
class RecordingPanel;
class RigPanel;
class SessionsWindow;
class SessionStatusBar;
class StatsPanel;
class TailPanel;
class ExperimentsMenu;
class ModelView;
class TuningPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // `settings` and `language` outlive the window.
    MainWindow(RigFactory factory, QSettings* settings, Language* language, QWidget* parent = nullptr);
    ~MainWindow() override;

    RigSession* session() const { return session_; }
    RigPanel* rigPanel() const { return rig_panel_; }
    TailPanel* tailPanel() const { return tail_panel_; }
    RecordingPanel* recordingPanel() const { return recording_panel_; }
    PlotsPanel* plotsPanel() const { return plots_; }
    PolarView* polarView() const { return polar_; }
    StatsPanel* statsPanel() const { return stats_; }
    SessionStatusBar* sessionStatusBar() const { return status_; }
    QToolButton* stopButton() const { return stop_button_; }
    // Analysis > Models… and Analysis > Controller tuning… (windows of their own, main_window_analysis.cpp).
    ModelView* modelView() const { return model_view_; }
    TuningPanel* tuningPanel() const { return tuning_panel_; }
    // File > Sessions…: the sessions browser and the fin comparison (created with the window, so
    // that other views can connect to its browser's open…Requested signals).
    SessionsWindow* sessionsWindow() const { return sessions_window_; }
    void showSessions();
    ExperimentsMenu* experimentsMenu() const { return experiments_menu_; }

    // Stop flapping and centre the tail (the Stop button, Esc).
    void stopTail();
    bool exportActiveImage(const QString& path, QSize size, QString* error);
    bool exportActiveData(const QString& path, bool visible_only, QString* error);
    // "" follows the system; "en", "es". Saved in the settings.
    void setLanguage(const QString& choice);
    // Refreshes plots, statistics, status and panels at once (the timer spreads them out).
    void refreshNow();
    void saveSettings() const;

protected:
    void closeEvent(QCloseEvent* e) override;
    void changeEvent(QEvent* e) override;

private:
    void tick();
    void createDocks();
    void createActions();
    void retranslate();
    void updateActions();  // enabled and named as the panels' buttons are
    void loadSettings();
    // False when the operator keeps the window open: asked only if closing would lose a rig run.
    bool mayClose();
    void showMessage(const QString& text);
    void showAbout();
    void exportImageDialog();
    void exportDataDialog();
    void createAnalysisViews();
    void retranslateAnalysis();

    QSettings* settings_;
    Language* language_;
    RigSession* session_;
    PolarView* polar_;
    PlotsPanel* plots_;
    RigPanel* rig_panel_;
    TailPanel* tail_panel_;
    RecordingPanel* recording_panel_;
    StatsPanel* stats_;
    SessionStatusBar* status_;
    QDockWidget* docks_[5];
    QToolBar* toolbar_;
    QToolButton* stop_button_;
    QTimer* refresh_timer_;
    int tick_ = 0;
    QMenu* menus_[6];
    QAction* stop_;
    QAction* connect_;
    QAction* tare_;
    QAction* start_;
    QAction* record_;
    QAction* open_;
    QAction* export_image_;
    QAction* export_data_;
    QAction* pause_;
    QAction* follow_;
    QAction* quit_;
    QAction* about_;
    QAction* lang_system_;
    QAction* lang_en_;
    QAction* lang_es_;
    QActionGroup* lang_group_;
    ModelView* model_view_ = nullptr;
    TuningPanel* tuning_panel_ = nullptr;
    QMenu* analysis_menu_ = nullptr;
    QAction* models_ = nullptr;
    QAction* tuning_ = nullptr;
    QAction* sessions_;
    SessionsWindow* sessions_window_;
    ExperimentsMenu* experiments_menu_ = nullptr;
};

// Builds the window on the given rig factory with the application's settings and runs the
// event loop.
int runMainWindow(QApplication& app, RigFactory factory);

}  // namespace finlab::ui
