#pragma once
// The folder a run of the window writes (a wizard's session, a tracking run saved from the
// tuning panel): DIR.lock beside it taken for the run (the lock `finlab` takes, so a command and
// a window never write one folder at once) and, for a new session, a folder that holds none (its
// files would be written over). One wording for all of them.
#include <QString>

#include "session/output_lock.h"

namespace finlab::ui {

// ExistingSession: one the run continues or replaces; the caller checks its contents, under the
// lock.
enum class RunFolderUse { NewSession, ExistingSession };

// Makes the folders above `dir` and takes DIR.lock into *lock, then (for a new session) checks
// that `dir` holds none. Empty when claimed, and also when no lock applies (OutputLock::claim):
// `dir` is a file, which the run's own writes then refuse, or no lock can be made beside it (a
// folder above that this user cannot write), in which case the run goes on without one, as
// `finlab` does. Otherwise why not, for the page's error line, and *lock holds nothing.
QString claimRunFolder(const QString& dir, RunFolderUse use, OutputLock* lock);

}  // namespace finlab::ui
