#pragma once
// The folder an experiment wizard's run writes: DIR.lock beside it taken for the run (the lock
// `finlab` takes, so a command and a window never write one folder at once) and, for a new
// session, a folder that holds none (its files would be written over). One wording for the
// sweep and the profile wizards.
#include <QString>

#include "session/output_lock.h"

namespace finlab::ui {

enum class RunFolderUse { NewSession, Resume };

// Makes the folders above `dir` and takes DIR.lock into *lock, then (for a new session) checks
// that `dir` holds none. Empty when claimed; otherwise why not, for the page's error line, and
// *lock holds nothing.
QString claimRunFolder(const QString& dir, RunFolderUse use, OutputLock* lock);

}  // namespace finlab::ui
