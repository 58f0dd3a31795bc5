// ninatune verify --plant P.yaml --gains G.yaml [--problem X.yaml] [--sample-time T]
//                 [--samples M [--seed S]] [--json R.json] [--threads N]
//                 [--sample-rate auto|on|off]
//
// Checks gains against Theorem 2 on a scenario set (the problem's, else the plant's default
// set) and runs them as a sampled controller at the deployment T_c (--sample-time, else the
// gains' sample_time, else the sampled check is skipped and the output says so); see
// tuners/verification.h. Prints per subsystem K, K_min, margin G, W_s, F_s, the ultimate
// bound on |xi| and the largest |xi| seen after t_M1.
//
// It also searches the slowest safe sample rate (tuners/sample_rate.h): the largest T_c at
// which the sampled loop still finishes every scenario of the set with |xi| inside the
// Theorem-2 bound, by bracketing and bisection in log T_c to 5 % (`max_safe_sample_time`
// in --json, with the trials), and its ratio to the deployment T_c. It informs; the exit
// code does not depend on it (the sampled check at T_c does). --sample-rate auto (default)
// searches when a deployment T_c is known (--sample-time or the gains' sample_time), down to
// T_c / 16; `on` searches down to 1 us, also for continuous-only gains (slow: minutes per
// trial at microsecond periods), `off` never.
//
// --samples M (>= 1) adds a Monte Carlo verification: M plants drawn from the plant file's
// `covariance` (seed --seed, default 1; sample i depends only on the seed and i, so M = 10
// checks the first 10 plants of M = 100), each run on the base scenario set with the same
// checks and its own W_s, F_s. It prints how many samples hold, the failing sample indices
// with reasons, the worst relative margin G / K_min and its sample, and percentiles of
// K / K_min; the nominal plant is checked as without --samples. Progress lines go to stderr
// every 2 s (samples judged, failing so far, ETA). A plant file without covariance is bad
// input (exit 2, naming the file and `plant.covariance`). With --json the file then holds
// {holds, reasons, nominal: {...}, monte_carlo: {..., verdicts: [one per sample]}}.
//
// Exit 0 when everything holds (nominal and every sample), 3 when any condition fails (each
// reason printed), 2 for bad input. Output and files come from the output process only
// (app::IsOutputProcess), so a replicated run (MPI) prints once.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "src/app/cli_checks.h"
#include "src/app/commands.h"
#include "src/app/evaluator.h"
#include "src/app/exit_codes.h"
#include "src/app/output_directory.h"
#include "src/app/path_collision.h"
#include "src/app/sample_time_check.h"
#include "src/core/input_error.h"
#include "src/core/time_grid.h"
#include "src/io/atomic_file.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "tuners/batch_evaluator.h"
#include "tuners/plant_sampling.h"
#include "tuners/result_json.h"
#include "tuners/stability_block.h"
#include "tuners/verification.h"

namespace ninatune::app {
namespace {

constexpr int kFailingSamplesPrinted = 20;  // the rest are in the --json report

// The largest --samples: 100,000 (a verdict each), or NINATUNE_MAX_MC_SAMPLES.
double MaxMonteCarloSamples() {
  const char* text = std::getenv("NINATUNE_MAX_MC_SAMPLES");
  if (text == nullptr || *text == '\0') return 1e5;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (*end != '\0' || !(value >= 1.0)) {
    throw core::InputError("", 0, "NINATUNE_MAX_MC_SAMPLES",
                           fmt::format("expected a number >= 1, found '{}'", text));
  }
  return value;
}

struct VerifyArguments {
  std::string plant, gains, problem, json;
  double sample_time = 0.0;
  int threads = 0;
  int samples = 0;  // 0: no Monte Carlo verification
  std::uint64_t seed = 1;
  std::string sample_rate = "auto";  // a word of tuners::kSampleRateSearchNames
};

// A progress line on stderr at most every 2 s; printing only, never feeds back.
class ProgressPrinter {
 public:
  using Clock = std::chrono::steady_clock;

