// An exclusive lock on an output for the life of a command, so that two processes writing the
// same output (two `tune --out G` at once) do not both report success: the second is refused
// (exit 2) while the first runs. The lock is flock(2) on `<output>.lock` beside the output,
// removed again by the holder; a lock left by a killed process is free again (the kernel drops
// flock locks with the process), so it never needs cleaning by hand. The lock is of the file
// the path resolves to (symbolic links, `./`, `..` resolved), not of the string.
#pragma once

#include <string>

namespace ninatune::app {

class OutputLock {
 public:
  // Throws core::InputError naming `option` and the path when another process holds it.
  OutputLock(const std::string& output, const std::string& option);
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace ninatune::app
