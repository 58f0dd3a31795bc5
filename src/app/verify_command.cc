// ninatune verify --plant P.yaml --gains G.yaml [--problem P.yaml] [--sample-time T]
//                 [--json R.json] [--threads N]
//
// Checks gains against Theorem 2 on a scenario set (the problem's, else the plant's default
// set) and runs them as a sampled controller at the deployment T_c (--sample-time, else the
// gains' sample_time, else the sampled check is skipped and the output says so); see
// tuners/verification.h. Prints per subsystem K, K_min, margin G, W_s, F_s, the ultimate
// bound on |xi| and the largest |xi| seen after t_M1. Exit 0 when everything holds, 3 when
// any condition fails (each reason printed).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "src/app/commands.h"
#include "src/app/evaluator.h"
#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/gains_file.h"
#include "tuners/batch_evaluator.h"
#include "tuners/verification.h"

namespace ninatune::app {
namespace {

constexpr int kExitBoundViolated = 3;

struct VerifyArguments {
  std::string plant, gains, problem, json;
  double sample_time = 0.0;
  int threads = 0;
};

int RunVerify(const VerifyArguments& args) {
  const io::GainsFile gains = io::LoadGainsFile(args.gains);
  const tuners::TuningProblem problem =
      args.problem.empty() ? tuners::DefaultVerificationProblem(args.plant, gains)
                           : tuners::LoadTuningProblem(args.problem, args.plant);
  if (gains.controller.num_joints() != models::NumJoints(problem.plant)) {
    throw core::InputError(args.gains, 0, "controller.subsystems",
                           fmt::format("the plant {} has {} joint(s), the gains give {}",
                                       args.plant, models::NumJoints(problem.plant),
                                       gains.controller.num_joints()));
  }
  const auto evaluator = MakeEvaluator(args.threads);
  std::optional<double> tc;
  if (args.sample_time > 0.0) tc = args.sample_time;
  const tuners::VerificationReport r =
      tuners::VerifyGains(problem, gains.controller, tc, *evaluator);

  fmt::print("verify {} on {} ({} scenario(s), {}; required relative margin {:g})\n", args.gains,
             args.plant, problem.scenarios.size(), problem.source, r.required_margin);
  fmt::print("{:<9} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>6}\n",
             "subsystem", "K", "K_min", "margin G", "W_s", "F_s", "|xi| bound", "max|xi|",
             "max|xi| Tc", "holds");
  for (const tuners::SubsystemVerification& v : r.subsystems) {
    fmt::print("{:<9} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11} {:>6}\n",
               v.name, v.theorem2.k, v.theorem2.k_min, v.theorem2.margin,
               v.theorem2.bounds.alternating, v.theorem2.bounds.steady,
               v.theorem2.ultimate_xi_bound, v.max_abs_xi,
               r.sampled_checked ? fmt::format("{:.5g}", v.max_abs_xi_sampled) : std::string("-"),
               v.theorem2.holds ? "yes" : "NO");
  }
  fmt::print("\n{:<28} {:<24} {:<14} {:>16}\n", "scenario", "mode", "status", "max|e| load deg");
  for (const tuners::ScenarioVerification& s : r.scenarios) {
    fmt::print("{:<28} {:<24} {:<14} {:>16.4g}\n", s.scenario, s.mode, s.status,
               s.max_abs_load_error_deg);
  }
  if (!r.sampled_checked) fmt::print("\nsampled check: skipped ({})\n", r.sampled_note);
  if (!args.json.empty()) io::WriteFileAtomically(args.json, tuners::VerificationJson(r));
  if (!r.holds) {
    fmt::print("\nverify: FAILED\n");
    for (const std::string& reason : r.reasons) fmt::print("  - {}\n", reason);
    return kExitBoundViolated;
  }
  fmt::print("\nverify: every condition holds\n");
  return 0;
}

CommandRunner RegisterVerify(CLI::App& app) {
  auto args = std::make_shared<VerifyArguments>();
  CLI::App* cmd = app.add_subcommand("verify", "Check gains against Theorem 2 and sampled at T_c");
  cmd->add_option("--plant", args->plant, "Plant file (YAML)")->required();
  cmd->add_option("--gains", args->gains, "Gains file (YAML)")->required();
  cmd->add_option("--problem", args->problem, "Tuning problem whose scenario set to use");
  cmd->add_option("--sample-time", args->sample_time, "Deployment period T_c, s")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--json", args->json, "Write the report as JSON");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all)")
      ->check(CLI::NonNegativeNumber);
  return [args] { return RunVerify(*args); };
}

const CommandRegistration kRegistration{"verify", &RegisterVerify};

}  // namespace
}  // namespace ninatune::app
