// Identification benchmark (DESIGN.md section 10): identify a 60 s, 1 kHz rig log (the
// shipped 2 kg truth rig under the estimation multisine, 16/12-bit encoders, torque sensor)
// with the whole `identify` pipeline: checks, preprocessing, equation error, output error
// by multiple shooting (0.2 s segments, output-error decimation 2: RK4 at 2 ms on the mean
// of the held torques), covariance. Target: <= 2 s on one core.
//
//   build/tests/ninatune_bench --benchmark_filter=BM_IdentifyRig60s --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "src/io/plant_file.h"

namespace {

using namespace ninatune;

std::string Write(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("ninatune_bench_" + name);
  std::ofstream(path) << text;
  return path.string();
}

void BM_IdentifyRig60s(benchmark::State& state) {
  const io::PlantFile plant =
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml");
  const auto& rig = std::get<models::FlexibleJointRig<double>>(plant.model);
  identification::ExcitationSpec excitation = identification::LoadExcitationSpec(
      std::string(NINATUNE_SOURCE_DIR) + "/configs/excitation/multisine_estimation.yaml");
  excitation.duration = 60.0;
  const std::string log = Write("rig60.csv", identification::SynthesizeRigLog(rig, excitation, 11));
  const std::string spec = Write("rig60.yaml", "identification:\n  output_error_decimation: 2\n");
  identification::IdentifyOptions options;
  options.logs = {log};
  options.spec_path = spec;
  int iterations = 0;
  for (auto _ : state) {
    const identification::IdentifyResult r = identification::Identify(options);
    iterations = r.output_error.iterations;
    benchmark::DoNotOptimize(r.parameters.data());
  }
  state.counters["oe_iterations"] = iterations;
}
BENCHMARK(BM_IdentifyRig60s)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
