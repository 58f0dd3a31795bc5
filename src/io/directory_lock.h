// An advisory lock on the writes into one directory: two ninatune
// processes that commit sets of files into the same directory (io::AtomicFileSet, `run` on
// one --out) take turns instead of interleaving their renames, so the directory ends with one
// writer's complete set, never a mix.
//
// How: an exclusive flock(2) on the directory's own descriptor (open with O_RDONLY |
// O_DIRECTORY | O_CLOEXEC). Nothing is created or deleted: the directory holds exactly the
// files written into it, and there is no lock path that another user could replace by a
// directory, a symbolic link or a FIFO. The lock belongs to the directory's inode, so every
// spelling of it ("d", "d/.", a symbolic link to d) is one lock. It ends when the descriptor
// closes, also when its holder is killed (SIGKILL, a crash), so nothing stale is ever left.
// A directory that does not exist or is not a directory (ENOENT, ENOTDIR, ...) is
// core::InputError naming it (exit 2, nothing replaced), and so is one below a directory
// that cannot be searched (no x permission: open() fails with EACCES on the way), naming
// that directory: nothing can be written there. One its writer may write into but not read
// (mode 0333: open() of the directory itself fails with EACCES or EPERM) is written
// unlocked, with a warning, as where locking is not supported (below): such a directory
// took ninatune's files before it had locks, and an O_PATH descriptor, which needs no read
// permission, is no way round, since flock on one fails with EBADF.
//
// Waiting: a non-blocking attempt first; when another process holds the lock, the message
// "ninatune: waiting for another ninatune writing <directory>" on stderr and then a wait
// without a time limit, polled every 50 ms. Why no limit: the holder is a live process (its
// lock would have ended with it) that is committing files (milliseconds) or running a
// pipeline, and a bounded wait would throw away finished work while the other side is
// still making progress; a user who does not want to wait interrupts. While termination
// signals are deferred (io::DeferredTerminationSignals), a SIGINT, SIGTERM or SIGHUP ends the
// wait with std::runtime_error (nothing committed; the signal then takes its effect).
//
// Where locking is not supported: a warning naming the directory (once a process, however
// many directories and commits), and the commit goes ahead unlocked (state() ==
// kUnsupported). The errors: ENOLCK (an NFS mount without a lock
// daemon), EOPNOTSUPP and EINVAL (a file system without flock), and EBADF, which is what NFS
// returns here: it emulates flock by a POSIX write lock, which needs a descriptor open for
// writing, and a directory cannot be opened for writing. Refusing would make ninatune
// unusable on such mounts, where each file is still replaced atomically; only the exclusion
// of a concurrent writer is lost, and the warning says so.
//
// Thread safety: flock locks belong to an open file description, so two DirectoryLocks of
// one directory exclude each other also within one process (two threads, or one thread
// twice: that deadlocks, which is why AtomicFileSet takes each directory once). A child
// forked while the lock is held shares its descriptor, and so the lock, until it execs
// (O_CLOEXEC) or exits.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ninatune::io {

class AtomicFileSet;

enum class LockWait { kUntilHeld, kNoWait };

class DirectoryLock {
 public:
  enum class State { kHeld, kBusy, kUnsupported };

  // Locks `directory` (which must exist). kUntilHeld waits as described above; kNoWait
  // returns at once with state() kBusy when another holds the lock.
  DirectoryLock(const std::string& directory, LockWait wait);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  State state() const { return state_; }

 private:
  int fd_ = -1;
  State state_ = State::kBusy;
};

// The directories a command creates for its outputs inside an existing `root` (compare's
// DIR/<controller>/ and DIR/<controller>/<parameter>_<value>/), removed again, those still
// empty, when the command fails, so that a failed command leaves no new empty directory
// below `root`. The root itself is not one of them: compare's DIR, when new, is created by
// app::PrepareOutputDirectory before the work and stays, empty, after a failure.
//
// Two commands writing into one root at once (two `compare --out DIR`) would race: one
// removing an empty directory it created while the other, which found it (or created it
// too), is about to stage its first file there, whose write then fails after the work. So
// both happen under the root's DirectoryLock: CreateAndStage creates a directory and stages
// its files in it before it lets go, and a directory with a staged temporary is not empty,
// so RemoveEmpty (rmdir: an empty directory or nothing) leaves it; a removal that goes first
// is followed by the writer's creating the directory again. Only directories are removed,
// never a file that took a directory's name meanwhile. The lock excludes only the commands
// that take it (compare's run directories); any other writer of the root may still create
// or remove directories there meanwhile.
class CreatedDirectories {
 public:
  explicit CreatedDirectories(std::string root) : root_(std::move(root)) {}
  CreatedDirectories(const CreatedDirectories&) = delete;
  CreatedDirectories& operator=(const CreatedDirectories&) = delete;

  // Under the root's lock (waiting for it as LockWait::kUntilHeld does): creates `directory`
  // (inside the root) and the missing directories above it, recording those it created,
  // then stages `files` (name in `directory`, contents, not copied) in `set`. Throws what
  // DirectoryLock, create_directories and AtomicFileSet::Stage throw; the levels missing
  // before the call are recorded first, so those a failing create_directories made are
  // removed too.
  void CreateAndStage(const std::string& directory,
                      const std::vector<std::pair<std::string, std::string_view>>& files,
                      AtomicFileSet* set);
  // Under the root's lock: removes the recorded directories that are empty, deepest first.
  // Best effort, never throws: when the lock cannot be had (the root is gone; a termination
  // signal while waiting), the directories stay.
  void RemoveEmpty() noexcept;

 private:
  std::string root_;
  std::vector<std::string> created_;  // in the order created (a parent before its children)
};

// Removes each of `directories` that is an empty directory (rmdir), in the order given (list
// a child before its parent); one that holds anything, is gone or is not a directory (a file
// that took its name) is left as it is. Never throws.
void RemoveEmptyDirectories(const std::vector<std::string>& directories) noexcept;

}  // namespace ninatune::io
