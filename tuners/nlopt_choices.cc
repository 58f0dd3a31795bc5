#include "tuners/nlopt_choices.h"

#include "src/core/check.h"

namespace ninatune::tuners {

OptimizerOutcome OutcomeOf(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return OptimizerOutcome::kSuccess;
    case nlopt::STOPVAL_REACHED: return OptimizerOutcome::kStopvalReached;
    case nlopt::FTOL_REACHED: return OptimizerOutcome::kFtolReached;
    case nlopt::XTOL_REACHED: return OptimizerOutcome::kXtolReached;
    case nlopt::MAXEVAL_REACHED: return OptimizerOutcome::kMaxevalReached;
    case nlopt::MAXTIME_REACHED: return OptimizerOutcome::kMaxtimeReached;
    case nlopt::ROUNDOFF_LIMITED: return OptimizerOutcome::kRoundoffLimited;
    case nlopt::FORCED_STOP: return OptimizerOutcome::kForcedStop;
    default: return OptimizerOutcome::kFailure;
  }
}

nlopt::algorithm GlobalAlgorithmId(GlobalAlgorithm algorithm) {
  switch (algorithm) {
    case GlobalAlgorithm::kIsres: return nlopt::GN_ISRES;
    case GlobalAlgorithm::kCrs2Lm: return nlopt::GN_CRS2_LM;
    case GlobalAlgorithm::kEsch: return nlopt::GN_ESCH;
    case GlobalAlgorithm::kCmaes:
    case GlobalAlgorithm::kNone: break;
  }
  NINATUNE_CHECK(false, "CMA-ES and 'none' are not NLopt algorithms");
  return nlopt::NUM_ALGORITHMS;
}

nlopt::algorithm LocalAlgorithmId(LocalAlgorithm algorithm) {
  switch (algorithm) {
    case LocalAlgorithm::kCobyla: return nlopt::LN_COBYLA;
    case LocalAlgorithm::kBobyqa: return nlopt::LN_BOBYQA;
    case LocalAlgorithm::kSbplx: return nlopt::LN_SBPLX;
    case LocalAlgorithm::kNelderMead: return nlopt::LN_NELDERMEAD;
    case LocalAlgorithm::kNone: break;
  }
  NINATUNE_CHECK(false, "'none' is not an NLopt algorithm");
  return nlopt::NUM_ALGORITHMS;
}

}  // namespace ninatune::tuners
