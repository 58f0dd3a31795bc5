// Verification of a gains file against a plant (DESIGN.md section 7, `ninatune verify`).
//
//  1. The scenario set (a tuning problem's, or the default set of the plant: the Section 6.2
//     sinusoid for the two-link arm, the Section 7.2 ramp-and-swing at the plant's load for
//     the rig) is simulated in the problem's mode (continuous by default: Theorem 2 is a
//     continuous-time result). W_s, F_s come from those runs (theorem2_bound.h), giving per
//     subsystem K_min, the margin G and the ultimate bound on |xi|; the largest |xi| seen
//     after t_M1 must stay inside that bound.
//  2. When a deployment period T_c is known (given, else the gains' sample_time), the gains
//     run again as a sampled controller at T_c over the same set: the loop must finish every
//     scenario (no divergence) and keep |xi| after t_M1 inside the bound. Without T_c this
//     check is skipped and the report says so.
// `holds` is true only when every check passed; `reasons` says what failed.
// Thread safety: VerifyGains runs its simulations through the given evaluator; one call at a
// time per evaluator.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tuners/batch_evaluator.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {

struct SubsystemVerification {
  std::string name;
  Theorem2Check theorem2;
  double max_abs_xi = 0.0;          // after t_M1, over the set (primary mode)
  double max_abs_xi_sampled = 0.0;  // after t_M1, sampled at T_c (0 when not run)
};

struct ScenarioVerification {
  std::string scenario;
  std::string mode;      // "continuous" or "sampled T_c = ..."
  std::string status;    // simulation::StatusName
  double max_abs_load_error_deg = 0.0;  // after t_M1, largest over the joints
};

struct VerificationReport {
  std::vector<SubsystemVerification> subsystems;
  std::vector<ScenarioVerification> scenarios;
  bool sampled_checked = false;
  double sample_time = 0.0;
  std::string sampled_note;  // why the sampled check was skipped
  double required_margin = 0.0;
  bool holds = false;
  std::vector<std::string> reasons;
};

// A problem whose only use is verification: `plant`, `controller` as the start gains, the
// default scenario set of the plant, Theorem-2 settings as given.
TuningProblem DefaultVerificationProblem(const std::string& plant_path,
                                         const io::GainsFile& gains);

// `problem` supplies the scenario set, mode and Theorem-2 settings; `controller` the gains.
VerificationReport VerifyGains(const TuningProblem& problem,
                               const controllers::ControllerConfig& controller,
                               std::optional<double> sample_time, BatchEvaluator& evaluator);

// The report as JSON (one object; numbers at full precision, non-finite as null).
std::string VerificationJson(const VerificationReport& report);

}  // namespace ninatune::tuners
