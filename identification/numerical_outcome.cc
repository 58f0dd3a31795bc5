#include "identification/numerical_outcome.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ninatune::identification {

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kNoExcitation: return "no_excitation";
    case FaultKind::kNotIdentifiable: return "not_identifiable";
    case FaultKind::kFitFailed: return "fit_failed";
    case FaultKind::kNoConvergence: return "no_convergence";
    case FaultKind::kNonFiniteModel: return "non_finite_model";
    case FaultKind::kCovarianceFailed: return "covariance_failed";
    case FaultKind::kNotPhysical: return "not_physical";
    case FaultKind::kValidationRejected: return "validation_rejected";
  }
  return "fit_failed";
}

bool IsDataFault(FaultKind kind) {
  return kind == FaultKind::kNoExcitation || kind == FaultKind::kNotIdentifiable;
}

std::array<int, kNumFaultKinds> CountFaults(const std::vector<IdentificationFault>& faults) {
  std::array<int, kNumFaultKinds> counts{};
  for (const IdentificationFault& f : faults) ++counts[static_cast<int>(f.kind)];
  return counts;
}

std::string FormatCombination(const std::vector<std::pair<double, std::string>>& terms) {
  std::string out;
  for (const auto& [value, name] : terms) {
    if (out.empty()) {
      out = fmt::format("{:.2f} {}", value, name);
    } else {
      out += fmt::format(" {} {:.2f} {}", value < 0.0 ? '-' : '+', value < 0.0 ? -value : value, name);
    }
  }
  return out;
}

IdentificationFault NotIdentifiableFault(const RankDeficiency& deficiency, std::size_t num_logs) {
  IdentificationFault fault;
  fault.kind = FaultKind::kNotIdentifiable;
  fault.parameters = deficiency.parameters;
  const bool one = deficiency.parameters.size() == 1;
  fault.message = fmt::format(
      "{} {} not identifiable from {}: {}; record a log that excites {}, or give {} a prior "
      "(parameters: {{{}: {{prior: {{mean: <value>, sigma: <value>}}}}}}: a datasheet value) "
      "or fix it (parameters: {{{}: {{initial: <value>, fixed: true}}}})",
      fmt::join(deficiency.parameters, ", "), one ? "is" : "are",
      num_logs == 1 ? "this log" : "these logs", deficiency.reason, one ? "it" : "them",
      one ? "it" : "one of them",
      deficiency.parameters.empty() ? std::string("name") : deficiency.parameters.front(),
      deficiency.parameters.empty() ? std::string("name") : deficiency.parameters.front());
  return fault;
}

}  // namespace ninatune::identification
