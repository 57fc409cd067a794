#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QCommandLineParser>
#include <QTextStream>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QIcon>
#include <QPushButton>
#include <QRegularExpression>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

#include "dock_scroll_area.h"
#include "export_dialog.h"
#include "language.h"
#include "plots_panel.h"
#include "recording_panel.h"
#include "rig_panel.h"
#include "session/system_info.h"
#include "session_status_bar.h"
#include "sessions/sessions_browser.h"
#include "sessions/sessions_window.h"
#include "stats_panel.h"
#include "tail_panel.h"
#include "tuning/run_comparison.h"
#include "tuning/tuning_panel.h"
#include "wizards/experiments_menu.h"
#include "screen_fit.h"

// resources/finlab.qrc is compiled into this static library: its initialiser must be called
// explicitly, and outside any namespace.
static void initResources() { Q_INIT_RESOURCE(finlab); }

namespace finlab::ui {

MainWindow::MainWindow(RigFactory factory, QSettings* settings, Language* language, QWidget* parent)
    : QMainWindow(parent), settings_(settings), language_(language)
{
    setObjectName("mainWindow");
    initResources();
    setWindowIcon(QIcon(QStringLiteral(":/icons/finlab.svg")));
    session_ = new RigSession(std::move(factory), this);
    polar_ = new PolarView(this);
    polar_->setObjectName("polarView");
    plots_ = new PlotsPanel(&session_->history(), polar_, this);
    setCentralWidget(plots_);
    rig_panel_ = new RigPanel(session_, this);
    tail_panel_ = new TailPanel(session_, this);
    recording_panel_ = new RecordingPanel(session_, [this] {
        const TailWaveform w = tail_panel_->waveform();
        QJsonObject p{{"a_deg", w.a_deg}, {"b_deg", w.b_deg}, {"f_Hz", w.f_hz}, {"flapping", session_->isFlapping()},
                      {"rig_spec", session_->spec().toString()}};
        if (session_->isTowing()) {  // as finlab record --tow writes it
            const TowCommand& tow = session_->towCommand();
            p.insert("tow_x_m_s", tow.velocity_m_s[0]);
            p.insert("tow_y_m_s", tow.velocity_m_s[1]);
            p.insert("tow_z_m_s", tow.velocity_m_s[2]);
            p.insert("tow_duration_s", tow.duration_s);
        }
        return p;
    }, this);
    stats_ = new StatsPanel(this);
    status_ = new SessionStatusBar(session_, this);
    setStatusBar(status_);
    createDocks();
    sessions_window_ = new SessionsWindow(settings_, this);
    createActions();
    createAnalysisViews();

    connect(rig_panel_, &RigPanel::message, this, &MainWindow::showMessage);
    connect(tail_panel_, &TailPanel::message, this, &MainWindow::showMessage);
    connect(recording_panel_, &RecordingPanel::message, this, &MainWindow::showMessage);
    connect(sessions_window_->browser(), &SessionsBrowser::message, this, &MainWindow::showMessage);
    connect(sessions_window_->browser(), &SessionsBrowser::openRecordingRequested, recording_panel_, &RecordingPanel::openReplay);
    connect(plots_, &PlotsPanel::activeViewChanged, stats_, &StatsPanel::show);
    connect(plots_, &PlotsPanel::exportImageRequested, this, &MainWindow::exportImageDialog);
    connect(plots_, &PlotsPanel::exportDataRequested, this, &MainWindow::exportDataDialog);
    connect(session_, &RigSession::failed, this, [this](const QString& why) {
        showMessage(tr("Rig error, tail centred: %1").arg(why));
    });
    connect(session_, &RigSession::outageChanged, this, [this](bool lost, const QString& why) {
        showMessage(lost ? tr("Rig outage, tail stopped: %1. Waiting up to two minutes for it to return.").arg(why)
                         : tr("The rig is back; samples flow again. The tail stays centred until you start it."));
    });
    connect(session_, &RigSession::connectionChanged, this, [this] { retranslate(); });
    connect(session_, &RigSession::historyReset, plots_, [this] {
        for (PlotView* p : plots_->plots())
            p->invalidate();
        plots_->refresh();
    });

    refresh_timer_ = new QTimer(this);
    refresh_timer_->setInterval(33);  // ~30 Hz
    connect(refresh_timer_, &QTimer::timeout, this, &MainWindow::tick);
    refresh_timer_->start();

    resizeWithinScreen(this, {1600, 1000});
    loadSettings();
    retranslate();
}

MainWindow::~MainWindow()
{
    refresh_timer_->stop();
    session_->disconnectRig();
}

void MainWindow::createDocks()
{
    struct DockSpec {
        const char* name;
        QWidget* widget;
        Qt::DockWidgetArea area;
    };
    const DockSpec specs[] = {{"rigDock", rig_panel_, Qt::LeftDockWidgetArea},
                              {"tailDock", tail_panel_, Qt::LeftDockWidgetArea},
                              {"recordingDock", recording_panel_, Qt::LeftDockWidgetArea},
                              {"polarDock", polar_, Qt::RightDockWidgetArea},
                              {"statsDock", stats_, Qt::RightDockWidgetArea}};
    for (int i = 0; i < 5; ++i) {
        docks_[i] = new QDockWidget(this);
        docks_[i]->setObjectName(specs[i].name);
        if (specs[i].area == Qt::LeftDockWidgetArea) {
            // The three panels on the left are taller together than a laptop screen leaves them:
            // each scrolls rather than squeezing its controls below their size.
            docks_[i]->setWidget(new DockScrollArea(specs[i].widget, docks_[i]));
        } else {
            docks_[i]->setWidget(specs[i].widget);
        }
        addDockWidget(specs[i].area, docks_[i]);
    }
    polar_->setMinimumSize(260, 260);
    resizeDocks({docks_[0], docks_[3]}, {330, 470}, Qt::Horizontal);
}

void MainWindow::createActions()
{
    auto action = [this](const char* name, const QKeySequence& key, auto slot) {
        auto* a = new QAction(this);
        a->setObjectName(name);
        if (!key.isEmpty())
            a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        addAction(a);
        return a;
    };
    stop_ = action("stopAction", QKeySequence(Qt::Key_Escape), [this] { stopTail(); });
    stop_->setShortcutContext(Qt::ApplicationShortcut);
    connect_ = action("connectAction", QKeySequence(Qt::CTRL | Qt::Key_K), [this] {
        if (session_->isConnected())
            session_->disconnectRig();
        else
            rig_panel_->connectRig();
    });
    tare_ = action("tareAction", QKeySequence(Qt::CTRL | Qt::Key_T), [this] { session_->tare(2.0); });
    start_ = action("startAction", QKeySequence(Qt::Key_F5), [this] { tail_panel_->start(); });
    record_ = action("recordAction", QKeySequence(Qt::CTRL | Qt::Key_R), [this] {
        if (session_->isRecording())
            recording_panel_->stopRecording();
        else
            recording_panel_->startRecording();
    });
    open_ = action("openAction", QKeySequence::Open, [this] { recording_panel_->findChild<QPushButton*>("openRecordingButton")->click(); });
    export_image_ = action("exportImageAction", QKeySequence(Qt::CTRL | Qt::Key_E), [this] { exportImageDialog(); });
    export_data_ = action("exportDataAction", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), [this] { exportDataDialog(); });
    pause_ = action("pauseAction", QKeySequence(Qt::Key_Space), [this] { plots_->setPaused(!plots_->isPaused()); });
    follow_ = action("followAction", QKeySequence(Qt::Key_Home), [this] { plots_->resetViews(); });
    quit_ = action("quitAction", QKeySequence::Quit, [this] { close(); });
    about_ = action("aboutAction", QKeySequence(Qt::Key_F1), [this] { showAbout(); });
    sessions_ = action("sessionsAction", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), [this] { showSessions(); });
    lang_group_ = new QActionGroup(this);
    lang_system_ = action("languageSystem", {}, [this] { setLanguage(""); });
    lang_en_ = action("languageEnglish", {}, [this] { setLanguage("en"); });
    lang_es_ = action("languageSpanish", {}, [this] { setLanguage("es"); });
    for (QAction* a : {lang_system_, lang_en_, lang_es_}) {
        a->setCheckable(true);
        lang_group_->addAction(a);
    }

    for (QMenu*& m : menus_)
        m = menuBar()->addMenu(QString());
    menus_[0]->addActions({open_, export_image_, export_data_});
    menus_[0]->addAction(sessions_);
    menus_[0]->addSeparator();
    menus_[0]->addAction(quit_);
    menus_[1]->addActions({connect_, tare_});
    menus_[2]->addActions({start_, stop_, record_});
    menus_[3]->addActions({pause_, follow_});
    menus_[3]->addSeparator();
    for (QDockWidget* d : docks_)
        menus_[3]->addAction(d->toggleViewAction());
    menus_[4]->addActions({lang_system_, lang_en_, lang_es_});
    menus_[5]->addAction(about_);
    // Experiments (the wizards), before Help.
    experiments_menu_ = new ExperimentsMenu(session_, [this] { return recording_panel_->baseFolder(); }, this);
    // A sweep opened from the sessions browser shows on the sweep wizard's results page.
    connect(sessions_window_->browser(), &SessionsBrowser::openSweepRequested, experiments_menu_,
            &ExperimentsMenu::openSweepResults);
    menuBar()->insertMenu(menus_[5]->menuAction(), experiments_menu_);

    // Stop stays in sight: its tool bar can be neither closed nor moved away.
    toolbar_ = addToolBar(QString());
    toolbar_->setObjectName("stopToolBar");
    toolbar_->setMovable(false);
    toolbar_->toggleViewAction()->setVisible(false);
    stop_button_ = new QToolButton(toolbar_);
    stop_button_->setObjectName("stopButton");
    stop_button_->setDefaultAction(stop_);
    stop_button_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    stop_button_->setMinimumSize(120, 36);
    stop_button_->setStyleSheet("QToolButton { background: #c62828; color: white; font-weight: bold; font-size: 15px;"
                                " border-radius: 4px; padding: 4px 18px; }");
    toolbar_->addWidget(stop_button_);
    toolbar_->addSeparator();
    for (QAction* a : {connect_, start_, record_, pause_})
        toolbar_->addAction(a);
}

