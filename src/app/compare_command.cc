// ninatune compare --config C.yaml --out DIR [--no-figures]
//
// Runs every controller of a comparison config (paper Section 6: NINA vs FT-SMC vs RBFN) on
// the same plant and scenario and writes, per controller, DIR/<controller>/metrics.json and
// trace.csv, and beside them DIR/table3.md (SSP, CTP per joint and side, like the paper's
// Table 3), DIR/table4.md (SSE, CTE, like Table 4), DIR/effort.md (peak torque and torque
// total variation per second: the chattering of Figure 7), DIR/compare.json (what ran) and
// the figures (reports/plot_compare.py, matplotlib). When every reference is a step, also
// DIR/step.md (rise/settling/overshoot, disturbance recovery, holding error: Figure 8). With
// a sweep, every run is repeated per value under DIR/<controller>/<parameter>_<value>/ and
// DIR/sweep.md tabulates them (Figures 9-10). Exit 1 if any run ends early (all files are
// still written), 2 on bad input.
//
// One comparison's files are replaced together (io::AtomicFileSet): every controller's
// trace.csv and metrics.json, the tables and compare.json are written to fsynced temporaries
// beside their destinations as they are computed, and renamed only when the last one was
// written. A failure on the way (the name of a table taken by a directory, a full disk)
// leaves every file of the earlier comparison as it was, byte for byte, and no temporary;
// exit 2 for a bad location, 1 otherwise. The commit holds the lock of every directory it
// renames into (io/directory_lock.h: a flock on DIR and on each DIR/<controller> itself),
// so two comparisons into one DIR leave one comparison's complete set. SIGINT, SIGTERM and
// SIGHUP stop the comparison before its next simulation (the temporaries removed, nothing
// replaced) or, during the commit, take effect after it. Every run directory (each sweep
// value's too) is checked before the first simulation; those the comparison creates are
// created, and removed again when it fails and they are still empty, under DIR's lock
// (io::CreatedDirectories), so that two comparisons into a new DIR cannot remove a
// directory from under each other. The figures are drawn after the commit from the
// committed files, outside the set.
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <system_error>

#include "src/app/commands.h"
#include "src/app/exit_codes.h"
#include "src/app/output_directory.h"
#include "src/app/path_collision.h"
#include "src/core/input_error.h"
#include "src/core/time_grid.h"
#include "src/io/atomic_file.h"
#include "src/io/compare_file.h"
#include "src/io/directory_lock.h"
#include "src/io/gains_file.h"
#include "src/io/metrics_json.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/io/trace_csv.h"
#include "src/io/yaml_reader.h"
#include "src/metrics/step_metrics.h"
#include "src/metrics/tracking_metrics.h"
#include "src/simulation/simulator.h"

