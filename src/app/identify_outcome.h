// The exit code and the printed numerical outcomes of an identification, shared by
// `ninatune identify` (identify_command.cc, whose header comment gives the reasons for the
// exit codes) and the identify stage of `ninatune run` (pipeline_stages.cc).
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <string>

#include "identification/identify.h"
#include "src/app/exit_codes.h"

namespace ninatune::app {

// The model of `identify --model` and the pipeline's `identify.model` (both parsed as the
// choice rig | rigid_axis before they get here).
inline identification::ModelKind ModelKindFromName(const std::string& name) {
  return name == "rig" ? identification::ModelKind::kRig : identification::ModelKind::kRigidAxis;
}

// 0 without faults; 2 when a fault is the data's (no_excitation, not_identifiable); else 1.
inline int IdentifyExitCode(const identification::IdentifyResult& result) {
  if (result.faults.empty()) return 0;
  for (const identification::IdentificationFault& f : result.faults) {
    if (identification::IsDataFault(f.kind)) return kExitBadInput;
  }
  return kExitFailure;
}

// One line of counts on `out`: non-finite evaluations, solves and how they ended with their
// costs (a re-solve's under the noise levels from the previous residuals, so not comparable
// with the others'), the covariance method, faults.
inline void PrintNumericalOutcomes(std::FILE* out, const identification::IdentifyResult& r,
                                   const char* indent = "") {
  std::string line = fmt::format("{}numerical outcomes: {} fault(s)", indent, r.faults.size());
  if (r.output_error_used) {
    const auto& oe = r.output_error;
    line += fmt::format(", {} of {} residual evaluations not finite, solves:",
                        oe.non_finite_evaluations, oe.residual_evaluations);
    for (const identification::SolveRecord& s : oe.solves) {
      line +=
          fmt::format(" {} {} ({} it., {}cost {} -> {});", s.stage,
                      identification::FitStatusName(s.termination), s.iterations,
                      s.reweighted ? "re-weighted " : "", identification::CostText(s.initial_cost),
                      identification::CostText(s.final_cost));
    }
    line += fmt::format(" covariance {}", oe.covariance_method);
  }
  fmt::print(out, "{}\n", line);
}

// Every fault on stderr, one line each: "<prefix><kind>: <message>".
inline void PrintFaults(const identification::IdentifyResult& r, const char* prefix) {
  for (const identification::IdentificationFault& f : r.faults) {
    fmt::print(stderr, "{}{}: {}\n", prefix, identification::FaultKindName(f.kind), f.message);
  }
}

}  // namespace ninatune::app
