#include "identification/fit_gates.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "identification/message_text.h"

namespace ninatune::identification {
namespace {

// "q_load 1.2e-05, q_motor 0.0003": the data's noise levels of the logged channels (an
// unlogged channel's level is a placeholder 1).
std::string NoiseLevels(const OutputErrorResult& oe) {
  std::vector<std::string> levels;
  for (std::size_t c = 0; c < oe.channels.size() && c < oe.data_noise_sigma.size(); ++c) {
    if (c < oe.channel_logged.size() && !oe.channel_logged[c]) continue;
    levels.push_back(fmt::format("{} {:.3g}", oe.channels[c], oe.data_noise_sigma[c]));
  }
  return JoinNames(levels);
}

}  // namespace

const char* FitStatusName(FitStatus status) {
  switch (status) {
    case FitStatus::kConverged: return "converged";
    case FitStatus::kNoConvergence: return "no_convergence";
    case FitStatus::kFailed: return "failed";
  }
  return "failed";
}

std::string CostText(double cost) {
  return std::isnan(cost) ? std::string("not evaluable") : fmt::format("{:.4g}", cost);
}

void AddOutputErrorFaults(const OutputErrorResult& oe, std::size_t num_logs,
                          std::vector<IdentificationFault>* faults) {
  if (oe.status == FitStatus::kFailed) {  // its message says why and ends with Ceres's
    if (oe.non_finite_evaluations > 0) {
      faults->push_back(
          {FaultKind::kNonFiniteModel,
           {},
           fmt::format("the output-error fit failed: {} of {} residual evaluations were not "
                       "finite (the RK4 shooting of the model diverged); check the spec's "
                       "initial values and output_error_decimation ({})",
                       oe.non_finite_evaluations, oe.residual_evaluations, oe.message)});
    } else {
      faults->push_back(
          {FaultKind::kFitFailed, {}, fmt::format("the output-error fit failed: {}", oe.message)});
    }
    return;
  }
  if (oe.status == FitStatus::kNoConvergence) {
    faults->push_back(
        {FaultKind::kNoConvergence, {},
         fmt::format("the output-error fit did not converge: its last solve stopped after {} "
                     "iterations (Ceres: {})",
                     oe.solves.empty() ? 0 : oe.solves.back().iterations, oe.message)});
  }
  for (const RankDeficiency& d : oe.rank_deficiencies) {
    faults->push_back(NotIdentifiableFault(d, num_logs));
  }
  if (oe.covariance_failed) {
    faults->push_back({FaultKind::kCovarianceFailed, {},
                       "the covariance of the estimates could not be computed: " +
                           oe.covariance_message});
  }
}

std::string UnstableFreeRunHint(const IdentifyResult& r) {
  // A negative gravity torque pushes the link away from q = 0, and nothing holds the motor in
  // a free run: a run over the whole log diverges whatever the fit.
  const auto gravity = std::find_if(r.parameters.begin(), r.parameters.end(),
                                    [](const ParameterEstimate& e) { return e.name == "g_load"; });
  if (gravity == r.parameters.end() || !(gravity->value < 0.0) || r.spec.validation_horizon > 0.0) return "";
  return fmt::format("; g_load is {} < 0, so the free-running rig is unstable (its link falls "
                     "away from q = 0 and nothing holds the motor) and one free run over the "
                     "whole log diverges: validate over windows (identification."
                     "validation_horizon: <s>, e.g. 10 periods of the joint mode)",
                     Num(gravity->value));
}

void CheckValidationFit(IdentifyResult* r) {
  const bool held_out = !r->validation.empty();
  const std::vector<ValidationResult>& set = held_out ? r->validation : r->estimation_fit;
  std::vector<std::string> low;
  for (const ValidationResult& v : set) {
    for (const ChannelValidation& c : v.channels) {
      if (c.name == "tau_load") continue;  // a torque channel: its noise may dominate
      if (c.fit_percent >= r->spec.min_fit_percent) continue;
      low.push_back(fmt::format("{} {:.4g} %", c.name, c.fit_percent));
      low.back() += " on " + v.source;
    }
  }
  if (low.empty()) return;
  const std::string unstable = UnstableFreeRunHint(*r);
  r->faults.push_back(
      {FaultKind::kValidationRejected, {},
       fmt::format("the identified plant's free-run fit{} on the {} log(s) is below "
                   "min_fit_percent {} % (identification.min_fit_percent in the spec, or "
                   "--min-fit-percent): {}; the model does not reproduce the log (check the "
                   "channel delays, units and the fit's warnings){}",
                   r->spec.validation_horizon > 0.0
                       ? fmt::format(" over {} s windows (validation_horizon)",
                                     Num(r->spec.validation_horizon))
                       : "",
                   held_out ? "validation" : "estimation", Num(r->spec.min_fit_percent),
                   JoinNames(low), unstable)});
}

void CheckResidualRms(IdentifyResult* r) {
  if (!r->output_error_used) return;
  const OutputErrorResult& oe = r->output_error;
  const double rms = oe.RecordedResidualRms();  // the plant file's value
  if (rms <= r->spec.max_residual_rms) return;  // NaN is rejected
  std::vector<std::string> fixed;
  for (const ParameterEstimate& e : oe.parameters) {
    if (e.fixed) fixed.push_back(e.name);
  }
  std::vector<std::string> short_solves;
  for (const SolveRecord& s : oe.solves) {
    if (s.termination == FitStatus::kConverged) continue;
    short_solves.push_back(fmt::format("'{}' {} after {} iterations", s.stage,
                                       FitStatusName(s.termination), s.iterations));
  }
  const std::string minimum =
      short_solves.empty()
          ? "a local minimum (a start far from the solution, or a prior the data contradict: "
            "give initial values or priors)"
          : fmt::format("a local minimum ({} of the solves stopped short: {}; give initial "
                        "values or priors, or more max_iterations)",
                        short_solves.size(), JoinNames(short_solves));
  r->faults.push_back(
      {FaultKind::kValidationRejected, {},
       fmt::format("the output-error fit's residual RMS is {} noise sigmas over its {} "
                   "output residuals (the data's noise levels, from the channels' "
                   "high-frequency content: {}), above max_residual_rms {} "
                   "(identification.max_residual_rms in the spec, or --max-residual-rms): the "
                   "fit does not explain its log (one that does measures of order 1). Likely "
                   "causes: {}; a model "
                   "that lacks an effect of the rig;{} or noise levels below the log's real "
                   "noise (a quantised encoder whose steps the filter hides)",
                   Num(rms), oe.measurement_residuals, NoiseLevels(oe),
                   Num(r->spec.max_residual_rms), minimum,
                   fixed.empty() ? ""
                                 : fmt::format(" a fixed parameter held at a value the log "
                                               "contradicts (fixed: {});",
                                               JoinNames(fixed)))});
}

}  // namespace ninatune::identification
