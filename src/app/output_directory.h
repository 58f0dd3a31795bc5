// Output locations of the CLI, checked before any long work starts: a bad location given by
// the user is a core::InputError (exit 2) naming the option and the path, never a failure
// after minutes of simulation. What is refused:
//   - a file (or a device, a FIFO) where a directory is expected, or a directory where a
//     file is expected;
//   - a path under an existing file ('out.csv/run');
//   - a location where nothing can be created: a read-only file system, no permission, or a
//     kernel file system such as /proc (read-only for root too);
//   - a file system with no free space left.
// A write that fails later anyway (the disk fills up during the run) is reported by
// io::WriteFileAtomically and leaves no partial file.
#pragma once

#include <string>

namespace ninatune::app {

// Creates `dir` (and parents) if needed and checks that a file can be created in it.
void PrepareOutputDirectory(const std::string& dir, const std::string& option);

// Checks that the file `path` can be written (io::WriteFileAtomically): its directory exists,
// is writable and has space, and `path` is not a directory or another non-regular file.
// Creates nothing (the directory of an output file must exist).
void CheckOutputFile(const std::string& path, const std::string& option);

}  // namespace ninatune::app
