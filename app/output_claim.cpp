#include "output_claim.h"

#include <QDir>

namespace finlab::cli {

QString claimOutput(OutputLock* lock, const QString& path, OutputLock::Kind kind)
{
    LockHolder h;
    if (lock->claim(path, kind, &h))
        return {};
    const bool file = kind == OutputLock::Kind::File;
    const QString give = file ? QStringLiteral("give a new file") : QStringLiteral("give a new folder");
    if (h.foreign)
        return QStringLiteral("--out: %1 exists and is not a %2's lock; remove it, or %3")
            .arg(h.lock_path, file ? QStringLiteral("recording") : QStringLiteral("session"), give);
    // One arg() for all: a later one would replace a "%1" that a path brought in.
    return QStringLiteral("--out: %1 is being %2 by another %3 (process %4 on %5, which holds %6): %7")
        .arg(path, file ? QStringLiteral("recorded") : QStringLiteral("written"),
             h.app.isEmpty() ? QStringLiteral("program") : h.app, QString::number(h.pid), h.host, h.lock_path, give);
}

QString claimSessionFolder(const QString& dir, OutputLock* lock, int* exit_code,
                           const std::function<QString(const QString&)>& in_use)
{
    if (const QString parent = folderAbove(dir); !QDir().mkpath(parent)) {
        *exit_code = kRuntimeFailure;
        return QStringLiteral("--out: cannot create the folder %1").arg(parent);
    }
    *exit_code = kBadInput;
    if (QString taken = claimOutput(lock, dir, OutputLock::Kind::Folder); !taken.isEmpty())
        return taken;
    return in_use(dir);
}

}  // namespace finlab::cli