void MainWindow::showSessions() { sessions_window_->showFor(recording_panel_->baseFolder()); }

void MainWindow::updateActions()
{
    // As the panels' own buttons say and allow: the tool bar and the menus never offer what the
    // panels refuse.
    const bool connected = session_->isConnected();
    const bool busy = session_->isExperimentRunning();
    const RigSpec& spec = session_->spec();
    connect_->setText(connected ? tr("Disconnect") : tr("Connect"));
    tare_->setEnabled(connected && !busy && !session_->isTaring());
    start_->setEnabled(connected && !busy && spec.drivesTail());
    start_->setText(session_->isFlapping() ? tr("Apply") : tr("Start flapping"));
    record_->setEnabled(connected || session_->isRecording());
    record_->setText(session_->isRecording() ? tr("Stop recording") : tr("Record"));
}

void MainWindow::stopTail()
{
    session_->stop();
    showMessage(tr("Stopped: tail centred"));
}

namespace {
// The folder of an export is made if it is missing (a fresh account has no Pictures folder yet).
bool makeFolderOf(const QString& path, QString* error)
{
    const QString folder = QFileInfo(path).absolutePath();
    if (QDir().mkpath(folder))
        return true;
    *error = MainWindow::tr("%1: cannot create the folder").arg(folder);
    return false;
}
}  // namespace

