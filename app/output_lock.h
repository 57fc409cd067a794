#pragma once
// One run at a time per output: a recording's CSV or a session's folder is held through OUT.lock
// beside it for the whole run, so that a second run given the same --out is refused instead of
// writing into the first one's files. The lock is named after the output itself (links and
// "..", resolved), so every spelling of one output meets the same lock; a crashed run's lock is
// found stale by its process id (QLockFile). A device (/dev/null) has nothing to protect.
#include <QLockFile>
#include <QString>
#include <functional>
#include <memory>

#include "command_line.h"

namespace finlab::cli {

class OutputLock {
public:
    enum class Kind { File, Folder };

    // Takes OUT.lock for `path` (the folder that holds it must exist). Empty when held, or when
    // `path` is something other than a `kind` (a device, a file given as a folder), which the
    // command refuses or accepts by its own checks; otherwise the --out message naming the
    // lock and the run that holds it. Held until this object goes.
    QString claim(const QString& path, Kind kind);

private:
    std::unique_ptr<QLockFile> lock_;
};

// Claims a session folder: makes the folders above it, takes DIR.lock, then checks that DIR
// holds no session (`in_use`: the message when it does, empty when it does not). The check
// comes after the lock: a run that held it and ended meanwhile may have filled the folder.
// Empty when claimed; otherwise the message, with *exit_code set (2 for a folder taken or in
// use, 1 when the folders cannot be made).
QString claimSessionFolder(const QString& dir, OutputLock* lock, int* exit_code,
                           const std::function<QString(const QString&)>& in_use = sessionFolderInUse);

}  // namespace finlab::cli