namespace ninatune::app {
namespace {

namespace fs = std::filesystem;
using controllers::SubsystemSide;
constexpr double kDeg = 180.0 / std::numbers::pi;

struct CompareArguments {
  std::string config, out;
  bool no_figures = false;
};

struct RunResult {
  std::string controller;
  std::string directory;  // relative to DIR
  double sweep_value = 0.0;
  simulation::SimulationResult simulation;
  metrics::TraceMetrics metrics;
};

std::string Band(std::pair<double, double> band, int digits) {
  return fmt::format("{:.{}f} ~ {:.{}f}", band.first, digits, band.second, digits);
}

// Table 3 / Table 4 layout: rows side x controller, columns joint bands, joint times, average.
// Which of the paper's two tables: tracking (Table 3: SSP, CTP) or estimation (Table 4: SSE, CTE).
enum class SideTableKind { kTracking, kEstimation };

std::string SideTable(const std::vector<RunResult>& runs, int joints, SideTableKind kind) {
  const bool estimation = kind == SideTableKind::kEstimation;
  std::string out = estimation ? "| side | controller |" : "| side | controller |";
  for (int j = 1; j <= joints; ++j) out += fmt::format(" {} joint {} |", estimation ? "SSE (N m)" : "SSP (deg)", j);
  for (int j = 1; j <= joints; ++j) out += fmt::format(" {} joint {} (s) |", estimation ? "CTE" : "CTP", j);
  out += " average (s) |\n|---|---|";
  for (int k = 0; k < 2 * joints + 1; ++k) out += "---|";
  out += "\n";
  for (const SubsystemSide side : controllers::kSubsystemSides) {
    for (const RunResult& run : runs) {
      out += fmt::format("| {} | {} |", side == SubsystemSide::kMotor ? "motor" : "link",
                         run.controller);
      double sum = 0.0;
      std::string times;
      for (int j = 0; j < joints; ++j) {
        const auto it = run.metrics.subsystems.find(controllers::SubsystemName(side, j));
        if (it == run.metrics.subsystems.end()) {
          out += " - |";
          times += " - |";
          continue;
        }
        const metrics::SubsystemMetrics& m = it->second;
        out += " " + (estimation ? Band(m.sse, 3) : Band(m.ssp_deg, 3)) + " |";
        const double t = estimation ? m.cte_s : m.ctp_s;
        times += fmt::format(" {:.2f} |", t);
        sum += t;
      }
      out += times + fmt::format(" {:.2f} |\n", sum / joints);
    }
  }
  return out;
}

std::string EffortTable(const std::vector<RunResult>& runs, int joints) {
  std::string out =
      "| controller | subsystem | peak abs(tau) (N m) | torque total variation (N m/s) | "
      "saturated (s) |\n|---|---|---|---|---|\n";
  for (const RunResult& run : runs) {
    for (int j = 0; j < joints; ++j) {
      for (const SubsystemSide side : controllers::kSubsystemSides) {
        const std::string name = controllers::SubsystemName(side, j);
        const auto it = run.metrics.subsystems.find(name);
        if (it == run.metrics.subsystems.end()) continue;
        out += fmt::format("| {} | {} | {:.4g} | {:.4g} | {:.3f} |\n", run.controller, name,
                           it->second.peak_tau, it->second.tau_tv_per_s, it->second.saturated_s);
      }
    }
  }
  return out;
}

std::string Seconds(double v) { return std::isnan(v) ? std::string("not reached") : fmt::format("{:.3f}", v); }

std::string StepTable(const std::vector<RunResult>& runs, const simulation::Scenario& scenario,
                      double tolerance_deg) {
  const std::vector<double> edges = metrics::DisturbanceEdges(scenario);
  std::string out = "| controller | joint | rise (s) | settling 2 % (s) | overshoot (%) | holding max abs(e) before the first disturbance (deg) |";
  for (double edge : edges) out += fmt::format(" recovery after {:g} s (s) |", edge);
  out += "\n|---|---|---|---|---|---|";
  for (std::size_t k = 0; k < edges.size(); ++k) out += "---|";
  out += "\n";
  for (const RunResult& run : runs) {
    for (std::size_t j = 0; j < scenario.reference.size(); ++j) {
      const std::optional<metrics::DisturbanceStepResponse> r = metrics::ComputeDisturbanceStepResponse(
          run.simulation.trace, scenario, static_cast<int>(j), tolerance_deg / kDeg);
      if (!r) continue;
      const metrics::StepMetrics& s = r->step;
      out += fmt::format("| {} | {} | {} | {} | {:.2f} | {:.3g} |", run.controller, j + 1, Seconds(s.rise_time_s),
                         Seconds(s.settling_time_s), s.overshoot_percent, r->holding_error * kDeg);
      for (const double recovery : r->recovery_times) out += " " + Seconds(recovery) + " |";
      out += "\n";
    }
  }
  out += fmt::format("\nRecovery: time after each disturbance edge until abs(e) stays within {:g} deg "
                     "(until the next edge or the end).\n", tolerance_deg);
  return out;
}

std::string SweepTable(const std::vector<RunResult>& runs, const std::string& parameter, int joints) {
  std::string out = fmt::format("| {} | controller | status |", parameter);
  for (int j = 1; j <= joints; ++j) out += fmt::format(" link SSP j{} (deg) | link CTP j{} (s) |", j, j);
  for (int j = 1; j <= joints; ++j) out += fmt::format(" motor SSP j{} (deg) |", j);
  for (int j = 1; j <= joints; ++j) out += fmt::format(" link SSE j{} (N m) |", j);
  out += "\n|---|---|---|";
  for (int k = 0; k < 4 * joints; ++k) out += "---|";
  out += "\n";
  for (const RunResult& run : runs) {
    out += fmt::format("| {:g} | {} | {} |", run.sweep_value, run.controller, run.metrics.status);
    auto get = [&](SubsystemSide side, int j) -> const metrics::SubsystemMetrics* {
      const auto it = run.metrics.subsystems.find(controllers::SubsystemName(side, j));
      return it == run.metrics.subsystems.end() ? nullptr : &it->second;
    };
    for (int j = 0; j < joints; ++j) {
      const auto* m = get(SubsystemSide::kLoad, j);
      out += m ? fmt::format(" {} | {:.2f} |", Band(m->ssp_deg, 3), m->ctp_s) : std::string(" - | - |");
    }
    for (int j = 0; j < joints; ++j) {
      const auto* m = get(SubsystemSide::kMotor, j);
      out += m ? " " + Band(m->ssp_deg, 3) + " |" : std::string(" - |");
    }
    for (int j = 0; j < joints; ++j) {
      const auto* m = get(SubsystemSide::kLoad, j);
      out += m ? " " + Band(m->sse, 3) + " |" : std::string(" - |");
    }
    out += "\n";
  }
  return out;
}

// Where reports/plot_compare.py lives: $NINATUNE_REPORTS_DIR, else the source tree.
std::string PlotScript() {
  if (const char* dir = std::getenv("NINATUNE_REPORTS_DIR")) return std::string(dir) + "/plot_compare.py";
  return std::string(NINATUNE_SOURCE_DIR) + "/reports/plot_compare.py";
}

// The directory (relative to DIR) of a controller's run: DIR/<controller>, or with a sweep
// DIR/<controller>/<parameter>_<value> for each value.
std::string RunDirectory(const io::CompareConfig& config, const std::string& controller,
                         double value) {
  return config.sweep
             ? controller + "/" + io::SweepDirectoryName(config.sweep->parameter, value)
             : controller;
}

// The values a comparison runs every controller at: the sweep's, or one (0, unused).
std::vector<double> RunValues(const io::CompareConfig& config) {
  return config.sweep ? config.sweep->values : std::vector<double>{0.0};
}

// A run's directory DIR/`directory` that would fail its files after the work: a name too
// long for the file system (io::CheckTargetName, on both its files), a file (or a FIFO, ...)
// where it or a directory above it goes, a directory or non-regular file at its trace.csv or
// metrics.json, or, where it is still to be created, a nearest existing directory that is
// not writable. Exit 2 naming the path before the first simulation.
void CheckRunDirectory(const fs::path& out, const std::string& directory,
                       const std::string& controller) {
  // --out's own path first, so that a limit it breaks is not blamed on the name; then both
  // files of the run (metrics.json, the longer name, decides the path's length).
  io::CheckTargetName((out / "metrics.json").string(), "--out");
  for (const char* name : {"trace.csv", "metrics.json"}) {
    io::CheckTargetName((out / directory / name).string(), "compare.controllers.name");
  }
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return;  // DIR itself: PrepareOutputDirectory
  fs::path existing = out;
  for (const fs::path& part : fs::path(directory)) {
    const fs::path next = existing / part;
    const fs::file_status status = fs::status(next, ec);
    if (!fs::exists(status)) break;
    if (!fs::is_directory(status)) {
      throw core::InputError(next.string(), 0, "--out",
                             fmt::format("expected a directory of the '{}' controller's runs, "
                                         "found something that is not a directory; move it "
                                         "away or choose another --out",
                                         controller));
    }
    existing = next;
  }
  if (existing == out / directory) {
    for (const char* name : {"trace.csv", "metrics.json"}) {
      CheckOutputFile((existing / name).string(), "--out");  // not a directory, writable
    }
  } else if (::faccessat(AT_FDCWD, existing.c_str(), W_OK | X_OK, AT_EACCESS) != 0) {
    const int error = errno;  // before the calls below can change it
    throw core::InputError((out / directory).string(), 0, "--out",
                           fmt::format("cannot create the directory: '{}' is not writable ({})",
                                       existing.string(),
                                       std::generic_category().message(error)));
  }
}

// Before any simulation: the time grid against the scenario (core/time_grid.h), no output
// equal to an input (path_collision.h; a run directory may not hold an input either) and
// every run directory, each sweep value's too, where its files can be written.
void CheckCompareBeforeWork(const std::string& config_path, const io::CompareConfig& config,
                            const simulation::Scenario& scenario, const fs::path& out) {
  if (config.options.mode == simulation::ControlMode::kSampled) {
    if (const std::string p = core::PeriodProblem(config.options.sample_time, scenario.duration,
                                                  core::GridKind::kSteps, "sample time");
        !p.empty()) {
      throw core::InputError(config_path, 0, "compare.sample_time", p);
    }
  }
  if (config.options.integrator.kind == simulation::IntegratorKind::kRk4) {
    if (const std::string p = core::PeriodProblem(config.options.integrator.rk4_step,
                                                  scenario.duration, core::GridKind::kSteps,
                                                  "RK4 step");
        !p.empty()) {
      throw core::InputError(config_path, 0, "compare.integrator.rk4_step", p);
    }
  }
  std::vector<NamedPath> inputs = {{"--config", config_path}, {"compare.plant", config.plant_path},
                                   {"compare.scenario", config.scenario_path}};
  std::vector<NamedPath> files, trees;
  for (const char* name : {"table3.md", "table4.md", "effort.md", "step.md", "sweep.md", "compare.json"}) {
    files.push_back({"--out", (out / name).string()});
  }
  for (const io::CompareRun& run : config.controllers) {
    inputs.push_back({"compare.controllers.gains", run.gains_path});
    trees.push_back({"--out", (out / run.name).string()});
    for (const double value : RunValues(config)) {
      CheckRunDirectory(out, RunDirectory(config, run.name, value), run.name);
    }
  }
  CheckNoPathCollisions(inputs, files, trees);
}

// Stages DIR's tables and the manifest compare.json (the figure script's index of the runs).
void StageTablesAndManifest(const std::string& config_path, const io::CompareConfig& config,
                            const simulation::Scenario& scenario,
                            const std::vector<RunResult>& runs, int joints, const fs::path& out,
                            io::AtomicFileSet* set) {
  const std::string header = fmt::format("<!-- ninatune compare --config {} -->\n", config_path);
  if (!config.sweep) {
    set->Stage((out / "table3.md").string(),
               header + "# Tracking performance (like the paper's Table 3)\n\n" +
                   SideTable(runs, joints, SideTableKind::kTracking));
    set->Stage((out / "table4.md").string(),
               header + "# Nonlinearity estimation (like the paper's Table 4)\n\n" +
                   SideTable(runs, joints, SideTableKind::kEstimation));
    set->Stage((out / "effort.md").string(),
               header + "# Control effort (Figure 7: chattering)\n\n" + EffortTable(runs, joints));
    const bool steps = std::all_of(
        scenario.reference.begin(), scenario.reference.end(),
        [](const auto& r) { return std::holds_alternative<controllers::StepReference>(r.shape); });
    if (steps) {
      set->Stage((out / "step.md").string(),
                 header + "# Step response and disturbance recovery (like Figure 8)\n\n" +
                     StepTable(runs, scenario, config.recovery_tolerance_deg));
    }
  } else {
    set->Stage((out / "sweep.md").string(),
               header + fmt::format("# Sweep of {}\n\n", config.sweep->parameter) +
                   SweepTable(runs, config.sweep->parameter, joints));
  }
  // The manifest the figure script reads.
  std::string manifest =
      "{\n" +
      fmt::format("  \"name\": \"{}\",\n  \"joints\": {},\n  \"sweep\": {},\n  \"runs\": [\n",
                  config.name, joints,
                  config.sweep ? "\"" + config.sweep->parameter + "\"" : std::string("null"));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    manifest += fmt::format(
        "    {{\"controller\": \"{}\", \"directory\": \"{}\", \"value\": {}, \"status\": "
        "\"{}\"}}{}\n",
        runs[i].controller, runs[i].directory, io::FormatDouble(runs[i].sweep_value),
        runs[i].metrics.status, i + 1 < runs.size() ? "," : "");
  }
  manifest += "  ]\n}\n";
  set->Stage((out / "compare.json").string(), manifest);
}

// Simulates every controller (per sweep value) and stages its trace.csv and metrics.json in
// `set`, creating the directories they go into (recorded in *created, io/directory_lock.h);
// clears *all_ok when a run ends early. Throws when a termination signal is deferred.
std::vector<RunResult> SimulateAndStage(const io::CompareConfig& config,
                                        const models::FlexiblePlant& plant,
                                        const simulation::Scenario& scenario,
                                        const std::vector<io::GainsFile>& gains,
                                        const fs::path& out,
                                        const io::DeferredTerminationSignals& deferred,
                                        io::AtomicFileSet* set,
                                        io::CreatedDirectories* created, bool* all_ok) {
  std::vector<RunResult> runs;
  metrics::MetricsOptions metric_options;
  metric_options.steady_state_start = scenario.steady_state_start;
  metric_options.estimation_steady_start = scenario.estimation_steady_start;
  for (const double value : RunValues(config)) {
    simulation::Scenario s = scenario;
    if (config.sweep) io::ApplySweepValue(config.sweep->parameter, value, &s);
    for (std::size_t c = 0; c < config.controllers.size(); ++c) {
      RunResult run;
      run.controller = config.controllers[c].name;
      run.sweep_value = value;
      run.directory = RunDirectory(config, run.controller, value);
      if (deferred.pending()) {
        fmt::print(stderr, "compare: interrupted before {}; nothing in {} was replaced\n",
                   run.controller, out.string());
        throw std::runtime_error("compare interrupted by a termination signal");
      }
      fmt::print(stderr, "compare: {} {}...\n", run.controller,
                 config.sweep ? fmt::format("({} = {:g})", config.sweep->parameter, value) : std::string());
      run.simulation = simulation::Simulate(plant, gains[c].controller, s, config.options);
      run.metrics = metrics::ComputeTraceMetrics(run.simulation.trace, metric_options,
                                                 controllers::ControllerTypeName(gains[c].controller.type),
                                                 s.name, simulation::StatusName(run.simulation.status));
      if (run.simulation.status != simulation::SimulationStatus::kOk) {
        *all_ok = false;
        fmt::print(stderr, "compare: {} ended early: {}: {}\n", run.controller,
                   simulation::StatusName(run.simulation.status), run.simulation.message);
      }
      // Staged from these strings, not copies of them (a sweep's traces can be large).
      const std::string trace = io::FormatTraceCsv(run.simulation.trace);
      const std::string metrics = io::FormatMetricsJson(run.metrics);
      created->CreateAndStage((out / run.directory).string(),
                              {{"trace.csv", trace}, {"metrics.json", metrics}}, set);
      fmt::print(stderr, "compare: {} done in {:.2f} s ({})\n", run.controller, run.simulation.wall_seconds,
                 run.metrics.status);
      // Keep only what the tables need beyond the files (traces of sweeps can be large).
      if (config.sweep) run.simulation.trace = simulation::Trace{};
      runs.push_back(std::move(run));
    }
  }

  return runs;
}

int RunCompare(const CompareArguments& args) {
  const io::CompareConfig config = io::LoadCompareFile(args.config);
  const io::PlantFile plant_file = io::LoadPlantFile(config.plant_path);
  const models::FlexiblePlant plant = io::FlexiblePlantOrThrow(plant_file, config.plant_path);
  const simulation::Scenario scenario = io::LoadScenarioFile(config.scenario_path);
  io::CheckScenarioFitsPlant(scenario, plant, config.scenario_path);
  const int joints = models::NumJoints(plant);
  std::vector<io::GainsFile> gains;
  for (const io::CompareRun& run : config.controllers) {
    gains.push_back(io::LoadGainsFile(run.gains_path));
    if (gains.back().controller.num_joints() != joints) {
      throw core::InputError(run.gains_path, 0, "controller.subsystems",
                             fmt::format("the plant has {} joint(s), these gains {}", joints,
                                         gains.back().controller.num_joints()));
    }
  }
  const fs::path out(args.out);
  CheckCompareBeforeWork(args.config, config, scenario, out);
  PrepareOutputDirectory(args.out, "--out");

  bool all_ok = true;
  io::CreatedDirectories created(out.string());
  {
    // Every file of the comparison is staged as it is computed and committed at the end, all
    // together (see the file comment); a termination signal meanwhile stops the comparison
    // before its next simulation, removes the temporaries and then takes its effect.
    const io::DeferredTerminationSignals deferred;
    try {
      io::AtomicFileSet set;
      const std::vector<RunResult> runs = SimulateAndStage(config, plant, scenario, gains, out,
                                                           deferred, &set, &created, &all_ok);
      StageTablesAndManifest(args.config, config, scenario, runs, joints, out, &set);
      set.Commit();
    } catch (...) {
      created.RemoveEmpty();  // the set's temporaries are gone by now
      throw;
    }
  }  // a deferred signal takes its effect here

  if (!args.no_figures) {
    const std::string command = fmt::format("/usr/bin/python3 '{}' '{}'", PlotScript(), out.string());
    if (std::system(command.c_str()) != 0) {
      fmt::print(stderr, "ninatune: figures failed ({}); the tables are written\n", command);
      return kExitFailure;
    }
  }
  for (const char* file : {"table3.md", "table4.md", "effort.md", "step.md", "sweep.md"}) {
    if (fs::exists(out / file)) fmt::print("{}\n", (out / file).string());
  }
  return all_ok ? 0 : 1;
}

CommandRunner RegisterCompare(CLI::App& app) {
  auto args = std::make_shared<CompareArguments>();
  CLI::App* cmd = app.add_subcommand("compare", "Run NINA and the baselines side by side (paper Section 6)");
  cmd->add_option("--config", args->config, "Comparison config (YAML)")->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_flag("--no-figures", args->no_figures, "Write tables and traces only");
  return [args] { return RunCompare(*args); };
}

const CommandRegistration kRegistration{"compare", &RegisterCompare};

}  // namespace
}  // namespace ninatune::app
