#include "sessions/sessions_window.h"

#include <QEvent>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "sessions/fin_comparison_view.h"
#include "sessions/sessions_browser.h"
#include "screen_fit.h"

namespace finlab::ui {

SessionsWindow::SessionsWindow(QSettings* settings, QWidget* parent) : QDialog(parent), settings_(settings)
{
    setObjectName("sessionsWindow");
    setWindowFlag(Qt::WindowMaximizeButtonHint);
    tabs_ = new QTabWidget(this);
    browser_ = new SessionsBrowser(tabs_);
    fins_ = new FinComparisonView(tabs_);
    tabs_->addTab(browser_, QString());
    tabs_->addTab(fins_, QString());
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(tabs_);
    // What the browser reports (a report written, notes saved) is said here, in the window
    // the operator is looking at, not only in the main window's status bar behind it.
    status_ = new QStatusBar(this);
    status_->setSizeGripEnabled(false);
    layout->addWidget(status_);
    connect(browser_, &SessionsBrowser::message, this, [this](const QString& text) { status_->showMessage(text, 15000); });
    connect(browser_, &SessionsBrowser::compareFinsRequested, this, &SessionsWindow::compareFins);
    connect(browser_, &SessionsBrowser::folderAdded, this, [this](const QString& folder) {
        QStringList added = settings_->value("sessions/folders").toStringList();
        if (!added.contains(folder))
            added << folder;
        settings_->setValue("sessions/folders", added);
    });
    resizeWithinScreen(this, {1280, 760});
    retranslate();
}

void SessionsWindow::showFor(const QString& recording_folder)
{
    QStringList folders{recording_folder};
    folders << settings_->value("sessions/folders").toStringList();
    browser_->setFolders(folders);
    show();
    raise();
    activateWindow();
}

bool SessionsWindow::compareFins(const QStringList& dirs)
{
    QString error;
    if (!fins_->setSessions(dirs, &error)) {
        QMessageBox::warning(this, tr("Fin comparison"), error);
        return false;
    }
    tabs_->setCurrentWidget(fins_);
    return true;
}

void SessionsWindow::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(e);
}

void SessionsWindow::retranslate()
{
    setWindowTitle(tr("FinLab — Sessions"));
    tabs_->setTabText(0, tr("Sessions"));
    tabs_->setTabText(1, tr("Fin comparison"));
    for (QToolButton* b : tabs_->tabBar()->findChildren<QToolButton*>())  // the tab bar's scroll arrows
        b->setToolTip(tr("Show more tabs"));
}

}  // namespace finlab::ui
