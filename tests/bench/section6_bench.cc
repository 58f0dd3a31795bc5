// Benchmarks of the Section 6 closed loop (two-link arm, Table 2 gains, the 10 s sinusoid):
// CVODE continuous (difference-quotient Jacobian, the default, and the exact one), the paper's fixed-step RK4,
// and the sampled controller at T_c = 0.1 ms (plant by Dormand-Prince, the default, and by
// CVODE restarted every period). Run: build/tests/ninatune_bench
// (README "Benchmarks"). Solver counters are reported beside the times.
#include <benchmark/benchmark.h>

#include <string>

#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/simulation/simulator.h"

namespace {

using namespace ninatune;

// The RK4 step: of 1, 2, 2.5, 4, 5, 8, 10 us, 1-5 us agree with CVODE at rtol 1e-8 to
// 1e-4 degrees in every load and motor angle (1.65e-5 deg, CVODE's own error) and 8 us does
// not (1.9e-2 deg over 10 s). 4 us keeps a margin below the 5 us edge; it is the step
// SimulatorTest.Rk4AgreesWithCvodeOnSection6 checks.
constexpr double kSection6Rk4Step = 4e-6;

struct Section6 {
  models::FlexiblePlant plant;
  controllers::ControllerConfig controller;
  simulation::Scenario scenario;
};

const Section6& Setup() {
  static const Section6 setup = [] {
    const std::string root = NINATUNE_SOURCE_DIR;
    const io::PlantFile plant = io::LoadPlantFile(root + "/configs/plants/two_link_table1.yaml");
    return Section6{io::FlexiblePlantOrThrow(plant, "two_link_table1.yaml"),
                    io::LoadGainsFile(root + "/configs/gains/two_link_table2.yaml").controller,
                    io::LoadScenarioFile(root + "/configs/scenarios/section6_sinusoid.yaml")};
  }();
  return setup;
}

void Run(benchmark::State& state, const simulation::SimulationOptions& options) {
  const Section6& s = Setup();
  simulation::SimulationResult result;
  for (auto _ : state) {
    result = simulation::Simulate(s.plant, s.controller, s.scenario, options);
    benchmark::DoNotOptimize(result.end_time);
  }
  if (result.status != simulation::SimulationStatus::kOk) {
    state.SkipWithError(simulation::StatusName(result.status));
    return;
  }
  state.counters["steps"] = static_cast<double>(result.counters.steps);
  state.counters["rhs"] = static_cast<double>(result.counters.rhs_evaluations);
  state.counters["jacobians"] = static_cast<double>(result.counters.jacobian_evaluations);
  state.counters["lu_setups"] = static_cast<double>(result.counters.linear_setups);
  state.counters["err_test_fails"] = static_cast<double>(result.counters.error_test_failures);
}

void BM_Section6Continuous_CVODE(benchmark::State& state) {
  simulation::SimulationOptions options;
  Run(state, options);
}

void BM_Section6Continuous_CVODE_AnalyticJacobian(benchmark::State& state) {
  simulation::SimulationOptions options;
  options.integrator.analytic_jacobian = true;
  Run(state, options);
}

void BM_Section6Continuous_RK4(benchmark::State& state) {
  simulation::SimulationOptions options;
  options.integrator.kind = simulation::IntegratorKind::kRk4;
  options.integrator.rk4_step = kSection6Rk4Step;
  Run(state, options);
}

void BM_Section6Sampled(benchmark::State& state) {
  simulation::SimulationOptions options;
  options.mode = simulation::ControlMode::kSampled;
  options.sample_time = 1e-4;
  Run(state, options);
}

void BM_Section6Sampled_CVODEPlant(benchmark::State& state) {
  simulation::SimulationOptions options;
  options.mode = simulation::ControlMode::kSampled;
  options.sample_time = 1e-4;
  options.integrator.sampled_plant = simulation::SampledPlantIntegrator::kCvode;
  Run(state, options);
}

BENCHMARK(BM_Section6Continuous_CVODE)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Section6Continuous_CVODE_AnalyticJacobian)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Section6Continuous_RK4)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Section6Sampled)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Section6Sampled_CVODEPlant)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
