#include "wizards/run_folder.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>

#include "session/session_folder.h"

namespace finlab::ui {

QString claimRunFolder(const QString& dir, RunFolderUse use, OutputLock* lock)
{
    lock->release();
    const QString shown = QDir::toNativeSeparators(dir);
    if (const QString above = folderAbove(dir); !QDir().mkpath(above))
        return QCoreApplication::translate("RunFolder", "Folder: cannot create %1.").arg(QDir::toNativeSeparators(above));
    LockHolder holder;
    if (!lock->claim(dir, OutputLock::Kind::Folder, &holder)) {
        if (holder.foreign)
            return QCoreApplication::translate("RunFolder", "Folder: %1 is there and is not a session's lock; "
                                                            "remove it, or choose another folder.")
                .arg(QDir::toNativeSeparators(holder.lock_path));
        const QString program = holder.app.isEmpty() ? QCoreApplication::translate("RunFolder", "program") : holder.app;
        return QCoreApplication::translate("RunFolder", "Folder: %1 is being written by another %2 (process %3 on "
                                                        "%4); wait for it to end, or choose another folder.")
            .arg(shown, program, QString::number(holder.pid), holder.host);
    }
    if (use == RunFolderUse::ExistingSession)
        return {};
    // After the lock: a run that held it and ended meanwhile may have filled the folder.
    QString why;
    if (QFile::exists(QDir(dir).filePath(QStringLiteral("journal.jsonl"))))
        why = QCoreApplication::translate("RunFolder", "Folder: %1 already holds a sweep; continue it with "
                                                       "Experiments > Resume a session…, or choose another folder.")
                  .arg(shown);
    else if (const QString file = sessionFileIn(dir); !file.isEmpty())
        why = QCoreApplication::translate("RunFolder", "Folder: %1 already holds a session (%2); choose another folder.")
                  .arg(shown, file);
    if (!why.isEmpty())
        lock->release();
    return why;
}

}  // namespace finlab::ui
