#pragma once
// One run at a time per output: a recording's CSV or a session's folder is held through OUT.lock
// beside it for the whole run, by `finlab` and by the window alike, so that a second run given
// the same output is refused instead of writing into the first one's files. The lock is named
// after the output itself (links and "..", resolved), so every spelling of one output meets the
// same lock; a crashed run's lock is found stale by its process id (QLockFile). A device
// (/dev/null) has nothing to protect. Who is refused is told in the caller's words: this says
// who holds the lock.
#include <QLockFile>
#include <QString>
#include <memory>

namespace finlab {

// Why a lock was not taken.
struct LockHolder {
    QString lock_path;
    bool foreign = false;  // lock_path is there but is not a lock (no process in it)
    qint64 pid = 0;
    QString host;
    QString app;  // the holder's program name; empty if it did not say
};

// The folder that holds the lock of `path` and must exist to take it: the one above it ("a/new/"
// and "a/new" give "a", made absolute).
QString folderAbove(const QString& path);

class OutputLock {
public:
    enum class Kind { File, Folder };

    // Takes OUT.lock for `path` (the folder that holds it must exist), letting go of any lock
    // this object held. True when held, or when no lock applies: `path` is something other than
    // a `kind` (a device, a file given as a folder), which the caller refuses or accepts by its
    // own checks, or no lock can be made beside it (a folder this run cannot write), in which
    // case the run's own writes say why. False when another run holds the lock, with *holder.
    bool claim(const QString& path, Kind kind, LockHolder* holder);
    void release() { lock_.reset(); }
    bool isHeld() const { return lock_ != nullptr; }

private:
    std::unique_ptr<QLockFile> lock_;
};

}  // namespace finlab
