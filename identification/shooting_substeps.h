// How many RK4 sub-steps the output error's shooting takes per (decimated) step, and the
// work that implies, decided before the fit (see output_error.h, "RK4 sub-steps").
#pragma once

#include <string>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/output_error.h"

namespace ninatune::identification {

// Every evaluation of the output-error cost integrates every decimated sample of every
// estimation log `substeps` times (RK4 steps, through Ceres's Jets for a Jacobian). With
// sub-steps, more than this many per evaluation is refused up front (bad input naming
// shooting_substeps): the 10 s KUKA logs at 4 ms with 20 sub-steps are 50,000 and their fit
// took 685 s (reports/kuka/README.md), so the limit is about an hour's fit of that kind.
// One sub-step is never refused (a log's size has its own limit, max_samples).
inline constexpr double kMaxShootingStepsPerEvaluation = 5.0e5;

struct SubstepChoice {
  int substeps = 1;
  double step_stiffness = 0.0;  // h lambda of one step at the start values (StiffestSlope)
  // Why `auto` took 1 sub-step without looking at h lambda: the start values are not a
  // physical plant (e.g. "J_motor = -0.002 is not > 0"); "" otherwise.
  std::string start_problem;
  double steps_per_evaluation = 0.0;  // decimated samples of all logs x substeps
};

// options.substeps > 0: that count; 0 (auto): StableSubsteps (shooting_model.h) at the
// start values over the coarsest decimated step, or 1 when the start is not physical.
SubstepChoice ChooseShootingSubsteps(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                     const KnownConstants& constants,
                                     const std::vector<ParameterStart>& start,
                                     const OutputErrorOptions& options);

// Throws core::InputError at the spec's shooting_substeps (or its absence, for auto) when
// choice.steps_per_evaluation is above kMaxShootingStepsPerEvaluation, naming the count, the
// limit and the remedies (fewer sub-steps, output_error_decimation, shorter logs).
void CheckShootingWork(const ExperimentSpec& spec, const SubstepChoice& choice);

// What the fit is about to pay, for stderr before the solve: "" for 1 sub-step from a
// physical start; else n, h lambda, the cost and how to set the count, or why auto took 1.
std::string SubstepNote(const ExperimentSpec& spec, const SubstepChoice& choice);

// The count a fit uses: ChooseShootingSubsteps, then CheckShootingWork, then SubstepNote
// (when not empty) on stderr, before any solve.
int DecideShootingSubsteps(ModelKind kind, const ExperimentSpec& spec,
                           const std::vector<ExperimentLog>& logs, const KnownConstants& constants,
                           const std::vector<ParameterStart>& start,
                           const OutputErrorOptions& options);

}  // namespace ninatune::identification
