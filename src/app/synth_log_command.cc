// ninatune synth-log --plant P.yaml --excitation E.yaml --out log.csv [--seed S]
//
// Simulates the rig of a plant file under the excitation experiment of E.yaml
// (identification/synthetic_log.h) and writes a rig log (DESIGN.md section 9). The same
// plant, excitation and seed give the same bytes.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <variant>

#include "identification/synthetic_log.h"
#include "src/app/cli_checks.h"
#include "src/app/commands.h"
#include "src/app/output_directory.h"
#include "src/app/path_collision.h"
#include "src/core/input_error.h"
#include "src/core/time_grid.h"
#include "src/io/atomic_file.h"
#include "src/io/plant_file.h"

namespace ninatune::app {
namespace {

struct SynthLogArguments {
  std::string plant, excitation, out;
  std::uint64_t seed = 1;
};

// The log's time grid and work (core/time_grid.h), before any: a 1e9 s excitation ran until
// killed; 2e6 samples at 1000 substeps are 2e9 RK4 steps; 10,000 tones over 2e6 samples are
// 4e10 sines; and the delayed encoders kept every substep of the run (64 GB at 1000 substeps).
void CheckExcitationWork(const identification::ExcitationSpec& e, const std::string& file) {
  if (const std::string p = core::PeriodProblem(e.sample_time, e.duration, core::GridKind::kSamples,
                                                "sampling time");
      !p.empty()) {
    throw core::InputError(file, 0, "excitation.sample_time", p);
  }
  if (const std::string p = core::PeriodProblem(e.sample_time / e.substeps, e.duration,
                                                core::GridKind::kSteps, "RK4 substep (sample_time / substeps)");
      !p.empty()) {
    throw core::InputError(file, 0, "excitation.substeps", p);
  }
  const double samples = e.duration / e.sample_time + 1.0;
  const double steps_limit = core::GridLimit(core::GridKind::kSteps);
  if (!e.chirp && 2.0 * samples * e.num_tones > steps_limit) {
    throw core::InputError(
        file, 0, "excitation.signal.num_tones",
        fmt::format("{} tones over {:.3g} samples are {:.3g} sine evaluations; the limit is {:.0f} "
                    "(fewer tones, a shorter or coarser log, or set NINATUNE_MAX_STEPS=<count>)",
                    e.num_tones, samples, 2.0 * samples * e.num_tones, steps_limit));
  }
  const double window = static_cast<double>(identification::DelayWindowSubsteps(e));
  const double samples_limit = core::GridLimit(core::GridKind::kSamples);
  if ((e.q_load_delay > 0.0 || e.q_motor_delay > 0.0) && window > samples_limit) {
    throw core::InputError(
        file, 0, e.q_load_delay >= e.q_motor_delay ? "excitation.sensors.q_load_delay"
                                                   : "excitation.sensors.q_motor_delay",
        fmt::format("an encoder delay of {:g} s at RK4 substeps of {:g} s keeps {:.3g} plant states; "
                    "the limit is {:.0f} samples (a shorter delay, fewer substeps, or set "
                    "NINATUNE_MAX_SAMPLES=<count>)",
                    std::max(e.q_load_delay, e.q_motor_delay), e.sample_time / e.substeps, window,
                    samples_limit));
  }
}

int RunSynthLog(const SynthLogArguments& args) {
  const io::PlantFile plant = io::LoadPlantFile(args.plant);
  const auto* rig = std::get_if<models::FlexibleJointRig<double>>(&plant.model);
  if (rig == nullptr) {
    throw core::InputError(args.plant, 0, "plant.model",
                           fmt::format("synth-log simulates a flexible_joint_rig, found {}",
                                       io::PlantModelName(plant.model)));
  }
  const identification::ExcitationSpec excitation =
      identification::LoadExcitationSpec(args.excitation);
  CheckExcitationWork(excitation, args.excitation);
  CheckOutputFile(args.out, "--out");  // before the simulation, not after it
  CheckNoPathCollisions({{"--plant", args.plant}, {"--excitation", args.excitation}}, {{"--out", args.out}});
  const std::string header = fmt::format(
      "ninatune synth-log --plant {} --excitation {} --seed {}", args.plant, args.excitation, args.seed);
  std::string log;
  try {
    log = identification::SynthesizeRigLog(*rig, excitation, args.seed, header);
  } catch (const identification::ExperimentDiverged& e) {
    throw identification::ExperimentDiverged(fmt::format("{}: {}", args.excitation, e.what()));
  }
  io::WriteFileAtomically(args.out, log);
  fmt::print("wrote {} ({:g} s at {:g} s)\n", args.out, excitation.duration, excitation.sample_time);
  return 0;
}

CommandRunner RegisterSynthLog(CLI::App& app) {
  auto args = std::make_shared<SynthLogArguments>();
  CLI::App* cmd = app.add_subcommand("synth-log", "Simulate an identification experiment on a rig");
  cmd->add_option("--plant", args->plant, "Plant file (YAML, flexible_joint_rig)")->required();
  cmd->add_option("--excitation", args->excitation, "Excitation experiment (YAML)")->required();
  cmd->add_option("--out", args->out, "Log to write (CSV)")->required();
  cmd->add_option("--seed", args->seed, "Noise seed")->check(UnsignedInteger())->capture_default_str();
  return [args] { return RunSynthLog(*args); };
}

const CommandRegistration kRegistration{"synth-log", &RegisterSynthLog};

}  // namespace
}  // namespace ninatune::app
