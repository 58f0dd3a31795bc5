// Tuner benchmarks (DESIGN.md section 10): evaluations per second of `ninatune tune` at 1 and
// 2 threads on configs/tune/two_link.yaml and their ratio (target >= 1.8x on 2 cores), and
// the wall time of the shipped rig problem (target: under 2 minutes on 2 cores).
//
// These benchmarks run the ninatune executable as a user would and read the figures it
// prints ("search: X s, Y evaluations/s at P process(es) x N thread(s)"), so they measure the
// whole command.
// The executable is $NINATUNE_BINARY, else <source>/build/src/app/ninatune.
//
//   build/tests/ninatune_bench --benchmark_filter='Tune'
//   build/tests/ninatune_bench --benchmark_filter='Scaling'   # threads vs MPI ranks
//   build/tests/ninatune_bench --benchmark_filter='TwoLinkSeed5'  # 13 evaluations vs one simulation
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/simulation/simulator.h"

namespace {

std::string Binary() {
  const char* env = std::getenv("NINATUNE_BINARY");
  return env != nullptr ? env : std::string(NINATUNE_SOURCE_DIR) + "/build/src/app/ninatune";
}

struct TuneFigures {
  bool ok = false;
  double search_seconds = 0.0;
  double evaluations_per_second = 0.0;
  double wall_seconds = 0.0;
  std::string output;
};

// `launcher`: "" (one process) or an MPI launch prefix ("mpirun ... -np 2 "); `extra`:
// more arguments (" --seed 5").
TuneFigures RunTune(const std::string& problem, int threads, int max_evals,
                    const std::string& launcher = "", const std::string& extra = "") {
  const auto dir = std::filesystem::temp_directory_path() / "ninatune_tuner_bench";
  std::filesystem::create_directories(dir);
  std::string command = launcher + Binary() + " tune --quiet --problem " + std::string(NINATUNE_SOURCE_DIR) +
                        "/" + problem + " --threads " + std::to_string(threads) + " --force --out " +
                        (dir / "gains.yaml").string();
  if (max_evals > 0) command += " --max-evals " + std::to_string(max_evals);
  command += extra;
  TuneFigures f;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return f;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) f.output += buffer.data();
  pclose(pipe);
  std::smatch m;
  if (std::regex_search(f.output, m, std::regex(R"(search: ([0-9.]+) s, ([0-9.]+) evaluations/s)"))) {
    f.search_seconds = std::stod(m[1]);
    f.evaluations_per_second = std::stod(m[2]);
    f.ok = true;
  }
  if (std::regex_search(f.output, m, std::regex(R"(simulations in ([0-9.]+) s)"))) {
    f.wall_seconds = std::stod(m[1]);
  }
  return f;
}

// 16 evaluations: the start, the 12 Latin-hypercube points (one batch of 72 simulations)
// and 3 ISRES evaluations (batches of 6 simulations, one per scenario).
void BM_TuneTwoLinkEvaluationsPerSecond(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  TuneFigures f;
  for (auto _ : state) {
    f = RunTune("configs/tune/two_link.yaml", threads, 16);
    if (!f.ok) {
      state.SkipWithError(("tune failed: " + f.output).c_str());
      return;
    }
    state.SetIterationTime(f.search_seconds);
  }
  state.counters["evals_per_s"] = f.evaluations_per_second;
}
BENCHMARK(BM_TuneTwoLinkEvaluationsPerSecond)
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// Both thread counts back to back, and the ratio.
void BM_TuneTwoLinkThreadSpeedup(benchmark::State& state) {
  TuneFigures one, two;
  for (auto _ : state) {
    one = RunTune("configs/tune/two_link.yaml", 1, 16);
    two = RunTune("configs/tune/two_link.yaml", 2, 16);
    if (!one.ok || !two.ok) {
      state.SkipWithError("tune failed");
      return;
    }
    state.SetIterationTime(one.search_seconds + two.search_seconds);
  }
  state.counters["evals_per_s_1"] = one.evaluations_per_second;
  state.counters["evals_per_s_2"] = two.evaluations_per_second;
  state.counters["speedup"] = two.evaluations_per_second / one.evaluations_per_second;
}
BENCHMARK(BM_TuneTwoLinkThreadSpeedup)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// The shipped rig problem with its own budget, at 2 threads.
void BM_TuneRigProblemWallTime(benchmark::State& state) {
  TuneFigures f;
  for (auto _ : state) {
    f = RunTune("configs/tune/rig.yaml", 2, 0);
    if (!f.ok) {
      state.SkipWithError("tune failed");
      return;
    }
    state.SetIterationTime(f.wall_seconds);
  }
  state.counters["search_s"] = f.search_seconds;
  state.counters["evals_per_s"] = f.evaluations_per_second;
}
BENCHMARK(BM_TuneRigProblemWallTime)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// Side by side in one run (reports/scaling/README.md): 1 process x 1 thread, 1 process x 2
// threads, 2 MPI ranks x 1 thread, the same 16 evaluations of the two-link problem. The
// figure is the search's evaluations per second (the executable's own count; MPI start-up
// is outside it), and the two speedups over 1 x 1.
void BM_TuneScalingThreadsVsRanks(benchmark::State& state) {
  const std::string mpirun =
      "mpirun --allow-run-as-root --oversubscribe --mca btl self,vader -np 2 ";
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) {
    state.SkipWithError("mpirun is not installed");
    return;
  }
  TuneFigures serial, threads, ranks;
  for (auto _ : state) {
    serial = RunTune("configs/tune/two_link.yaml", 1, 16);
    threads = RunTune("configs/tune/two_link.yaml", 2, 16);
    ranks = RunTune("configs/tune/two_link.yaml", 1, 16, mpirun);
    if (!serial.ok || !threads.ok || !ranks.ok) {
      state.SkipWithError(("tune failed: " + ranks.output).c_str());
      return;
    }
    state.SetIterationTime(serial.search_seconds + threads.search_seconds + ranks.search_seconds);
  }
  state.counters["evals_per_s_1x1"] = serial.evaluations_per_second;
  state.counters["evals_per_s_1x2"] = threads.evaluations_per_second;
  state.counters["evals_per_s_2x1"] = ranks.evaluations_per_second;
  state.counters["speedup_threads"] = threads.evaluations_per_second / serial.evaluations_per_second;
  state.counters["speedup_ranks"] = ranks.evaluations_per_second / serial.evaluations_per_second;
  state.counters["s_per_eval_1x1"] = 1.0 / serial.evaluations_per_second;
}
BENCHMARK(BM_TuneScalingThreadsVsRanks)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

