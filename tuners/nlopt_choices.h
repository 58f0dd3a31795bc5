// NLopt's side of the search's choices (tuner.cc): the algorithm behind each GlobalAlgorithm
// and LocalAlgorithm, and an nlopt::result as an OptimizerOutcome. Internal to the tuner
// (nlopt.hpp stays in tuners/).
#pragma once

#include <nlopt.hpp>

#include "tuners/tuner.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {

OptimizerOutcome OutcomeOf(nlopt::result result);
// ISRES, CRS2-LM, ESCH (CMA-ES is ours and 'none' runs nothing: an invariant error).
nlopt::algorithm GlobalAlgorithmId(GlobalAlgorithm algorithm);
// COBYLA, BOBYQA, SBPLX, Nelder-Mead ('none': an invariant error).
nlopt::algorithm LocalAlgorithmId(LocalAlgorithm algorithm);

}  // namespace ninatune::tuners
