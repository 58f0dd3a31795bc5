// The subcommands of the ninatune executable. Each command file registers itself with a
// static CommandRegistration, so adding a command touches no other file:
//
//   const CommandRegistration kRegistration{"simulate", &RegisterSimulate};
//
// A register function adds the subcommand to the CLI11 app and returns the function that
// runs it once the command line is parsed; a run returns the process exit code (DESIGN.md
// section 9: 0 ok, 1 failure, 2 bad usage or input, 3 a violated bound). Bad input is thrown
// as core::InputError and mapped to 2 by main().
#pragma once

#include <functional>
#include <map>
#include <string>

namespace CLI {
class App;
}

namespace ninatune::app {

using CommandRunner = std::function<int()>;
using CommandRegistrar = CommandRunner (*)(CLI::App&);

// Name -> register function, sorted by name (the help lists commands in that order).
std::map<std::string, CommandRegistrar>& CommandRegistry();

struct CommandRegistration {
  CommandRegistration(const char* name, CommandRegistrar registrar) {
    CommandRegistry()[name] = registrar;
  }
};

}  // namespace ninatune::app
