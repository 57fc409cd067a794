#include "wizards/experiments_menu.h"

#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QMessageBox>
#include <QSettings>

#include "session/rig_session.h"
#include "wizards/profile_wizard.h"
#include "wizards/sweep_wizard.h"

namespace finlab::ui {

ExperimentsMenu::ExperimentsMenu(RigSession* session, QSettings* settings, QWidget* parent)
    : QMenu(parent), session_(session), settings_(settings)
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
    QString base = settings_ ? settings_->value(QStringLiteral("record/folder")).toString() : QString();
    if (base.isEmpty())
        base = QDir::home().filePath(QStringLiteral("FinLab"));
    return QDir(base).filePath(kind + QDateTime::currentDateTime().toString(QStringLiteral("-yyyyMMdd-HHmmss")));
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
                                                          QFileInfo(newFolder(QString())).path());
    if (dir.isEmpty())
        return;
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