bool MainWindow::exportActiveImage(const QString& path, QSize size, QString* error)
{
    return makeFolderOf(path, error) && plots_->activeView()->exportImage(path, size, error);
}

bool MainWindow::exportActiveData(const QString& path, bool visible_only, QString* error)
{
    return makeFolderOf(path, error) && plots_->activeView()->exportCsv(path, visible_only, error);
}

namespace {
// In the last export's folder (Pictures at first), named after the plot: "Forward and lateral
// force" -> finlab-forward-and-lateral-force.png.
QString suggestion(const QSettings* s, const QString& plot_title, const QString& suffix)
{
    const QString dir = s->value("export/folder", QStandardPaths::writableLocation(QStandardPaths::PicturesLocation)).toString();
    QString name = plot_title.toLower();
    name.replace(QRegularExpression(QStringLiteral("[^\\w]+")), QStringLiteral("-"));
    name.remove(QRegularExpression(QStringLiteral("^-+|-+$")));
    return QDir(dir).filePath(QStringLiteral("finlab-%1.%2").arg(name.isEmpty() ? QStringLiteral("plot") : name, suffix));
}
}  // namespace

void MainWindow::exportImageDialog()
{
    ExportDialog dialog(ExportDialog::Kind::Image, plots_->activeView()->title(), suggestion(settings_, plots_->activeView()->title(), "png"), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QString error;
    if (exportActiveImage(dialog.path(), dialog.imageSize(), &error))
        showMessage(tr("Saved %1").arg(dialog.path()));
    else
        QMessageBox::warning(this, tr("Export"), error);
    settings_->setValue("export/folder", QFileInfo(dialog.path()).absolutePath());
}

void MainWindow::exportDataDialog()
{
    ExportDialog dialog(ExportDialog::Kind::Data, plots_->activeView()->title(), suggestion(settings_, plots_->activeView()->title(), "csv"), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QString error;
    if (exportActiveData(dialog.path(), dialog.visibleOnly(), &error))
        showMessage(tr("Saved %1").arg(dialog.path()));
    else
        QMessageBox::warning(this, tr("Export"), error);
    settings_->setValue("export/folder", QFileInfo(dialog.path()).absolutePath());
}

void MainWindow::setLanguage(const QString& choice)
{
    language_->apply(choice);
    settings_->setValue("language", choice);
    (choice.isEmpty() ? lang_system_ : choice == "es" ? lang_es_ : lang_en_)->setChecked(true);
}

void MainWindow::refreshNow()
{
    plots_->refresh();
    stats_->show(plots_->activeView());
    status_->update();
    rig_panel_->updateHealth();
    recording_panel_->updateState();
    updateActions();
}

void MainWindow::tick()
{
    plots_->refresh();
    if (tick_ % 3 == 0)  // statistics at 10 Hz: readable, and a pass over the visible rows each time
        stats_->show(plots_->activeView());
    if (tick_++ % 10 == 0) {
        status_->update();
        rig_panel_->updateHealth();
        recording_panel_->updateState();
        updateActions();
    }
}

void MainWindow::showMessage(const QString& text) { status_->showMessage(text, 8000); }

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About FinLab"),
                       tr("<h3>FinLab</h3><p>Identifying and controlling the thrust of a fish-inspired robot's "
                          "flapping tail on a force-sensor rig.</p><p>%1</p>")
                           .arg(libraryVersions().join("<br>")));
}

