#include "output_lock.h"

#include <QDir>
#include <QFileInfo>

namespace finlab::cli {

QString OutputLock::claim(const QString& path, Kind kind)
{
    // An output that exists is named by its canonical path as given (a link's "..", resolved
    // after the link); one still to be made by its folder's and its name ("new/" included).
    const QFileInfo given(path);
    if (given.exists() && (kind == Kind::File ? !given.isFile() : !given.isDir()))
        return {};
    QString real = given.canonicalFilePath();
    if (!given.exists()) {
        const QFileInfo out(QDir::cleanPath(path));
        const QString folder = QDir(out.absolutePath()).canonicalPath();
        if (folder.isEmpty())  // no folder to hold a lock: the run's own writes say why
            return {};
        real = folder + QLatin1Char('/') + out.fileName();
    }
    const QString lock_path = real + QStringLiteral(".lock");
    auto lock = std::make_unique<QLockFile>(lock_path);
    lock->setStaleLockTime(0);
    if (lock->tryLock(0)) {
        lock_ = std::move(lock);
        return {};
    }
    const QString holder = kind == Kind::File ? QStringLiteral("recording") : QStringLiteral("session");
    const QString give = kind == Kind::File ? QStringLiteral("give a new file") : QStringLiteral("give a new folder");
    // No lock can be made there (a folder this run cannot write, beside an output it can): it
    // goes on without one.
    if (lock->error() != QLockFile::LockFailedError)
        return {};
    qint64 pid = 0;
    QString host, app;
    if (!lock->getLockInfo(&pid, &host, &app))
        return QStringLiteral("--out: %1 exists and is not a %2's lock; remove it, or %3").arg(lock_path, holder, give);
    // One arg() for all: a later one would replace a "%1" that a path brought in.
    return QStringLiteral("--out: %1 is being %2 by another %3 (process %4 on %5, which holds %6): %7")
        .arg(path, kind == Kind::File ? QStringLiteral("recorded") : QStringLiteral("written"),
             app.isEmpty() ? QStringLiteral("program") : app, QString::number(pid), host, lock_path, give);
}

QString claimSessionFolder(const QString& dir, OutputLock* lock, int* exit_code,
                           const std::function<QString(const QString&)>& in_use)
{
    if (const QString parent = QFileInfo(QDir::cleanPath(dir)).absolutePath(); !QDir().mkpath(parent)) {
        *exit_code = kRuntimeFailure;
        return QStringLiteral("--out: cannot create the folder %1").arg(parent);
    }
    *exit_code = kBadInput;
    if (QString taken = lock->claim(dir, OutputLock::Kind::Folder); !taken.isEmpty())
        return taken;
    return in_use(dir);
}

}  // namespace finlab::cli
