// The tuner's search space and one evaluation as JSON: the ask/tell boundary that lets any
// optimiser (Optuna, pagmo, a user's script) drive ninatune's own objective, penalties and
// Theorem-2 check (DESIGN.md section 7; `ninatune tune --print-space`, `ninatune evaluate`).
//
// The free variables are the problem's `free` list in file order, named as in the tuning
// history ("load_1.K", "load_1+load_2.B" for a gain tied over two subsystems), with their
// bounds in the gain's own units; `tune` searches each in log10 space, so "log" is true.
// Gains that the problem does not free stay at the start gains' values, and a tied variable
// sets every subsystem of its group: the controller of a set of values is ApplyGainValues
// (tuning_problem.h), the function `tune` itself uses, and its evaluation is
// EvaluateController (tuner.h), so `evaluate` answers with the very cost `tune` computes.
//
// Thread safety: pure functions of their arguments.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "src/io/gains_file.h"
#include "tuners/objective.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {

struct FreeVariable {
  std::string name;    // as in the history's "gains"
  double lower = 0.0;  // gain units
  double upper = 0.0;
  bool log = true;     // searched in log10 space
};

std::vector<FreeVariable> SearchSpace(const TuningProblem& problem);

// [{"name": "load_1.K", "lower": 0.1, "upper": 200, "log": true}, ...] and a newline.
std::string SearchSpaceJson(const TuningProblem& problem);

// One value per free variable (SearchSpace order) from (name, value) pairs, e.g. a request
// line of `evaluate --stdin`. Throws core::InputError naming `source`:`line` and the name for
// an unknown name (a fixed gain, a tied gain given per subsystem, a typo), a missing name or
// a value that is not > 0.
std::vector<double> FreeValuesFromNames(const TuningProblem& problem,
                                        const std::vector<std::pair<std::string, double>>& named,
                                        const std::string& source, int line);

// The free variables' values of a gains file. Throws core::InputError naming `path` when a
// tied group has different values in the file, or when a gain the problem keeps fixed differs
// from the start gains (tune would never evaluate that controller), or joints differ.
std::vector<double> FreeValuesFromGainsFile(const TuningProblem& problem,
                                            const io::GainsFile& gains, const std::string& path);

// Whether every value lies inside its variable's bounds (tune only evaluates such points).
bool InBounds(const TuningProblem& problem, const std::vector<double>& values);

// {"cost":..,"feasible":..,"in_bounds":..,"constraints":[..],"scenario_costs":[..],
//  "simulations":n,"failures":{"diverged":0,...}} and a newline; doubles as the shortest
// round-trip decimal (the history's format), non-finite as null.
std::string EvaluationJson(const CandidateEvaluation& evaluation, bool in_bounds);
// {"error": message} and a newline.
std::string EvaluationErrorJson(const std::string& message);

}  // namespace ninatune::tuners