void MainWindow::loadSettings()
{
    RigSpec spec;
    RigSpec::parse(settings_->value("rig/spec", "sim").toString(), &spec);
    rig_panel_->setChoices(spec, settings_->value("rig/fin").toString(), settings_->value("rig/seed", 1).toULongLong(),
                           settings_->value("rig/speed", 1.0).toDouble());
    tail_panel_->setWaveform({settings_->value("tail/a_deg", 60.0).toDouble(), settings_->value("tail/b_deg", 0.0).toDouble(),
                              settings_->value("tail/f_Hz", 1.4).toDouble()});
    if (settings_->contains("record/folder"))
        recording_panel_->setBaseFolder(settings_->value("record/folder").toString());
    plots_->setWindowSeconds(settings_->value("plots/window_s", 10.0).toDouble());
    const QString lang = settings_->value("language", "").toString();
    language_->apply(lang);
    (lang.isEmpty() ? lang_system_ : lang == "es" ? lang_es_ : lang_en_)->setChecked(true);
    restoreGeometry(settings_->value("window/geometry").toByteArray());
    restoreState(settings_->value("window/state").toByteArray());
}

void MainWindow::saveSettings() const
{
    settings_->setValue("window/geometry", saveGeometry());
    settings_->setValue("window/state", saveState());
    settings_->setValue("rig/spec", rig_panel_->spec().toString());
    settings_->setValue("rig/fin", rig_panel_->simConfig().fin.name);
    settings_->setValue("rig/seed", rig_panel_->simConfig().seed);
    settings_->setValue("rig/speed", rig_panel_->simSpeed());
    const TailWaveform w = tail_panel_->waveform();
    settings_->setValue("tail/a_deg", w.a_deg);
    settings_->setValue("tail/b_deg", w.b_deg);
    settings_->setValue("tail/f_Hz", w.f_hz);
    settings_->setValue("record/folder", recording_panel_->baseFolder());
    settings_->setValue("plots/window_s", plots_->windowSeconds());
    settings_->sync();
}

