#include "identification/identification_record.h"

#include <fmt/format.h>

#include <algorithm>

#include "identification/experiment_log.h"
#include "src/core/hash.h"
#include "src/io/text_file.h"

namespace ninatune::identification {
namespace {

using io::JsonValue;
using Object = io::JsonValue::Object;
namespace id = ::ninatune::identification;

const char* MethodName(const id::IdentifyResult& r) {
  return r.output_error_used ? "output_error" : "equation_error";
}

// The parameters a not_identifiable fault names, each once, in the order they first appear.
std::vector<std::string> NotIdentifiable(const std::vector<id::IdentificationFault>& faults) {
  std::vector<std::string> names;
  for (const id::IdentificationFault& f : faults) {
    if (f.kind != id::FaultKind::kNotIdentifiable) continue;
    for (const std::string& p : f.parameters) {
      if (std::find(names.begin(), names.end(), p) == names.end()) names.push_back(p);
    }
  }
  return names;
}

std::string OutcomesSummary(const id::IdentifyResult& r,
                            const std::vector<std::string>& not_identifiable) {
  const auto counts = id::CountFaults(r.faults);
  std::string summary = fmt::format("{} fault(s)", r.faults.size());
  for (int k = 0; k < id::kNumFaultKinds; ++k) {
    if (counts[k] > 0) {
      summary +=
          fmt::format(", {} {}", counts[k], id::FaultKindName(static_cast<id::FaultKind>(k)));
    }
  }
  if (!not_identifiable.empty()) {
    summary += fmt::format(" (not identifiable: {})", fmt::join(not_identifiable, ", "));
  }
  if (r.output_error_used) {
    const id::OutputErrorResult& oe = r.output_error;
    summary += fmt::format("; {} of {} residual evaluations not finite; {} Ceres solve(s)",
                           oe.non_finite_evaluations, oe.residual_evaluations, oe.solves.size());
    const auto unconverged = std::count_if(oe.solves.begin(), oe.solves.end(), [](const auto& s) {
      return s.termination != id::FitStatus::kConverged;
    });
    if (unconverged > 0) summary += fmt::format(", {} not converged", unconverged);
    summary += fmt::format("; covariance {}", oe.covariance_method);
  }
  return summary;
}

// One object per (log, channel set) of `results`, appended to `out`.
void AppendFitsJson(const std::string& role, const std::vector<id::ValidationResult>& results,
                    JsonValue* out) {
  for (const id::ValidationResult& v : results) {
    out->Append(Object{{"role", role},
                       {"source", v.source},
                       {"channels", io::JsonArrayOf(v.channels, [](const id::ChannelValidation& c) {
                          return JsonValue(Object{{"name", c.name},
                                                  {"fit_percent", c.fit_percent},
                                                  {"rmse", c.rmse},
                                                  {"white", WhiteJson(c)},
                                                  {"lags_outside", LagsOutsideJson(c)}});
                        })}});
  }
}

}  // namespace

JsonValue FaultCountsJson(const std::vector<id::IdentificationFault>& faults) {
  const auto counts = id::CountFaults(faults);
  JsonValue by_kind = JsonValue::EmptyObject();
  for (int k = 0; k < id::kNumFaultKinds; ++k) {
    by_kind.Set(id::FaultKindName(static_cast<id::FaultKind>(k)), counts[k]);
  }
  return std::move(by_kind).Flow();
}

JsonValue SolveRecordJson(const id::SolveRecord& s) {
  return JsonValue(Object{{"stage", JsonValue(s.stage).Quoted()},
                          {"termination", id::FitStatusName(s.termination)},
                          {"iterations", s.iterations},
                          {"initial_cost", s.initial_cost},
                          {"final_cost", s.final_cost},
                          {"weights", s.reweighted ? "residuals" : "data_noise"}})
      .Flow();
}

JsonValue WhiteJson(const id::ChannelValidation& c) {
  return c.whiteness_measured ? JsonValue(c.white) : JsonValue(nullptr);
}

JsonValue LagsOutsideJson(const id::ChannelValidation& c) {
  return c.whiteness_measured ? JsonValue(c.lags_outside) : JsonValue(nullptr);
}

JsonValue IdentifyOutcomesJson(const id::IdentifyResult& r) {
  const std::vector<std::string> not_identifiable = NotIdentifiable(r.faults);
  const id::OutputErrorResult& oe = r.output_error;
  return Object{
      {"stage", "identify"},
      {"summary", OutcomesSummary(r, not_identifiable)},
      {"faults", FaultCountsJson(r.faults)},
      {"fault_list", io::JsonArrayOf(r.faults,
                                     [](const id::IdentificationFault& f) {
                                       return JsonValue(Object{{"kind", id::FaultKindName(f.kind)},
                                                               {"parameters", f.parameters},
                                                               {"message", f.message}});
                                     })},
      {"not_identifiable", not_identifiable},
      {"method", MethodName(r)},
      {"residual_evaluations", r.output_error_used ? oe.residual_evaluations : 0},
      {"non_finite_evaluations", r.output_error_used ? oe.non_finite_evaluations : 0},
      {"solves", io::JsonArrayOf(oe.solves, SolveRecordJson)},
      {"covariance", r.output_error_used ? oe.covariance_method : std::string("equation_error")},
      {"at_zero", oe.at_zero},
      {"equation_error_condition_number", r.equation_error.condition_number}};
}

JsonValue IdentifyLogJson(const std::string& role, const std::string& path, id::ModelKind kind,
                          const id::ExperimentSpec& spec) {
  const std::string text = io::ReadTextFile(path);
  const id::ExperimentLog log = id::ParseExperimentLog(text, path, kind, spec);
  std::vector<std::string> channels;
  for (const auto& [name, samples] : log.signals) channels.push_back(name);
  JsonValue metadata = JsonValue::EmptyObject();
  for (const auto& [key, value] : log.metadata) metadata.Set(key, value);
  const std::vector<double>& t = log.at("t");
  return Object{
      {"role", role},
      {"path", path},
      {"hash", core::HashText(text)},
      {"rows", log.size()},
      {"duration", t.empty() ? 0.0 : t.back() - t.front()},
      {"sample_time", log.sample_time},
      {"max_jitter", log.max_jitter},
      {"channels", channels},
      {"metadata", std::move(metadata)},
      {"checks", std::vector<std::string>{"required columns present", "time strictly increasing",
                                          "sampling uniform enough", "all values finite"}}};
}

JsonValue IdentifyRecordJson(const std::string& model, const id::IdentifyResult& r, JsonValue logs,
                             const std::vector<std::string>& validation_csvs) {
  const id::OutputErrorResult& oe = r.output_error;
  std::vector<std::string> names;
  for (const auto& p : (r.output_error_used ? oe.parameters : r.parameters))
    names.push_back(p.name);
  const JsonValue correlation =
      r.output_error_used && !oe.correlation.empty()
          ? JsonValue(Object{{"names", names},
                             {"matrix", io::JsonArrayOf(oe.correlation,
                                                        [](const std::vector<double>& row) {
                                                          return JsonValue(row);
                                                        })}})
          : JsonValue();
  const JsonValue output_error =
      r.output_error_used ? JsonValue(Object{{"status", id::FitStatusName(oe.status)},
                                             {"message", oe.message},
                                             {"iterations", oe.iterations},
                                             {"segments", oe.num_segments},
                                             {"initial_cost", oe.initial_cost},
                                             {"final_cost", oe.final_cost},
                                             {"residual_rms_sigma", oe.RecordedResidualRms()}})
                          : JsonValue();
  JsonValue fits = JsonValue::EmptyArray();
  AppendFitsJson("estimation", r.estimation_fit, &fits);
  AppendFitsJson("validation", r.validation, &fits);
  return Object{
      {"model", model},
      {"method", MethodName(r)},
      {"seconds", r.seconds},
      {"output_error", output_error},
      {"logs", std::move(logs)},
      {"warnings", r.warnings},
      {"faults", io::JsonArrayOf(r.faults,
                                 [](const id::IdentificationFault& f) {
                                   return JsonValue(std::string(id::FaultKindName(f.kind)) + ": " +
                                                    f.message);
                                 })},
      {"parameters", io::JsonArrayOf(r.parameters,
                                     [](const id::ParameterEstimate& p) {
                                       return JsonValue(Object{{"name", p.name},
                                                               {"value", p.value},
                                                               {"sigma", p.sigma},
                                                               {"lower95", p.lower95},
                                                               {"upper95", p.upper95},
                                                               {"fixed", p.fixed},
                                                               {"identifiable", p.identifiable},
                                                               {"at_zero", p.at_zero}});
                                     })},
      {"correlation", correlation},
      {"not_separable", r.output_error_used ? oe.not_separable : std::vector<std::string>{}},
      {"fits", std::move(fits)},
      {"validation_csv", validation_csvs}};
}

}  // namespace ninatune::identification
