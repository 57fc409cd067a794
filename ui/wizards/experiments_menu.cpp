#include "wizards/experiments_menu.h"

#include <QEvent>
#include <QFileDialog>
#include <QMessageBox>

#include "experiments/sweep_session.h"
#include "session/rig_session.h"
#include "session/session_folder.h"
#include "wizards/profile_wizard.h"
#include "wizards/sweep_wizard.h"

namespace finlab::ui {

ExperimentsMenu::ExperimentsMenu(RigSession* session, std::function<QString()> sessions_folder, QWidget* parent)
    : QMenu(parent), session_(session), sessions_folder_(std::move(sessions_folder))
{
    sweep_ = addAction(QString(), this, &ExperimentsMenu::openSweep);
    resume_ = addAction(QString(), this, &ExperimentsMenu::openResume);
    addSeparator();
    modulation_ = addAction(QString(), this, &ExperimentsMenu::openModulation);
    step_ = addAction(QString(), this, &ExperimentsMenu::openStep);
    retranslate();
}

void ExperimentsMenu::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::LanguageChange)
        retranslate();
    QMenu::changeEvent(e);
}

void ExperimentsMenu::retranslate()
{
    setTitle(tr("E&xperiments"));
    sweep_->setText(tr("&Sweep…"));
    resume_->setText(tr("&Resume a session…"));
    modulation_->setText(tr("&Modulated sweep…"));
    step_->setText(tr("S&tep test…"));
}

QString ExperimentsMenu::newFolder(const QString& kind) const
{
    return newSessionFolder(sessions_folder_(), kind);
}

void ExperimentsMenu::openSweep()
{
    auto* wizard = new SweepWizard(session_, newFolder(QStringLiteral("sweep")), parentWidget());
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    wizard->show();
}

void ExperimentsMenu::openResume()
{
    const QString dir = QFileDialog::getExistingDirectory(parentWidget(), tr("Resume a sweep session"),
                                                          sessions_folder_());
    if (dir.isEmpty())
        return;
    if (SweepSession::isComplete(dir)) {
        // Nothing to run: what the operator is after is most likely its results.
        QMessageBox::information(parentWidget(), tr("Resume a session"),
                                 tr("The sweep in %1 is complete: nothing is left to run. Its results open instead.").arg(dir));
        openSweepResults(dir);
        return;
    }
    auto* wizard = new SweepWizard(session_, dir, parentWidget());
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    QString error;
    if (!wizard->openForResume(dir, &error)) {
        delete wizard;
        QMessageBox::warning(parentWidget(), tr("Resume a session"), error);
        return;
    }
    wizard->show();
}

void ExperimentsMenu::openSweepResults(const QString& dir)
{
    auto* wizard = new SweepWizard(session_, dir, parentWidget());
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    QString error;
    if (!wizard->openResults(dir, &error)) {
        delete wizard;
        QMessageBox::warning(parentWidget(), tr("Sweep results"), error);
        return;
    }
    wizard->show();
}

void ExperimentsMenu::openModulation()
{
    auto* wizard = new ProfileWizard(ProfileWizard::Kind::Modulation, session_, newFolder(QStringLiteral("modulate")),
                                     parentWidget());
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    wizard->show();
}

void ExperimentsMenu::openStep()
{
    auto* wizard = new ProfileWizard(ProfileWizard::Kind::Step, session_, newFolder(QStringLiteral("step")), parentWidget());
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    wizard->show();
}

}  // namespace finlab::ui
