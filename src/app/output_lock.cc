#include "src/app/output_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

#include "src/core/input_error.h"

namespace ninatune::app {

namespace {

// The lock of the file the path names, not of the string: `./g.yaml`, `sub/../g.yaml` and a
// symbolic link to g.yaml all lock `<dir>/g.yaml.lock`.
std::string LockPath(const std::string& output) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(output, ec);
  if (ec) return output + ".lock";
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(absolute, ec);
  return (ec ? absolute.lexically_normal() : resolved).string() + ".lock";
}

}  // namespace

OutputLock::OutputLock(const std::string& output, const std::string& option)
    : path_(LockPath(output)) {
  // The holder unlinks the file on release, so a lock taken on a file that has meanwhile been
  // unlinked (or replaced) is no lock: check after locking that the path still names it.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw core::InputError(output, 0, option,
                             fmt::format("cannot create the lock file '{}': {}", path_,
                                         std::generic_category().message(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd);
      throw core::InputError(
          output, 0, option,
          error == EWOULDBLOCK
              ? fmt::format("another ninatune process is writing this output (it holds the lock "
                            "'{}'); wait for it to finish, or choose another output",
                            path_)
              : fmt::format("cannot lock '{}': {}", path_, std::generic_category().message(error)));
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino) {
      fd_ = fd;
      return;
    }
    ::close(fd);  // unlinked by the previous holder between open and flock: try again
  }
  throw core::InputError(output, 0, option, fmt::format("cannot take the lock '{}'", path_));
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace ninatune::app
