// ninatune synth-log --plant P.yaml --excitation E.yaml --out log.csv [--seed S]
//
// Simulates the rig of a plant file under the excitation experiment of E.yaml
// (identification/synthetic_log.h) and writes a rig log (DESIGN.md section 9). The same
// plant, excitation and seed give the same bytes.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <variant>

#include "identification/synthetic_log.h"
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
  // The log's time grid (core/time_grid.h): a 1e9 s excitation ran until killed.
  if (const std::string p = core::PeriodProblem(excitation.sample_time, excitation.duration,
                                                core::GridKind::kSamples, "sampling time");
      !p.empty()) {
    throw core::InputError(args.excitation, 0, "excitation.sample_time", p);
  }
  CheckOutputFile(args.out, "--out");  // before the simulation, not after it
  CheckNoPathCollisions({{"--plant", args.plant}, {"--excitation", args.excitation}}, {{"--out", args.out}});
  const std::string header = fmt::format(
      "ninatune synth-log --plant {} --excitation {} --seed {}", args.plant, args.excitation, args.seed);
  io::WriteFileAtomically(args.out,
                          identification::SynthesizeRigLog(*rig, excitation, args.seed, header));
  fmt::print("wrote {} ({:g} s at {:g} s)\n", args.out, excitation.duration, excitation.sample_time);
  return 0;
}

CommandRunner RegisterSynthLog(CLI::App& app) {
  auto args = std::make_shared<SynthLogArguments>();
  CLI::App* cmd = app.add_subcommand("synth-log", "Simulate an identification experiment on a rig");
  cmd->add_option("--plant", args->plant, "Plant file (YAML, flexible_joint_rig)")->required();
  cmd->add_option("--excitation", args->excitation, "Excitation experiment (YAML)")->required();
  cmd->add_option("--out", args->out, "Log to write (CSV)")->required();
  cmd->add_option("--seed", args->seed, "Noise seed")->capture_default_str();
  return [args] { return RunSynthLog(*args); };
}

const CommandRegistration kRegistration{"synth-log", &RegisterSynthLog};

}  // namespace
}  // namespace ninatune::app
