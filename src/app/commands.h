// The subcommands of the ninatune executable. Each Register* function adds its subcommand
// to the CLI11 app and returns the function that runs it once the command line is parsed;
// a run returns the process exit code (DESIGN.md section 9: 0 ok, 1 failure, 2 bad usage or
// input, 3 a violated bound). Bad input is thrown as core::InputError and mapped to 2 by
// main().
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace ninatune::app {

using CommandRunner = std::function<int()>;

CommandRunner RegisterSimulate(CLI::App& app);

}  // namespace ninatune::app
