#include "src/app/output_directory.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

#include "src/core/input_error.h"

namespace ninatune::app {
namespace {

namespace fs = std::filesystem;

std::string ErrorText(int error) { return std::generic_category().message(error); }

// What is at `status`, for messages: "a file", "a directory", "a character device", ...
std::string Describe(const fs::file_status& status) {
  switch (status.type()) {
    case fs::file_type::regular: return "a file";
    case fs::file_type::directory: return "a directory";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

// Fails when the file system of the existing directory `dir` has no free space left.
void CheckFreeSpace(const std::string& dir, const std::string& path, const std::string& option) {
  struct statvfs fs_stat {};
  if (::statvfs(dir.c_str(), &fs_stat) != 0 || fs_stat.f_blocks == 0) return;  // /proc: no blocks
  // Root may use the reserved blocks; everyone else only the available ones.
  const auto free_blocks = ::geteuid() == 0 ? fs_stat.f_bfree : fs_stat.f_bavail;
  if (free_blocks == 0) {
    throw core::InputError(path, 0, option,
                           fmt::format("the file system of '{}' is full (no space left)", dir));
  }
}

// Fails unless a file can be created in the existing directory `dir` and its file system has
// free space. The probe is created exclusively (O_EXCL) and removed again.
void CheckWritableDirectory(const std::string& dir, const std::string& path,
                            const std::string& option) {
  const std::string probe = (fs::path(dir) / ".ninatune-write-check").string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0 && errno != EEXIST) {
    const int error = errno;
    throw core::InputError(
        path, 0, option,
        fmt::format("the directory {}is not writable (creating a file in it failed: {}{})",
                    path == dir ? "" : "'" + dir + "' ", ErrorText(error),
                    error == EROFS ? "" : "; read-only, no permission or not a real directory?"));
  }
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe.c_str());
  }
  CheckFreeSpace(dir, path, option);
}

}  // namespace

void PrepareOutputDirectory(const std::string& dir, const std::string& option) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw core::InputError(dir, 0, option,
                           fmt::format("expected a directory, found {}", Describe(status)));
  }
  if (!fs::exists(status)) {
    // The nearest existing ancestor must be a directory ('out.csv/run' is refused by name).
    for (fs::path up = fs::absolute(dir, ec).parent_path(); !up.empty(); up = up.parent_path()) {
      const fs::file_status s = fs::status(up, ec);
      if (!fs::exists(s)) {
        if (up == up.parent_path()) break;
        continue;
      }
      if (!fs::is_directory(s)) {
        throw core::InputError(dir, 0, option,
                               fmt::format("cannot create the directory: '{}' is {}, not a directory",
                                           up.string(), Describe(s)));
      }
      CheckFreeSpace(up.string(), dir, option);  // before creating anything
      break;
    }
    fs::create_directories(dir, ec);
    if (ec) {
      throw core::InputError(dir, 0, option,
                             "cannot create the directory: " + ec.message() +
                                 " (read-only, no permission or not a real directory?)");
    }
  }
  CheckWritableDirectory(dir, dir, option);
}

void CheckOutputFile(const std::string& path, const std::string& option) {
  const fs::path target(path);
  if (path.empty() || !target.has_filename()) {
    throw core::InputError(path, 0, option, "expected the path of a file, found none");
  }
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw core::InputError(path, 0, option,
                           fmt::format("expected a regular file to write, found {}", Describe(status)));
  }
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::file_status directory_status = fs::status(directory, ec);
  if (!fs::exists(directory_status)) {
    throw core::InputError(path, 0, option,
                           fmt::format("the directory '{}' does not exist", directory.string()));
  }
  if (!fs::is_directory(directory_status)) {
    throw core::InputError(path, 0, option,
                           fmt::format("'{}' is {}, not a directory", directory.string(),
                                       Describe(directory_status)));
  }
  CheckWritableDirectory(directory.string(), path, option);
}

}  // namespace ninatune::app
