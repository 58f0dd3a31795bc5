#include "src/app/output_directory.h"

#include <filesystem>
#include <fstream>

#include "src/core/input_error.h"

namespace ninatune::app {

void PrepareOutputDirectory(const std::string& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw core::InputError(dir, 0, option, "expected a directory, found a file");
  }
  fs::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, 0, option, "cannot create the directory: " + ec.message());
  const fs::path probe = fs::path(dir) / ".ninatune-write-check";
  {
    std::ofstream out(probe);
    if (!out) throw core::InputError(dir, 0, option, "the directory is not writable");
  }
  fs::remove(probe, ec);
}

}  // namespace ninatune::app
