#include "session/output_lock.h"

#include <QDir>
#include <QFileInfo>

namespace finlab {

namespace {
// "new/" is the folder new.
QString withoutTrailingSlashes(QString path)
{
    while (path.size() > 1 && path.endsWith(QLatin1Char('/')))
        path.chop(1);
    return path;
}
}  // namespace

QString folderAbove(const QString& path) { return QFileInfo(withoutTrailingSlashes(path)).absolutePath(); }

bool OutputLock::claim(const QString& path, Kind kind, LockHolder* holder)
{
    lock_.reset();
    // Named by the canonical path, so that links and ".." resolve as the file system resolves
    // them (a link's ".." after the link): an output that exists by its own, one still to be
    // made by its folder's and its name.
    const QFileInfo given(withoutTrailingSlashes(path));
    if (given.exists() && (kind == Kind::File ? !given.isFile() : !given.isDir()))
        return true;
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
            return true;
        real = folder + QLatin1Char('/') + name;
    }
    auto lock = std::make_unique<QLockFile>(real + QStringLiteral(".lock"));
    lock->setStaleLockTime(0);
    if (lock->tryLock(0)) {
        lock_ = std::move(lock);
        return true;
    }
    if (lock->error() != QLockFile::LockFailedError)
        return true;  // no lock can be made there, beside an output this run can write: none
    *holder = LockHolder{};
    holder->lock_path = real + QStringLiteral(".lock");
    holder->foreign = !lock->getLockInfo(&holder->pid, &holder->host, &holder->app);
    return false;
}

}  // namespace finlab
