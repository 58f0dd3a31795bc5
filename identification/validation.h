// Validation on held-out logs (DESIGN.md section 6.6) and the excitation check.
//
// Rig: the model is simulated from the log's measured motor torque (RK4 at the sample
// period, zero-order hold), from the filtered state at the first sample, over the whole log
// (a free-run simulation, no re-initialisation) and compared with q_load, q_motor and
// tau_load. Rigid axis (no restoring force, so a free run drifts with the integrated
// force error): the inverse model's force M q_ddot + F_v q_dot + F_c sign(q_dot) + offset on
// the filtered validation data against the measured (filtered) force, the benchmark's own
// cross-validation.
//
// Closed-loop logs of a rig without a restoring force (an arm axis held by its drive) cannot
// be reproduced by a free run over the whole log: the measured torque's error against the
// model integrates twice. `horizon` > 0 (spec `validation_horizon`, s) restarts the
// simulation from the filtered state every `horizon` and measures each window against what
// the state alone predicts: fit % = 100 (1 - ||y - y_hat|| / ||y - y_cv||), y_cv the
// constant-velocity extrapolation y(t0) + y_dot(t0) (t - t0) from the window's start, so a
// model scores above 0 only where its torque, spring and friction explain the motion beyond
// the start's momentum (the rig's angles; tau_load keeps the mean as its reference).
//
// Per channel: fit % = 100 (1 - ||y - y_hat|| / ||y - mean(y)||), RMSE, and whiteness: the
// residual's normalised autocorrelation at lags 1..20 (in samples of the channel) against the
// 95 % band +-1.96/sqrt(N); "white" when at most 1 lag of 20 falls outside. A residual whose
// sum of squares is not finite (a diverged run, RMSE inf), one whose largest sample holds more
// than half of its sum of squares about the mean (a run that diverges within a few samples),
// and a constant one are not tested: whiteness_measured is false, neither white nor counted.
#pragma once

#include <string>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {

struct ChannelValidation {
  std::string name;
  double fit_percent = 0.0;
  double rmse = 0.0;
  int lags_outside = 0;  // of 20
  bool white = false;
  bool whiteness_measured = true;
  std::vector<double> measured, simulated;
};

struct ValidationResult {
  std::string source;
  double horizon = 0.0;  // s; 0: one free run over the whole log
  int substeps = 1;      // RK4 sub-steps of each log period (the fit's, after an output error)
  std::vector<double> time;
  std::vector<ChannelValidation> channels;
};

// `reference`: what ||y - reference|| normalises the error by (empty: the mean of y).
ChannelValidation CompareChannel(const std::string& name, std::vector<double> measured,
                                 std::vector<double> simulated,
                                 const std::vector<double>& reference = {});

// The RK4 sub-steps of the rig's validation when no output error ran: the spec's count
// (`given` > 0), else StableSubsteps (shooting_model.h) at the estimates; 1 for the rigid
// axis. After an output error the validation uses the fit's own count.
int ValidationSubsteps(ModelKind kind, int given, const KnownConstants& constants,
                       const std::vector<double>& parameters, double sample_time);

// `parameters` in ParameterNames(kind) order; `horizon` (s, rig only): 0 for one free run
// over the whole log, else restarts every `horizon` (see above). `substeps`: RK4 sub-steps
// of each log period (the fit's; 1 where one step is stable).
ValidationResult Validate(ModelKind kind, const ExperimentLog& log, const PreprocessedLog& filtered,
                          const KnownConstants& constants, const std::vector<double>& parameters,
                          double horizon = 0.0, int substeps = 1);

// "" when the log moves (the spread of the motor position, q for a rigid axis, is above
// 20 x its noise), else what it lacks: "<log>: no motion (q_motor varies by ..., its noise
// is ...)".
std::string MotionProblem(ModelKind kind, const PreprocessedLog& log);

// Warnings for parameters a log cannot identify (no motion, no acceleration, no velocity
// reversal, no gravity-torque variation, no spring deflection).
std::vector<std::string> ExcitationWarnings(ModelKind kind, const PreprocessedLog& log,
                                            const KnownConstants& constants);

// A fit % for the terminal: two decimals, or four significant digits once it passes 1e6 in
// magnitude (a diverged free run's -3.9e+118 % printed in fixed point ran to 120 digits).
std::string FitPercentText(double percent);

// Writes DIR/<stem>_validation.csv: t, then <channel>_measured, <channel>_simulated.
std::string ValidationCsv(const ValidationResult& result);

}  // namespace ninatune::identification