bool MainWindow::mayClose()
{
    const int unsaved = tuning_panel_ ? tuning_panel_->comparison()->unsavedRuns() : 0;
    if (unsaved == 0)
        return true;
    return QMessageBox::question(this, tr("Close FinLab?"),
                                 tr("Rig runs of the tuning panel that could not be saved: %1. Closing loses them. "
                                    "Close anyway?").arg(unsaved),
                                 QMessageBox::Close | QMessageBox::Cancel, QMessageBox::Cancel) == QMessageBox::Close;
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (!mayClose()) {
        e->ignore();
        return;
    }
    if (session_->isRecording())
        recording_panel_->stopRecording();
    // Centres the tail. The experiment it ends is reported before it returns, so a tuning run
    // going on is kept and saved as a stopped run.
    session_->disconnectRig();
    saveSettings();
    e->accept();
}

void MainWindow::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QMainWindow::changeEvent(e);
}

void MainWindow::retranslate()
{
    setWindowTitle(session_->isConnected() ? tr("FinLab — %1").arg(session_->rigDescription()) : tr("FinLab"));
    const QStringList dock_titles{tr("Rig"), tr("Tail"), tr("Recording"), tr("Force vector"), tr("Statistics")};
    for (int i = 0; i < 5; ++i)
        docks_[i]->setWindowTitle(dock_titles[i]);
    const QStringList menu_titles{tr("&File"), tr("&Rig"), tr("&Tail"), tr("&View"), tr("&Language"), tr("&Help")};
    for (int i = 0; i < 6; ++i)
        menus_[i]->setTitle(menu_titles[i]);
    auto set = [](QAction* a, const QString& text, const QString& tip) {
        a->setText(text);
        a->setToolTip(tip);
        a->setStatusTip(tip);
    };
    set(stop_, tr("STOP"), tr("Stop flapping and centre the tail (Esc)"));
    set(connect_, {}, tr("Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)"));
    set(tare_, tr("Tare"), tr("Zero the sensor with the tail held still (Ctrl+T)"));
    set(start_, {}, tr("Send a, b, f from the Tail panel (F5)"));
    set(record_, {}, tr("Start or stop recording into a session folder (Ctrl+R)"));
    set(open_, tr("Open recording…"), tr("Open a recorded CSV and replay it (Ctrl+O)"));
    set(export_image_, tr("Export plot image…"), tr("Save the active plot as PNG, SVG or PDF (Ctrl+E)"));
    set(export_data_, tr("Export plot data…"), tr("Save the data of the active plot as CSV (Ctrl+Shift+E)"));
    set(pause_, tr("Pause plots"), tr("Freeze or resume the plots (Space)"));
    set(follow_, tr("Follow latest"), tr("Undo zoom and pan (Home)"));
    set(quit_, tr("Quit"), tr("Centre the tail, close the rig and quit (Ctrl+Q)"));
    set(about_, tr("About FinLab"), tr("Versions of FinLab and its libraries (F1)"));
    set(sessions_, tr("Sessions…"), tr("Past sessions: open, report, compare fins (Ctrl+Shift+O)"));
    set(lang_system_, tr("System language"), tr("Follow the system's language"));
    set(lang_en_, QStringLiteral("English"), QStringLiteral("English"));
    set(lang_es_, QStringLiteral("Español"), QStringLiteral("Español"));
    toolbar_->setWindowTitle(tr("Stop"));
    stop_button_->setToolTip(stop_->toolTip());
    updateActions();
    retranslateAnalysis();
}

int runMainWindow(QApplication& app, RigFactory factory)
{
    QCommandLineParser parser;
    parser.addOption({"connect", "Connect to the last rig at start."});
    parser.addOption({"start", "With --connect: start flapping with the last a, b, f."});
    if (!parser.parse(app.arguments())) {
        QTextStream(stderr) << "finlab: " << parser.errorText() << " (see finlab --help)" << Qt::endl;
        return 2;
    }
    QSettings settings;
    Language language;
    MainWindow window(std::move(factory), &settings, &language);
    window.show();
    if (parser.isSet("connect") && window.rigPanel()->connectRig() && parser.isSet("start"))
        window.tailPanel()->start();
    return app.exec();
}

}  // namespace finlab::ui
