#include "tuners/stability_block.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "src/core/hash.h"
#include "src/io/yaml_reader.h"
#include "tuners/objective.h"
#include "tuners/theorem2_bound.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {
namespace {

using controllers::NinaGains;

// A number of the block as written by StabilityYaml (`.inf`, `-.inf` and `.nan` allowed).
double BlockNumber(const io::YamlNode& node, std::string_view key) {
  const io::YamlNode value = node.Get(key);
  const std::string text = value.IsScalar() ? value.AsString() : std::string();
  if (text == ".inf" || text == "+.inf") return std::numeric_limits<double>::infinity();
  if (text == "-.inf") return -std::numeric_limits<double>::infinity();
  if (text == ".nan") return std::numeric_limits<double>::quiet_NaN();
  return value.AsDouble();
}

void CompareGains(const io::YamlNode& computed_for, const controllers::ControllerConfig& file,
                  StabilityBlockCheck* check) {
  computed_for.ExpectMap();
  const std::vector<std::string> names = SubsystemNames(file);
  for (const std::string& name : names) {
    const NinaGains<double>* now = FindGains(file, name);
    const std::optional<io::YamlNode> then = computed_for.Find(name);
    if (!then) {
      check->changes.push_back(name + ": not in the stability block (the file has more subsystems)");
      continue;
    }
    for (const auto& field : NinaGains<double>::Fields()) {
      const double old_value = BlockNumber(*then, field.name);
      const double new_value = now->*(field.member);
      if (old_value != new_value) {
        check->changes.push_back(fmt::format("{}.{}: {} in the stability block, {} in the file",
                                             name, field.name, io::FormatDouble(old_value),
                                             io::FormatDouble(new_value)));
      }
    }
  }
  for (const std::string& key : computed_for.Keys()) {
    if (FindGains(file, key) == nullptr) {
      check->changes.push_back(key + ": in the stability block, not in the file");
    }
  }
}

void Reevaluate(const io::YamlNode& block, const controllers::ControllerConfig& file,
                StabilityBlockCheck* check) {
  const double margin = block.Has("required_relative_margin")
                            ? block.GetDouble("required_relative_margin", io::NumberRule::NonNegative())
                            : 0.0;
  const std::optional<io::YamlNode> list = block.Find("subsystems");
  if (!list) {
    check->violations.push_back("the stability block lists no subsystems (no W_s, F_s to check)");
    return;
  }
  std::vector<std::string> seen;
  for (const io::YamlNode& entry : list->Elements()) {
    const std::string name = entry.GetString("name");
    const NinaGains<double>* gains = FindGains(file, name);
    if (gains == nullptr) {
      entry.Get("name").Fail("the stability block names a subsystem the gains do not have");
    }
    seen.push_back(name);
    NonlinearityBounds bounds;
    bounds.alternating = BlockNumber(entry, "W_s");
    bounds.steady = BlockNumber(entry, "F_s");
    const Theorem2Check c = CheckTheorem2(*gains, bounds, margin);
    if (!c.holds) {
      check->violations.push_back(fmt::format(
          "{}: Theorem 2 (37) fails for the file's gains with the block's W_s = {}, F_s = {}: "
          "K = {} is not above (1 + {}) K_min = {}",
          name, io::FormatDouble(bounds.alternating), io::FormatDouble(bounds.steady),
          io::FormatDouble(gains->K), io::FormatDouble(margin),
          io::FormatDouble((1.0 + margin) * c.k_min)));
    }
  }
  for (const std::string& name : SubsystemNames(file)) {
    if (std::find(seen.begin(), seen.end(), name) == seen.end()) {
      check->violations.push_back(name + ": no Theorem-2 entry in the stability block");
    }
  }
}

}  // namespace

std::string ControllerHash(const controllers::ControllerConfig& controller) {
  return core::HashText(io::FormatGainsFile({controller, "", ""}));
}

void AddStabilityBinding(const controllers::ControllerConfig& controller, io::JsonValue* block) {
  block->Set("gains_hash", io::JsonValue(ControllerHash(controller)).Quoted());
  if (controller.type != controllers::ControllerType::kNina) return;
  io::JsonValue computed_for = io::JsonValue::EmptyObject();
  for (const std::string& name : SubsystemNames(controller)) {
    const NinaGains<double>* g = FindGains(controller, name);
    io::JsonValue fields = io::JsonValue::EmptyObject();
    for (const auto& field : NinaGains<double>::Fields()) {
      fields.Set(std::string(field.name), g->*(field.member));
    }
    computed_for.Set(name, std::move(fields).Flow());
  }
  block->Set("computed_for", std::move(computed_for));
}

StabilityBlockCheck CheckStabilityBlock(const io::GainsFile& gains, const std::string& source) {
  StabilityBlockCheck check;
  if (gains.stability_yaml.empty()) return check;
  check.has_block = true;
  const io::YamlNode block = io::YamlNode::Parse(gains.stability_yaml, source + " (stability)");
  check.claims_holds = block.Has("holds") && block.Get("holds").AsBool();
  const std::string hash = ControllerHash(gains.controller);
  check.has_hash = block.Has("gains_hash");
  if (!check.has_hash) {
    // Nothing to compare; the inequality is still re-evaluated below.
  } else if (block.GetString("gains_hash") != hash) {
    const std::size_t before = check.changes.size();
    if (const std::optional<io::YamlNode> computed_for = block.Find("computed_for")) {
      CompareGains(*computed_for, gains.controller, &check);
    }
    if (check.changes.size() == before) {
      check.changes.push_back(
          "the controller block differs from the one the stability block was computed for "
          "(sample_time, inverse_map, torque_limit, conditional_integration or an initial "
          "estimate)");
    }
    check.changes.push_back(fmt::format("gains_hash: {} in the stability block, {} for the file's gains",
                                        block.GetString("gains_hash"), hash));
  }
  if (gains.controller.type == controllers::ControllerType::kNina) {
    Reevaluate(block, gains.controller, &check);
  }
  return check;
}

}  // namespace ninatune::tuners
