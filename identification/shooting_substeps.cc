#include "identification/shooting_substeps.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "identification/shooting_model.h"
#include "src/core/input_error.h"
#include "src/models/plant.h"

namespace ninatune::identification {
namespace {

// "" when the start's stiffest slope means something, else what is not physical about it:
// an inertia the slopes divide by, raised to its floor from the equation error's value, that
// raises the count (J_motor = -1.5e-3 became 1e-6, whose slope then asked for the cap of
// sub-steps; a floored inertia whose slope is not the stiffest, or a floored damping, does
// not), or a plant that is not physical (a fixed negative value).
template <typename Model>
std::string StartProblem(const std::vector<ParameterStart>& start, const std::vector<std::size_t>& inertias,
                         const std::vector<std::string>& names, const ShootingConstants& c, double h) {
  std::vector<double> p, without;
  for (const ParameterStart& s : start) p.push_back(s.value);
  without = p;
  for (const std::size_t j : inertias) {
    if (start[j].below_floor) without[j] = INFINITY;  // that slope left out
  }
  std::vector<std::string> problems;
  if (StableSubsteps<Model>(without.data(), c, h) < StableSubsteps<Model>(p.data(), c, h)) {
    for (const std::size_t j : inertias) {
      if (!start[j].below_floor) continue;
      problems.push_back(fmt::format("{} = {:g} from the equation error, raised to {:g}", names[j],
                                     *start[j].below_floor, start[j].value));
    }
  }
  if (names.size() == RigShootingModel::kNumParameters) {
    for (const std::string& q : models::ValidityProblems(models::RigParameters<double>::FromArray(p.data()))) {
      problems.push_back(q);
    }
  } else if (!(p[0] > 0.0) || !(p[1] >= 0.0) || !(p[2] >= 0.0)) {
    problems.push_back(fmt::format("M = {:g}, F_v = {:g}, F_c = {:g}", p[0], p[1], p[2]));
  }
  return fmt::format("{}", fmt::join(problems, "; "));
}

}  // namespace

SubstepChoice ChooseShootingSubsteps(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                     const KnownConstants& constants,
                                     const std::vector<ParameterStart>& start,
                                     const OutputErrorOptions& options) {
  std::vector<double> values;
  for (const ParameterStart& s : start) values.push_back(s.value);
  const ShootingConstants c{constants.gear_ratio, constants.coulomb_velocity};
  const int d = std::max(1, options.decimation);
  double h = 0.0, samples = 0.0;
  for (const ExperimentLog& log : logs) {
    h = std::max(h, d * log.sample_time);
    samples += std::ceil(static_cast<double>(log.size()) / d);
  }
  SubstepChoice choice;
  const bool rig = kind == ModelKind::kRig;
  choice.step_stiffness = h * (rig ? RigShootingModel::StiffestSlope(values.data(), c)
                                   : RigidAxisShootingModel::StiffestSlope(values.data(), c));
  if (options.substeps > 0) {
    choice.substeps = options.substeps;
  } else {
    const std::vector<std::string> names = ParameterNames(kind);
    choice.start_problem = rig ? StartProblem<RigShootingModel>(start, {0, 5}, names, c, h)
                               : StartProblem<RigidAxisShootingModel>(start, {0}, names, c, h);
    if (choice.start_problem.empty()) {
      choice.substeps = rig ? StableSubsteps<RigShootingModel>(values.data(), c, h)
                            : StableSubsteps<RigidAxisShootingModel>(values.data(), c, h);
    }
  }
  choice.steps_per_evaluation = samples * choice.substeps;
  return choice;
}

void CheckShootingWork(const ExperimentSpec& spec, const SubstepChoice& choice) {
  if (choice.substeps <= 1 || choice.steps_per_evaluation <= kMaxShootingStepsPerEvaluation) return;
  const SpecKeyLocation at = LocateSpecKey(spec, "shooting_substeps");
  throw core::InputError(
      at.file, at.line, at.key,
      fmt::format("{} RK4 sub-steps per step ({}; h lambda {:.3g} at the start values) over "
                  "{:.0f} decimated samples are {:.3g} RK4 steps per evaluation of the output "
                  "error; the limit is {:.0f} (each evaluation costs about {} times one with "
                  "1 sub-step): set shooting_substeps to a smaller count, raise "
                  "output_error_decimation, or shorten the logs",
                  choice.substeps, spec.shooting_substeps > 0 ? "the spec's" : "auto",
                  choice.step_stiffness, choice.steps_per_evaluation / choice.substeps,
                  choice.steps_per_evaluation, kMaxShootingStepsPerEvaluation, choice.substeps));
}

std::string SubstepNote(const ExperimentSpec& spec, const SubstepChoice& choice) {
  if (!choice.start_problem.empty()) {
    return fmt::format("shooting_substeps auto: the output error's start is not a physical plant "
                       "({}), so its h lambda ({:.3g}) cannot choose the sub-steps; using 1 "
                       "(set identification.shooting_substeps: N to choose)",
                       choice.start_problem, choice.step_stiffness);
  }
  if (choice.substeps <= 1) return "";
  return fmt::format("output error: RK4 in {} sub-steps per step ({}; one step has h lambda {:.3g} "
                     "at the start values): each evaluation costs about {} times one with 1 "
                     "sub-step (set identification.shooting_substeps: N to choose)",
                     choice.substeps, spec.shooting_substeps > 0 ? "shooting_substeps" : "auto",
                     choice.step_stiffness, choice.substeps);
}

int DecideShootingSubsteps(ModelKind kind, const ExperimentSpec& spec,
                           const std::vector<ExperimentLog>& logs, const KnownConstants& constants,
                           const std::vector<ParameterStart>& start,
                           const OutputErrorOptions& options) {
  const SubstepChoice choice = ChooseShootingSubsteps(kind, logs, constants, start, options);
  CheckShootingWork(spec, choice);
  if (const std::string note = SubstepNote(spec, choice); !note.empty()) {
    fmt::print(stderr, "{}\n", note);
  }
  return choice.substeps;
}

}  // namespace ninatune::identification