// Every number of a JSON array field (`"key":[a,b,...]`) over all lines of a history file.
std::vector<double> HistoryNumbers(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::vector<double> values;
  const std::regex field("\"" + key + "\":\\[([^\\]]*)\\]");
  const std::regex number(R"([-+0-9.eE]+)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, field)) continue;
    const std::string list = m[1];
    for (std::sregex_iterator it(list.begin(), list.end(), number), end; it != end; ++it) {
      values.push_back(std::stod(it->str()));
    }
  }
  return values;
}

// One 10 s Section 6 simulation, Table 2 gains, continuous CVODE, trace recorded (the unit of
// the benchmark's targets); returns its wall seconds and steps.
std::pair<double, long> Table2Simulation() {
  const std::string root = NINATUNE_SOURCE_DIR;
  static const auto plant = ninatune::io::FlexiblePlantOrThrow(
      ninatune::io::LoadPlantFile(root + "/configs/plants/two_link_table1.yaml"), "two_link_table1.yaml");
  static const auto gains = ninatune::io::LoadGainsFile(root + "/configs/gains/two_link_table2.yaml").controller;
  static const auto scenario = ninatune::io::LoadScenarioFile(root + "/configs/scenarios/section6_sinusoid.yaml");
  const ninatune::simulation::SimulationResult r =
      ninatune::simulation::Simulate(plant, gains, scenario, ninatune::simulation::SimulationOptions{});
  return {r.wall_seconds, r.counters.steps};
}

// The benchmark's tuning run: `tune --problem configs/tune/two_link.yaml --max-evals 13 --seed 5
// --threads 2` (the start and the 12 Latin-hypercube points, 78 simulations of 6 s) against
// one 10 s Table-2 simulation, side by side: the simulation runs 5 times before and 5 times
// after the tuning and its median is the unit. `ratio` is the tuning's simulations wall time
// (what the executable prints) over that unit (target <= 60); `worst_sim_ratio` the slowest
// simulation of the history over it (target <= 10); `worst_steps_ratio` the same in
// integrator steps, which the machine's load does not move.
void BM_TuneTwoLinkSeed5Over13Evaluations(benchmark::State& state) {
  TuneFigures f;
  std::vector<double> unit;
  long unit_steps = 0;
  for (auto _ : state) {
    for (int i = 0; i < 5; ++i) unit.push_back(Table2Simulation().first);
    f = RunTune("configs/tune/two_link.yaml", 2, 13, "", " --seed 5");
    for (int i = 0; i < 5; ++i) {
      const auto [seconds, steps] = Table2Simulation();
      unit.push_back(seconds);
      unit_steps = steps;
    }
    if (!f.ok) {
      state.SkipWithError(("tune failed: " + f.output).c_str());
      return;
    }
    state.SetIterationTime(f.wall_seconds);
  }
  std::sort(unit.begin(), unit.end());
  const double median = 0.5 * (unit[4] + unit[5]);
  const std::string history = (std::filesystem::temp_directory_path() / "ninatune_tuner_bench" /
                               "gains.yaml.history.jsonl").string();
  const std::vector<double> walls = HistoryNumbers(history, "wall_seconds");
  const std::vector<double> steps = HistoryNumbers(history, "steps");
  if (walls.empty() || steps.empty()) {
    state.SkipWithError("no per-simulation counters in the history");
    return;
  }
  state.counters["table2_ms"] = 1e3 * median;
  state.counters["table2_steps"] = static_cast<double>(unit_steps);
  state.counters["simulations"] = static_cast<double>(walls.size());
  state.counters["ratio"] = f.wall_seconds / median;
  state.counters["worst_sim_ratio"] = *std::max_element(walls.begin(), walls.end()) / median;
  state.counters["worst_steps_ratio"] = *std::max_element(steps.begin(), steps.end()) / unit_steps;
  double total_steps = 0.0;
  for (double s : steps) total_steps += s;
  state.counters["total_steps"] = total_steps;
}
BENCHMARK(BM_TuneTwoLinkSeed5Over13Evaluations)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
