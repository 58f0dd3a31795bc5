#include "src/io/directory_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "src/core/input_error.h"
#include "src/io/atomic_file.h"

namespace ninatune::io {
namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(50);

// The first directory on the way to `directory` (not `directory` itself) that its writer
// cannot search (no x permission), "" when every one can. Checked from the top, so the one
// found is the one without the permission, not one below it.
std::string UnsearchableParent(const std::string& directory) {
  const std::filesystem::path path(directory);
  std::filesystem::path prefix;
  for (auto it = path.begin(); it != path.end(); ++it) {
    if (std::next(it) == path.end()) break;  // the directory itself: read, not searched
    prefix /= *it;
    if (::faccessat(AT_FDCWD, prefix.c_str(), X_OK, AT_EACCESS) != 0 && errno == EACCES) {
      return prefix.string();
    }
  }
  return "";
}

// The directory's own descriptor, read-only: flock needs no more, and nothing is created.
// -1 for a directory its writer may not read (mode 0333: EACCES or EPERM from the directory
// itself): such a directory is written unlocked (see the header); any other failure,
// also EACCES from a directory on the way that cannot be searched, is core::InputError.
int OpenDirectory(const std::string& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    const std::string blocked = error == EACCES ? UnsearchableParent(directory) : "";
    if (!blocked.empty()) {
      throw core::InputError(directory, 0, "",
                             fmt::format("cannot lock the directory for writing: the directory "
                                         "'{}' on its path cannot be searched (no x "
                                         "permission), so nothing can be written there "
                                         "(nothing was replaced)",
                                         blocked));
    }
    if (error == EACCES || error == EPERM) return -1;
    throw core::InputError(directory, 0, "",
                           fmt::format("cannot lock the directory for writing: opening it "
                                       "failed: {} (nothing was replaced)",
                                       std::generic_category().message(error)));
  }
  return fd;
}

// Each warning once a process: a command commits into several directories, and `run` once a
// stage; one line says what the user needs to know.
std::atomic<bool> g_warned_unsupported{false};
std::atomic<bool> g_warned_unreadable{false};

void WarnUnlocked(const std::string& directory, int error) {
  if (error == EACCES || error == EPERM) {
    if (g_warned_unreadable.exchange(true)) return;
    fmt::print(stderr,
               "ninatune: warning: cannot lock the directory {} ({}: it is not readable), so "
               "another ninatune writing it at the same time could interleave its files with "
               "these; each file is still replaced atomically\n",
               directory, std::generic_category().message(error));
  } else {
    if (g_warned_unsupported.exchange(true)) return;
    fmt::print(stderr,
               "ninatune: warning: cannot lock the directory {} ({}): the file system does not "
               "support locks here, so another ninatune writing {} at the same time could "
               "interleave its files with these; each file is still replaced atomically\n",
               directory, std::generic_category().message(error), directory);
  }
}

// flock with LOCK_NB, retried on EINTR; 0 or errno.
int TryLock(int fd) {
  while (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EINTR) return errno;
  }
  return 0;
}

// See the header for why each of these means "no locks here" rather than a failure.
bool LockingUnsupported(int error) {
  return error == ENOLCK || error == EOPNOTSUPP || error == EINVAL || error == EBADF;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& directory, LockWait wait)
    : fd_(OpenDirectory(directory)) {
  if (fd_ < 0) {
    state_ = State::kUnsupported;
    WarnUnlocked(directory, EACCES);
    return;
  }
  int error = TryLock(fd_);
  if (error == EWOULDBLOCK && wait == LockWait::kUntilHeld) {
    fmt::print(stderr, "ninatune: waiting for another ninatune writing {}\n", directory);
    std::fflush(stderr);
    while ((error = TryLock(fd_)) == EWOULDBLOCK) {
      if (TerminationSignalDeferred()) {
        ::close(fd_);
        fd_ = -1;
        throw std::runtime_error(fmt::format(
            "{}: interrupted while waiting for another ninatune writing it; nothing was "
            "replaced",
            directory));
      }
      std::this_thread::sleep_for(kPollInterval);
    }
  }
  if (error == 0) {
    state_ = State::kHeld;
  } else if (error == EWOULDBLOCK) {
    state_ = State::kBusy;
  } else if (LockingUnsupported(error)) {
    state_ = State::kUnsupported;
    WarnUnlocked(directory, error);
  } else {
    const std::string message = std::generic_category().message(error);
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(
        fmt::format("{}: cannot lock the directory for writing: {}", directory, message));
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void CreatedDirectories::CreateAndStage(
    const std::string& directory,
    const std::vector<std::pair<std::string, std::string_view>>& files, AtomicFileSet* set) {
  namespace fs = std::filesystem;
  const DirectoryLock lock(root_, LockWait::kUntilHeld);
  // Under the lock no other command that takes it (another compare into this root) creates
  // or removes these, so what is missing now is what this call creates, unless a writer that
  // does not take the lock creates one meanwhile: RemoveEmpty then may remove that one too
  // while it is still empty. Recorded before the creation, so that levels a failing
  // create_directories made (it throws after some) are removed too.
  const std::size_t first = created_.size();
  std::error_code ec;
  for (fs::path up = directory; !up.empty() && !fs::exists(up, ec); up = up.parent_path()) {
    created_.insert(created_.begin() + static_cast<std::ptrdiff_t>(first), up.string());
    if (up == up.parent_path()) break;
  }
  fs::create_directories(directory);
  for (const auto& [name, contents] : files) {
    set->Stage((fs::path(directory) / name).string(), contents);
  }
}

void CreatedDirectories::RemoveEmpty() noexcept {
  if (created_.empty()) return;
  try {
    const DirectoryLock lock(root_, LockWait::kUntilHeld);
    RemoveEmptyDirectories({created_.rbegin(), created_.rend()});  // deepest first
  } catch (const std::exception&) {
    // The lock could not be had: the directories stay (see the header).
  }
  created_.clear();
}

void RemoveEmptyDirectories(const std::vector<std::string>& directories) noexcept {
  // rmdir removes an empty directory and nothing else: one holding another writer's files
  // (ENOTEMPTY), one already gone (ENOENT) or a file put there meanwhile (ENOTDIR) is left
  // as it is.
  for (const std::string& directory : directories) ::rmdir(directory.c_str());
}

}  // namespace ninatune::io
