#include "src/io/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/core/input_error.h"

namespace ninatune::io {

std::string ReadTextFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) {
    throw core::InputError(path, 0, "", "cannot read the file: it does not exist");
  }
  if (fs::is_directory(status)) {
    throw core::InputError(path, 0, "", "cannot read the file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, 0, "", "cannot read the file (permission denied?)");
  std::ostringstream text;
  // `text << rdbuf` sets failbit on an empty file, which is not an error here.
  if (fs::file_size(path, error) > 0 && !error) text << in.rdbuf();
  if (in.bad()) throw core::InputError(path, 0, "", "reading the file failed");
  return text.str();
}

}  // namespace ninatune::io
