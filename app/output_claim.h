#pragma once
// The commands' words for OutputLock (core/session/output_lock.h): a run whose --out another run
// holds is refused with the output, the lock and the process that holds it.
#include <QString>
#include <functional>

#include "command_line.h"
#include "session/output_lock.h"

namespace finlab::cli {

// Takes OUT.lock for `path` into *lock: empty when held (or when no lock applies), otherwise the
// --out message naming the lock and the run that holds it.
QString claimOutput(OutputLock* lock, const QString& path, OutputLock::Kind kind);

// Claims a session folder: makes the folders above it, takes DIR.lock, then checks that DIR
// holds no session (`in_use`: the message when it does, empty when it does not). The check
// comes after the lock: a run that held it and ended meanwhile may have filled the folder.
// Empty when claimed; otherwise the message, with *exit_code set (2 for a folder taken or in
// use, 1 when the folders cannot be made).
QString claimSessionFolder(const QString& dir, OutputLock* lock, int* exit_code,
                           const std::function<QString(const QString&)>& in_use = sessionFolderInUse);

}  // namespace finlab::cli