  void operator()(const tuners::MonteCarloProgress& p) {
    const Clock::time_point now = Clock::now();
    if (now - last_ < std::chrono::seconds(2)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = p.simulations_total > 0
                                ? static_cast<double>(p.simulations_done) /
                                      static_cast<double>(p.simulations_total)
                                : 0.0;
    const std::string eta =
        fraction > 0.0 ? fmt::format("{:.0f} s", elapsed * (1.0 - fraction) / fraction) : "-";
    fmt::print(stderr,
               "verify: {}/{} samples judged, {} failing; {}/{} simulations ({:.0f} %); {:.0f} s "
               "elapsed, ETA {}\n",
               p.samples_judged, p.samples, p.samples_failing, p.simulations_done,
               p.simulations_total, 100.0 * fraction, elapsed, eta);
    std::fflush(stderr);
  }

 private:
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = Clock::now();
};

void PrintMonteCarlo(const VerifyArguments& args, const tuners::MonteCarloReport& mc) {
  fmt::print("\nMonte Carlo: {} plant(s) drawn from the covariance of {} (seed {}), {} scenario(s) "
             "each, {}; {} batch(es)\n",
             mc.samples, args.plant, mc.seed, mc.base_scenarios.size(),
             mc.sampled_checked ? fmt::format("sampled check at T_c = {:g} s", mc.sample_time)
                                : std::string("sampled check skipped"),
             mc.batches);
  fmt::print("samples holding: {} of {}\n", mc.holding, mc.samples);
  if (mc.worst_sample >= 0) {
    fmt::print("worst relative margin G/K_min: {:.5g} (sample {}, {}); required {:g}\n",
               mc.worst_relative_margin, mc.worst_sample, mc.worst_subsystem, mc.required_margin);
  } else {
    fmt::print("worst relative margin G/K_min: unknown (no sample finished every scenario)\n");
  }
  fmt::print("{:<9} {:>8} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "K/K_min", "samples", "min",
             "p05", "median", "p95", "max");
  for (const tuners::KRatioSpread& s : mc.k_over_k_min) {
    if (s.count == 0) {
      fmt::print("{:<9} {:>8}\n", s.name, 0);
      continue;
    }
    fmt::print("{:<9} {:>8} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g}\n", s.name, s.count,
               s.min, s.p05, s.median, s.p95, s.max);
  }
  if (mc.failing.empty()) return;
  fmt::print("failing samples ({}): ", mc.failing.size());
  for (std::size_t i = 0; i < mc.failing.size(); ++i) {
    fmt::print("{}{}", i ? ", " : "", mc.failing[i]);
  }
  fmt::print("\n");
  int printed = 0;
  for (const tuners::SampleVerdict& v : mc.verdicts) {
    if (v.holds) continue;
    if (printed++ == kFailingSamplesPrinted) {
      fmt::print("  ... and {} more failing sample(s){}\n", mc.failing.size() - kFailingSamplesPrinted,
                 args.json.empty() ? " (--json lists every one)" : fmt::format(" (see {})", args.json));
      break;
    }
    for (const std::string& reason : v.reasons) fmt::print("  sample {}: {}\n", v.index, reason);
  }
}

// A stability block that no longer describes the gains (edited by hand after tune) fails
// verification: the file would otherwise carry margins its gains do not have. The reasons
// (none for a block that matches, or no block); a note on stderr for a block without hash.
std::vector<std::string> StaleBlockReasons(const io::GainsFile& gains,
                                           const std::string& gains_path) {
  std::vector<std::string> block_reasons;
  const tuners::StabilityBlockCheck block = tuners::CheckStabilityBlock(gains, gains_path);
  if (block.has_block && block.claims_holds && !block.has_hash) {
    fmt::print(stderr, "ninatune: note: the stability block of {} has no gains_hash (nothing binds "
               "it to these gains; `export` refuses it without --plant)\n", gains_path);
  }
  if (block.has_block && block.claims_holds && (!block.changes.empty() || !block.violations.empty())) {
    for (const std::string& c : block.changes) {
      block_reasons.push_back("stability block of " + gains_path + " is stale: changed " + c);
    }
    for (const std::string& v : block.violations) {
      block_reasons.push_back("stability block of " + gains_path + ": " + v);
    }
  }
  return block_reasons;
}

// The nominal verification's tables: per subsystem, per scenario, the sampled check and the
// sample-rate summary.
void PrintNominal(const VerifyArguments& args, const tuners::VerificationSet& set,
                  const tuners::VerificationReport& r) {
  fmt::print("verify {} on {} ({} scenario(s), {}; required relative margin {:g})\n", args.gains,
             args.plant, set.scenarios.size(), set.source, r.required_margin);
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
    fmt::print("{:<28} {:<24} {:<14} {:>16.4g}\n", s.scenario, s.mode,
               simulation::StatusName(s.status), s.max_abs_load_error_deg);
  }
  if (!r.sampled_checked) fmt::print("\nsampled check: skipped ({})\n", r.sampled_note);
  fmt::print("\n{}\n", r.sample_rate ? tuners::SampleRateSummary(*r.sample_rate)
                                       : std::string("slowest safe sample rate: not searched "
                                                     "(continuous-only gains; --sample-rate on "
                                                     "searches it, down to 1 us periods: slow)"));
  std::fflush(stdout);
}

// --sample-rate as the enum, parsed once (CLI11 has checked it is a word of the table).
tuners::SampleRateSearch SampleRateSearchOf(const VerifyArguments& args) {
  const auto& names = tuners::kSampleRateSearchNames;
  return static_cast<tuners::SampleRateSearch>(
      std::find(names.begin(), names.end(), args.sample_rate) - names.begin());
}

int RunVerify(const VerifyArguments& args) {
  const io::GainsFile gains = io::LoadGainsFile(args.gains);
  tuners::RequireNinaGains(gains.controller, args.gains);
  const tuners::VerificationSet set =
      args.problem.empty()
          ? tuners::DefaultVerificationSet(args.plant)
          : tuners::VerificationSetOf(tuners::LoadTuningProblem(args.problem, args.plant));
  if (gains.controller.num_joints() != models::NumJoints(set.plant)) {
    throw core::InputError(args.gains, 0, "controller.subsystems",
                           fmt::format("the plant {} has {} joint(s), the gains give {}",
                                       args.plant, models::NumJoints(set.plant),
                                       gains.controller.num_joints()));
  }
  CheckSampleTimeFits(set, args.sample_time, gains);
  const std::vector<std::string> block_reasons = StaleBlockReasons(gains, args.gains);
  // Bad input (no covariance, no directory for the report) is reported before any simulation.
  if (!args.json.empty()) CheckOutputFile(args.json, "--json");
  CheckNoPathCollisions({{"--gains", args.gains}, {"--plant", args.plant}, {"--problem", args.problem}},
                        {{"--json", args.json}});
  // Each sample is a full verification (its verdict kept for the report): 10^9 of them ended
  // in std::bad_alloc. Checked before anything is allocated.
  if (const double limit = MaxMonteCarloSamples(); args.samples > limit) {
    throw core::InputError("", 0, "--samples",
                           fmt::format("{} samples is above the limit of {:.0f} (set "
                                       "NINATUNE_MAX_MC_SAMPLES=<count> to raise it)",
                                       args.samples, limit));
  }
  std::optional<tuners::PlantSampler> sampler;
  if (args.samples > 0) sampler.emplace(io::LoadPlantFile(args.plant), args.plant, args.seed);
  const auto evaluator = MakeEvaluator(args.threads);
  const bool output = IsOutputProcess();
  std::optional<double> tc;
  if (args.sample_time > 0.0) tc = args.sample_time;
  tuners::VerificationReport r = tuners::VerifyGains(set, gains.controller, tc, *evaluator);
  if (!block_reasons.empty()) {
    r.holds = false;
    r.reasons.insert(r.reasons.end(), block_reasons.begin(), block_reasons.end());
  }
  // The slowest safe sample rate, measured against the deployment T_c when one is given.
  r.sample_rate =
      tuners::SearchSampleRate(set, gains.controller, tc, r, SampleRateSearchOf(args), *evaluator);

  if (output) PrintNominal(args, set, r);

  bool holds = r.holds;
  std::string json = tuners::VerificationJson(r);
  std::optional<tuners::MonteCarloReport> mc;
  if (sampler) {
    tuners::MonteCarloOptions options;
    options.samples = args.samples;
    options.seed = args.seed;
    options.sample_time = tc;
    ProgressPrinter progress;
    if (output) options.on_progress = [&progress](const tuners::MonteCarloProgress& p) { progress(p); };
    mc = tuners::VerifyMonteCarlo(set, *sampler, gains.controller, options, *evaluator);
    holds = holds && mc->holds;
    json = tuners::MonteCarloJson(r, *mc);
    if (output) PrintMonteCarlo(args, *mc);
  }
  if (!output) return holds ? 0 : kExitVerificationFailed;
  if (!args.json.empty()) io::WriteFileAtomically(args.json, json);
  if (!holds) {
    fmt::print("\nverify: FAILED\n");
    for (const std::string& reason : r.reasons) {
      fmt::print("  - {}{}\n", mc ? "nominal: " : "", reason);
    }
    if (mc && !mc->holds) {
      fmt::print("  - Monte Carlo: {} of {} sample(s) fail (listed above)\n", mc->failing.size(),
                 mc->samples);
    }
    return kExitVerificationFailed;
  }
  fmt::print("\nverify: every condition holds{}\n",
             mc ? fmt::format(" (nominal and {} sampled plant(s))", mc->samples) : std::string());
  return 0;
}

CommandRunner RegisterVerify(CLI::App& app) {
  auto args = std::make_shared<VerifyArguments>();
  CLI::App* cmd = app.add_subcommand("verify", "Check gains against Theorem 2 and sampled at T_c");
  cmd->add_option("--plant", args->plant, "Plant file (YAML)")->required();
  cmd->add_option("--gains", args->gains, "Gains file (YAML)")->required();
  cmd->add_option("--problem", args->problem, "Tuning problem whose scenario set to use");
  cmd->add_option("--sample-time", args->sample_time, "Deployment period T_c, s")
      ->check(FinitePositive());
  CLI::Option* samples =
      cmd->add_option("--samples", args->samples,
                      "Monte Carlo: also verify M plants drawn from the plant file's covariance")
          ->check(CLI::Validator(
              [](std::string& value) {
                return value.find_first_not_of("0123456789") == std::string::npos && value != "" &&
                               value.find_first_not_of('0') != std::string::npos
                           ? std::string()
                           : "expected a number of samples >= 1, found " + value;
              },
              "INT >= 1"));
  cmd->add_option("--seed", args->seed, "Seed of the Monte Carlo plant draws (default 1)")
      ->check(UnsignedInteger())
      ->needs(samples);
  cmd->add_option("--json", args->json, "Write the report as JSON");
  cmd->add_option("--sample-rate", args->sample_rate,
                  "Search the slowest safe sample rate: auto (when a T_c is known), on, off")
      ->check(CLI::IsMember(std::vector<std::string>(tuners::kSampleRateSearchNames.begin(),
                                                     tuners::kSampleRateSearchNames.end())));
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all)")
      ->check(CLI::NonNegativeNumber);
  return [args] { return RunVerify(*args); };
}

const CommandRegistration kRegistration{"verify", &RegisterVerify};

}  // namespace
}  // namespace ninatune::app
