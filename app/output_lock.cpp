#include "output_lock.h"

#include <QDir>
#include <QFileInfo>

namespace finlab::cli {

namespace {
// "new/" is the folder new.
QString withoutTrailingSlashes(QString path)
{
    while (path.size() > 1 && path.endsWith(QLatin1Char('/')))
        path.chop(1);
    return path;
}
}  // namespace

QString OutputLock::claim(const QString& path, Kind kind)
{
    // Named by the canonical path, so that links and ".." resolve as the file system resolves
    // them (a link's ".." after the link): an output that exists by its own, one still to be
    // made by its folder's and its name.
    const QFileInfo given(withoutTrailingSlashes(path));
    if (given.exists() && (kind == Kind::File ? !given.isFile() : !given.isDir()))
        return {};
    QString real = given.canonicalFilePath();
    if (!given.exists()) {
        QString folder = QDir(given.path()).canonicalPath();
        QString name = given.fileName();
        if (folder.isEmpty()) {
            // A ".." after a folder that is not there: as Qt's mkpath makes it, by the spelling.
            const QFileInfo cleaned(QDir::cleanPath(given.absoluteFilePath()));
            folder = QDir(cleaned.path()).canonicalPath();
            name = cleaned.fileName();
        }
        if (folder.isEmpty())  // no folder to hold a lock: the run's own writes say why
            return {};
        real = folder + QLatin1Char('/') + name;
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
    if (const QString parent = QFileInfo(withoutTrailingSlashes(dir)).absolutePath(); !QDir().mkpath(parent)) {
        *exit_code = kRuntimeFailure;
        return QStringLiteral("--out: cannot create the folder %1").arg(parent);
    }
    *exit_code = kBadInput;
    if (QString taken = lock->claim(dir, OutputLock::Kind::Folder); !taken.isEmpty())
        return taken;
    return in_use(dir);
}

}  // namespace finlab::cli
