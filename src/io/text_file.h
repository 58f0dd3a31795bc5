// Reading a whole input file as text, with the errors every loader reports the same way:
// a missing file, a directory where a file should be and an unreadable file are
// core::InputError naming the path (exit code 2). An empty file is returned as "" so that
// the format's parser can say what it expected.
#pragma once

#include <string>

namespace ninatune::io {

std::string ReadTextFile(const std::string& path);

}  // namespace ninatune::io
