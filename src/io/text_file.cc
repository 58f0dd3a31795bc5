#include "src/io/text_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "src/core/input_error.h"

namespace ninatune::io {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

// The value of `variable` (a positive integer), else `fallback`.
std::size_t FromEnvironment(const char* variable, std::size_t fallback, std::size_t unit) {
  const char* text = std::getenv(variable);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (*end != '\0' || value == 0 || value > (~std::size_t{0}) / unit) {
    throw core::InputError("", 0, variable,
                           fmt::format("expected a positive whole number, found '{}'", text));
  }
  return static_cast<std::size_t>(value) * unit;
}

std::mutex& RegistryMutex() {
  static std::mutex mutex;
  return mutex;
}
std::vector<FileIdentity>& Registry() {
  static std::vector<FileIdentity> files;
  return files;
}

void Record(const FileIdentity& file) {
  const std::lock_guard<std::mutex> lock(RegistryMutex());
  for (const FileIdentity& f : Registry()) {
    if (f.device == file.device && f.inode == file.inode) return;
  }
  Registry().push_back(file);
}

std::string Resolve(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (ec) p = std::filesystem::absolute(path, ec).lexically_normal();
  return p.string();
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

InputLimit MaxInputBytes() {
  return {FromEnvironment("NINATUNE_MAX_INPUT_MB", 256 * kMiB, kMiB), "NINATUNE_MAX_INPUT_MB", "MB"};
}
InputLimit MaxYamlBytes() {
  return {FromEnvironment("NINATUNE_MAX_YAML_MB", 4 * kMiB, kMiB), "NINATUNE_MAX_YAML_MB", "MB"};
}
InputLimit MaxYamlNodes() {
  return {FromEnvironment("NINATUNE_MAX_YAML_NODES", 1000000, 1), "NINATUNE_MAX_YAML_NODES", ""};
}

std::string DescribeLimit(const InputLimit& limit) {
  if (std::string(limit.unit) == "MB") {
    return fmt::format("the limit is {} MiB (set {}=<MiB> to raise it)", limit.value / kMiB,
                       limit.variable);
  }
  return fmt::format("the limit is {} (set {}=<count> to raise it)", limit.value, limit.variable);
}

std::string ReadTextFile(const std::string& path) { return ReadTextFile(path, MaxInputBytes()); }

std::string ReadTextFile(const std::string& path, const InputLimit& limit) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) {
    throw core::InputError(path, 0, "", "cannot read the file: it does not exist");
  }
  if (fs::is_directory(status)) {
    throw core::InputError(path, 0, "", "cannot read the file: it is a directory");
  }
  const Descriptor in{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (in.fd < 0) {
    throw core::InputError(path, 0, "",
                           fmt::format("cannot read the file: {}",
                                       std::generic_category().message(errno)));
  }
  struct stat info {};
  if (::fstat(in.fd, &info) == 0 && S_ISREG(info.st_mode) &&
      static_cast<std::uint64_t>(info.st_size) > limit.value) {
    throw core::InputError(path, 0, "",
                           fmt::format("the file is too large to read: {} bytes; {}",
                                       static_cast<std::uint64_t>(info.st_size),
                                       DescribeLimit(limit)));
  }
  // Read to the end whatever the size says (pipes, /dev/stdin and /proc files report 0).
  std::string text;
  if (S_ISREG(info.st_mode)) text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(in.fd, buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw core::InputError(path, 0, "",
                             fmt::format("reading the file failed: {}",
                                         std::generic_category().message(errno)));
    }
    if (got == 0) break;
    if (text.size() + static_cast<std::size_t>(got) > limit.value) {
      throw core::InputError(path, 0, "",
                             fmt::format("the input is too large to read: more than {} bytes; {}",
                                         limit.value, DescribeLimit(limit)));
    }
    text.append(buffer, static_cast<std::size_t>(got));
  }
  Record({static_cast<std::uint64_t>(info.st_dev), static_cast<std::uint64_t>(info.st_ino),
          Resolve(path)});
  return text;
}

std::optional<FileIdentity> IdentifyFile(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  return FileIdentity{static_cast<std::uint64_t>(info.st_dev),
                      static_cast<std::uint64_t>(info.st_ino), Resolve(path)};
}

std::vector<FileIdentity> FilesRead() {
  const std::lock_guard<std::mutex> lock(RegistryMutex());
  return Registry();
}

}  // namespace ninatune::io
