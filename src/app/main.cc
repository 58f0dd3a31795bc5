// ninatune: from rig logs to verified, deployable NINA adaptive-controller gains.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "src/app/cli_checks.h"
#include "src/app/commands.h"
#include "src/app/evaluator.h"
#include "src/app/exit_codes.h"
#include "src/core/check.h"
#include "src/core/input_error.h"
#include "src/core/memory_policy.h"

namespace ninatune::app {

std::map<std::string, CommandRegistrar>& CommandRegistry() {
  static std::map<std::string, CommandRegistrar> registry;
  return registry;
}

}  // namespace ninatune::app

int main(int argc, char** argv) {
  // Before anything allocates or starts a thread (core/memory_policy.h says why).
  ninatune::core::KeepFreedMemoryForReuse();
  ninatune::app::ProcessGroup group(&argc, &argv);
  CLI::App app{"ninatune: identify a flexible-joint rig, tune, verify and export NINA gains"};
  app.set_version_flag("--version", std::string("ninatune ") + NINATUNE_VERSION);
  app.require_subcommand(1);
  std::map<const CLI::App*, ninatune::app::CommandRunner> runners;
  for (const auto& [name, registrar] : ninatune::app::CommandRegistry()) {
    ninatune::app::CommandRunner runner = registrar(app);
    runners[app.get_subcommand(name)] = std::move(runner);
  }
  ninatune::app::RequireDecimalIntegers(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return ninatune::app::kExitBadInput;
  }

  // Under MPI, errors of non-output ranks carry the rank (every rank may report the same).
  const std::string who =
      group.rank() == 0 ? std::string("ninatune") : fmt::format("ninatune[rank {}]", group.rank());
  int code = ninatune::app::kExitFailure;
  try {
    for (const CLI::App* sub : app.get_subcommands()) {
      if (!group.RunsHere(sub->get_name())) return 0;
      return runners.at(sub)();
    }
  } catch (const ninatune::core::InputError& e) {
    fmt::print(stderr, "{}: error: {}\n", who, e.what());
    code = ninatune::app::kExitBadInput;
  } catch (const ninatune::core::InvariantError& e) {
    fmt::print(stderr, "{}: {}\n", who, e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: {}\n", who, e.what());
  }
  // The other ranks of a distributed command may be waiting for this one.
  group.AbortOthers(code);
  return code;
}
