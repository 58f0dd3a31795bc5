// ninatune evaluate --problem P.yaml [--plant plant.yaml] --gains G.yaml [--threads N]
// ninatune evaluate --problem P.yaml [--plant plant.yaml] --stdin [--threads N]
//
// The tuner's objective as a service (tuners/search_space.h): another optimiser proposes
// gains, ninatune answers with the cost, the Theorem-2 constraints and the penalties that
// `tune` computes for them (the same controller, ApplyGainValues, and the same evaluation,
// EvaluateController, over the problem's scenario set).
//
// --gains: one gains file; its free gains are the point (a tied group must agree, the
//   problem's fixed gains must match its start gains). Prints one JSON object.
// --stdin: one request per line, {"gains": {"<name>": value, ...}} with every free variable
//   of `tune --print-space` in gain units; one answer line per request, flushed at once, in
//   order:
//     {"cost":c,"feasible":b,"in_bounds":b,"constraints":[...],"scenario_costs":[...],
//      "simulations":n,"failures":{"diverged":0,...}}
//   A bad request (not JSON, unknown or missing names, a gain <= 0) is answered with
//   {"error": "problem P: <stdin>:LINE: key: what"} and the stream goes on.
//
// Doubles are printed as the shortest decimal that reads back as the same double, so the
// cost is bit for bit the one `tune` records in its history for the same point. Every answer
// is deterministic at any --threads (the threads run the scenarios of one request).
// Exit 0 when every request was answered with an evaluation, 2 when the problem or the gains
// file is bad input (nothing printed) or any request line got an error object.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <istream>
#include <string>

#include "src/app/commands.h"
#include "src/app/evaluator.h"
#include "src/app/exit_codes.h"
#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "src/io/gains_request.h"
#include "src/io/text_file.h"
#include "tuners/search_space.h"
#include "tuners/tuner.h"
#include "tuners/tuning_problem.h"

namespace ninatune::app {
namespace {

struct EvaluateArguments {
  std::string problem, plant, gains;
  bool stdin_requests = false;
  int threads = 0;
};

std::string Evaluate(const tuners::TuningProblem& problem, const std::vector<double>& values,
                     tuners::BatchEvaluator& evaluator) {
  const controllers::ControllerConfig controller = tuners::ApplyGainValues(problem, values);
  return tuners::EvaluationJson(tuners::EvaluateController(problem, controller, evaluator),
                                tuners::InBounds(problem, values));
}

// One line of `in` into `line` (without its '\n'); false at the end of the stream. A line
// longer than `limit` is not kept: the rest of it is skipped and `too_long` set, so an endless
// stream without a newline costs the limit, not all the memory.
bool ReadBoundedLine(std::istream& in, const io::InputLimit& limit, std::string* line,
                     bool* too_long) {
  line->clear();
  *too_long = false;
  std::istream::int_type c = in.get();
  if (c == std::istream::traits_type::eof()) return false;
  for (; c != std::istream::traits_type::eof() && c != '\n'; c = in.get()) {
    if (line->size() < limit.value) {
      line->push_back(static_cast<char>(c));
    } else {
      *too_long = true;
    }
  }
  if (*too_long) line->clear();
  return true;
}

int RunEvaluate(const EvaluateArguments& args) {
  if (args.stdin_requests == !args.gains.empty()) {
    throw core::InputError("", 0, "--gains/--stdin", "expected exactly one of --gains G.yaml and --stdin");
  }
  const tuners::TuningProblem problem = tuners::LoadTuningProblem(args.problem, args.plant);
  const auto evaluator = MakeEvaluator(args.threads);
  if (!args.gains.empty()) {
    const io::GainsFile gains = io::LoadGainsFile(args.gains);
    const std::vector<double> values = tuners::FreeValuesFromGainsFile(problem, gains, args.gains);
    const std::string answer = Evaluate(problem, values, *evaluator);
    std::fputs(answer.c_str(), stdout);
    return 0;
  }
  bool any_bad = false;
  std::string line;
  bool too_long = false;
  const io::InputLimit limit = io::MaxInputBytes();
  for (int number = 1; ReadBoundedLine(std::cin, limit, &line, &too_long); ++number) {
    std::string answer;
    try {
      if (too_long) {
        throw core::InputError("<stdin>", number, "",
                               fmt::format("the request line is too long; {}", io::DescribeLimit(limit)));
      }
      const auto named = io::ParseGainsRequest(line, "<stdin>", number);
      answer = Evaluate(problem,
                        tuners::FreeValuesFromNames(problem, named, "<stdin>", number),
                        *evaluator);
    } catch (const core::InputError& e) {
      any_bad = true;
      answer = tuners::EvaluationErrorJson(fmt::format("problem {}: {}", args.problem, e.what()));
    }
    std::fputs(answer.c_str(), stdout);
    std::fflush(stdout);
  }
  return any_bad ? kExitBadInput : 0;
}

CommandRunner RegisterEvaluate(CLI::App& app) {
  auto args = std::make_shared<EvaluateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Answer gains with the tuner's cost and Theorem-2 check (for other optimisers)");
  cmd->add_option("--problem", args->problem, "Tuning problem file (YAML)")->required();
  cmd->add_option("--plant", args->plant, "Plant file (YAML); default: the problem's");
  cmd->add_option("--gains", args->gains, "Evaluate this gains file (YAML)");
  cmd->add_flag("--stdin", args->stdin_requests,
                "Read one {\"gains\": {...}} request per line, answer one JSON line each");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all)")
      ->check(CLI::NonNegativeNumber);
  return [args] { return RunEvaluate(*args); };
}

const CommandRegistration kRegistration{"evaluate", &RegisterEvaluate};

}  // namespace
}  // namespace ninatune::app
