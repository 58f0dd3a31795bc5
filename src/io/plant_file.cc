#include "src/io/plant_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "src/core/check.h"
#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"

namespace ninatune::io {
namespace {

constexpr std::string_view kTwoLink = "two_link_flexible_arm";
constexpr std::string_view kRig = "flexible_joint_rig";
constexpr std::string_view kRigidAxis = "rigid_axis";
constexpr std::string_view kPointMass = "point_mass";
constexpr std::string_view kUniformRod = "uniform_rod";

// models/plant.h has no check for the rigid axis; same rules, same wording.
std::vector<std::string> RigidAxisProblems(const models::RigidAxisParameters<double>& p) {
  std::vector<std::string> problems;
  for (const auto& field : models::RigidAxisParameters<double>::Fields()) {
    const double value = p.*(field.member);
    if (!std::isfinite(value)) {
      problems.push_back(fmt::format("{} must be finite, found {}", field.name, value));
    } else if (field.name == "M" && !(value > 0.0)) {
      problems.push_back(fmt::format("{} must be > 0 {}, found {}", field.name, field.unit, value));
    } else if ((field.name == "F_v" || field.name == "F_c") && value < 0.0) {
      problems.push_back(
          fmt::format("{} must be >= 0 {}, found {}", field.name, field.unit, value));
    }
  }
  return problems;
}

std::vector<std::string> Problems(const models::TwoLinkParameters<double>& p) {
  return models::ValidityProblems(p);
}
std::vector<std::string> Problems(const models::RigParameters<double>& p) {
  return models::ValidityProblems(p);
}
std::vector<std::string> Problems(const models::RigidAxisParameters<double>& p) {
  return RigidAxisProblems(p);
}

template <typename Params>
std::vector<std::string> NamesOf() {
  std::vector<std::string> names;
  for (const auto& field : Params::Fields()) names.emplace_back(field.name);
  return names;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

// Every field of the table, no defaults; then the physical-validity check, reported at the
// offending key (ValidityProblems messages start with the parameter name).
template <typename Params>
Params ReadParameters(const YamlNode& node, std::string_view model) {
  const std::vector<std::string> names = NamesOf<Params>();
  node.ExpectKeys(names);
  Params parameters;
  for (const auto& field : Params::Fields()) {
    const std::optional<YamlNode> value = node.Find(field.name);
    if (!value) {
      throw core::InputError(
          node.file(), node.line(), fmt::format("{}.{}", node.key_path(), field.name),
          fmt::format("missing parameter '{}' ({}); the {} model needs all of: {}", field.name,
                      field.unit, model, Join(names)));
    }
    parameters.*(field.member) = value->AsDouble();
  }
  const std::vector<std::string> problems = Problems(parameters);
  if (!problems.empty()) {
    const std::string& first = problems.front();
    for (const auto& field : Params::Fields()) {
      if (first.rfind(std::string(field.name) + " ", 0) == 0) node.Get(field.name).Fail(first);
    }
    node.Fail(first);
  }
  return parameters;
}

std::map<std::string, double> ReadUncertainty(const YamlNode& node,
                                              const std::vector<std::string>& names) {
  node.ExpectKeys(names);
  std::map<std::string, double> sigma;
  for (const auto& [name, value] : node.Entries()) {
    sigma[name] = value.AsDouble(NumberRule::NonNegative());
  }
  return sigma;
}

std::vector<std::vector<double>> ReadCovariance(const YamlNode& node,
                                                const std::vector<std::string>& names) {
  const std::size_t n = names.size();
  const std::vector<YamlNode> rows = node.Elements();
  if (rows.size() != n) {
    node.Fail(fmt::format("expected {} rows (one per parameter, in the order {}), found {}", n,
                          Join(names), node.Describe()));
  }
  std::vector<std::vector<double>> covariance;
  for (const YamlNode& row : rows) covariance.push_back(row.AsDoubleList(NumberRule::Any(), n));
  for (std::size_t i = 0; i < n; ++i) {
    if (covariance[i][i] < 0.0) {
      rows[i].Elements()[i].Fail(fmt::format("the variance of {} must be >= 0, found {}", names[i],
                                             FormatDouble(covariance[i][i])));
    }
    for (std::size_t j = 0; j < i; ++j) {
      const double a = covariance[i][j];
      const double b = covariance[j][i];
      if (std::abs(a - b) > 1e-9 * (std::abs(a) + std::abs(b))) {
        rows[i].Elements()[j].Fail(fmt::format(
            "the covariance must be symmetric: entry ({}, {}) = {} but ({}, {}) = {} ({} / {})", i,
            j, FormatDouble(a), j, i, FormatDouble(b), names[i], names[j]));
      }
    }
  }
  return covariance;
}

}  // namespace

double ReadCoulombVelocity(const YamlNode& node) {
  std::optional<double> value;
  try {
    value = node.AsDouble();
  } catch (const core::InputError&) {
    // A NaN, an infinity or a word: refused below with the range.
  }
  std::string written = value ? FormatDouble(*value) : "a non-number";
  if (!value) {
    try {
      written = "'" + node.AsString() + "'";
    } catch (const core::InputError&) {
      // A list or a map: "a non-number" says enough.
    }
  }
  const std::string problem =
      models::CoulombVelocityProblem(value.value_or(std::nan("")), written);
  if (!problem.empty()) node.Fail(problem);
  return *value;
}

namespace {

// A rejected plant written before `rejected` marked it: its identification block counts a
// validation_rejected fault, which no result has (identify writes --out only without faults).
void RefuseUnmarkedRejectedPlant(const YamlNode& plant) {
  const auto identification = plant.Find("identification");
  if (!identification || !identification->IsMap()) return;
  const auto outcomes = identification->Find("numerical_outcomes");
  if (!outcomes || !outcomes->IsMap()) return;
  const auto faults = outcomes->Find("faults");
  if (!faults || !faults->IsMap()) return;
  const auto count = faults->Find("validation_rejected");
  if (!count || !count->IsScalar() || count->AsString() == "0") return;
  count->Fail(
      "this plant records identify's validation_rejected fault(s): it is a rejected "
      "plant (from before rejected plants were marked plant.rejected), kept for "
      "inspection only and not read as a result; fix the identification, or set this "
      "count to 0 to use the plant anyway");
}

PlantFile ReadPlant(const YamlNode& root) {
  root.ExpectKeys({"plant"});
  const YamlNode plant = root.Get("plant");
  plant.ExpectMap();
  if (const auto node = plant.Find("rejected")) {  // whatever its value
    node->Fail(fmt::format(
        "this plant was rejected by identify ({}) and is kept for inspection only: it is no "
        "result, so it is not read as one; fix the identification (the reasons are this key's "
        "list), or, to use the plant anyway, delete this key and set "
        "identification.numerical_outcomes.faults.validation_rejected to 0",
        node->IsList() ? fmt::format("{} fault(s)", node->Elements().size()) : node->Describe()));
  }
  RefuseUnmarkedRejectedPlant(plant);
  const std::string model = plant.Get("model").AsChoice({kTwoLink, kRig, kRigidAxis});

  std::vector<std::string> allowed = {"model", "parameters", "uncertainty", "covariance",
                                      "identification"};
  if (model == kTwoLink) allowed.emplace_back("link_inertia");
  if (model == kRig) allowed.emplace_back("gear_ratio");
  if (model == kRig || model == kRigidAxis) allowed.emplace_back("coulomb_velocity");
  plant.ExpectKeys(allowed);

  PlantFile result;
  const YamlNode parameters = plant.Get("parameters");
  if (model == kTwoLink) {
    models::LinkInertia inertia = models::LinkInertia::kPointMass;
    if (const auto node = plant.Find("link_inertia")) {
      inertia = node->AsChoice({kPointMass, kUniformRod}) == kUniformRod
                    ? models::LinkInertia::kUniformRod
                    : models::LinkInertia::kPointMass;
    }
    result.model = models::TwoLinkFlexibleArm<double>(
        ReadParameters<models::TwoLinkParameters<double>>(parameters, model), inertia);
  } else if (model == kRig) {
    models::RigConstants constants;
    constants.gear_ratio = plant.GetDouble("gear_ratio", NumberRule::Positive());
    if (const auto node = plant.Find("coulomb_velocity")) {
      constants.coulomb_velocity = ReadCoulombVelocity(*node);
    }
    result.model = models::FlexibleJointRig<double>(
        ReadParameters<models::RigParameters<double>>(parameters, model), constants);
  } else {
    const auto node = plant.Find("coulomb_velocity");
    const double coulomb_velocity =
        node ? ReadCoulombVelocity(*node) : models::RigidAxis<double>().coulomb_velocity();
    result.model = models::RigidAxis<double>(
        ReadParameters<models::RigidAxisParameters<double>>(parameters, model), coulomb_velocity);
  }

  const std::vector<std::string> names = PlantParameterNames(result.model);
  if (const auto node = plant.Find("uncertainty")) {
    result.uncertainty = ReadUncertainty(*node, names);
  }
  if (const auto node = plant.Find("covariance")) result.covariance = ReadCovariance(*node, names);
  if (const auto node = plant.Find("identification")) {
    node->ExpectMap();
    result.identification_yaml = node->ToYamlText();
  }
  return result;
}

// The `parameters` map: the model's Fields() table, each value with its unit as a comment.
template <typename Params>
JsonValue ParametersValue(const Params& parameters) {
  JsonValue out = JsonValue::EmptyObject();
  for (const auto& field : Params::Fields()) {
    out.Set(std::string(field.name), JsonValue(parameters.*(field.member)).Comment(std::string(field.unit)));
  }
  return out;
}

}  // namespace

std::string PlantModelName(const PlantModel& model) {
  switch (model.index()) {
    case 0:
      return std::string(kTwoLink);
    case 1:
      return std::string(kRig);
    default:
      return std::string(kRigidAxis);
  }
}

std::vector<std::string> PlantParameterNames(const PlantModel& model) {
  return std::visit([](const auto& m) { return NamesOf<std::decay_t<decltype(m.parameters())>>(); },
                    model);
}

PlantFile LoadPlantFile(const std::string& path) { return ReadPlant(YamlNode::LoadFile(path)); }

PlantFile ParsePlantFile(const std::string& text, const std::string& source_name) {
  return ReadPlant(YamlNode::Parse(text, source_name));
}

std::string FormatPlantFile(const PlantFile& plant) {
  JsonValue out = JsonValue::EmptyObject();
  if (!plant.rejected.empty()) out.Set("rejected", plant.rejected);
  out.Set("model", PlantModelName(plant.model));
  if (const auto* arm = std::get_if<models::TwoLinkFlexibleArm<double>>(&plant.model)) {
    out.Set("link_inertia", arm->link_inertia() == models::LinkInertia::kUniformRod ? kUniformRod
                                                                                     : kPointMass);
    out.Set("parameters", ParametersValue(arm->parameters()));
  } else if (const auto* rig = std::get_if<models::FlexibleJointRig<double>>(&plant.model)) {
    out.Set("gear_ratio", rig->constants().gear_ratio);
    out.Set("coulomb_velocity",
            JsonValue(rig->constants().coulomb_velocity).Comment("rad/s on the motor shaft"));
    out.Set("parameters", ParametersValue(rig->parameters()));
  } else {
    const auto& axis = std::get<models::RigidAxis<double>>(plant.model);
    out.Set("coulomb_velocity", axis.coulomb_velocity());
    out.Set("parameters", ParametersValue(axis.parameters()));
  }

  const std::vector<std::string> names = PlantParameterNames(plant.model);
  if (!plant.uncertainty.empty()) {
    for (const auto& [name, sigma] : plant.uncertainty) {
      NINATUNE_CHECK(std::find(names.begin(), names.end(), name) != names.end(),
                     fmt::format("uncertainty of unknown parameter '{}'", name));
    }
    JsonValue uncertainty = JsonValue::EmptyObject();
    for (const std::string& name : names) {
      if (const auto it = plant.uncertainty.find(name); it != plant.uncertainty.end()) {
        uncertainty.Set(name, it->second);
      }
    }
    out.Set("uncertainty", std::move(uncertainty).Comment("1-sigma"));
  }
  if (!plant.covariance.empty()) {
    NINATUNE_CHECK(plant.covariance.size() == names.size(), "covariance must be n x n");
    JsonValue rows = JsonValue::EmptyArray();
    for (const std::vector<double>& row : plant.covariance) {
      NINATUNE_CHECK(row.size() == names.size(), "covariance must be n x n");
      rows.Append(JsonValue(row).Flow());
    }
    out.Set("covariance", std::move(rows).Comment("parameter order: " + Join(names)));
  }
  if (!plant.identification_yaml.empty()) {
    out.Set("identification", JsonValue::CarriedYaml(plant.identification_yaml));
  }
  const char* header =
      plant.rejected.empty()
          ? "# Plant model (ninatune plant file, DESIGN.md section 9).\n"
          : "# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for\n"
            "# inspection only, not a result; plant.rejected says why, and no command reads the\n"
            "# file while that key is there.\n";
  return header + FormatYaml(JsonValue(JsonValue::Object{{"plant", std::move(out)}}));
}

void WritePlantFile(const std::string& path, const PlantFile& plant) {
  WriteFileAtomically(path, FormatPlantFile(plant));
}

models::FlexiblePlant FlexiblePlantOrThrow(const PlantFile& plant, const std::string& file) {
  if (const auto* arm = std::get_if<models::TwoLinkFlexibleArm<double>>(&plant.model)) return *arm;
  if (const auto* rig = std::get_if<models::FlexibleJointRig<double>>(&plant.model)) return *rig;
  throw core::InputError(file, 0, "plant.model",
                         "expected a flexible-joint plant (two_link_flexible_arm or "
                         "flexible_joint_rig) for the NINA cascade, found rigid_axis");
}

}  // namespace ninatune::io
