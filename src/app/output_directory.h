// Output directories of the CLI: created when missing, refused (core::InputError, exit 2)
// when the path is a file or cannot be written, before any long work starts.
#pragma once

#include <string>

namespace ninatune::app {

// Creates `dir` (and parents) if needed and checks that a file can be created in it.
void PrepareOutputDirectory(const std::string& dir, const std::string& option);

}  // namespace ninatune::app
