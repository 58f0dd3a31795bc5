#include "src/io/compare_file.h"

#include <fmt/format.h>
#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <vector>

#include "src/core/check.h"
#include "src/core/time_grid.h"
#include "src/io/yaml_reader.h"

namespace ninatune::io {
namespace {

bool IsPlainName(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  }
  return true;
}

}  // namespace

CompareConfig LoadCompareFile(const std::string& path) {
  const YamlNode root = YamlNode::LoadFile(path);
  root.ExpectKeys({"compare"});
  const YamlNode node = root.Get("compare");
  node.ExpectKeys({"name", "plant", "scenario", "mode", "sample_time", "integrator", "controllers",
                   "sweep", "recovery_tolerance_deg"});
  CompareConfig config;
  config.name = node.GetString("name");
  config.plant_path = ReferencedFile(node.Get("plant"), "a plant file");
  config.scenario_path = ReferencedFile(node.Get("scenario"), "a scenario file");
  if (node.Has("mode")) {
    config.options.mode = static_cast<simulation::ControlMode>(
        node.Get("mode").AsChoiceIndex(simulation::kControlModeNames));
  }
  if (config.options.mode == simulation::ControlMode::kSampled) {
    config.options.sample_time = node.GetDouble("sample_time", NumberRule::Positive());
  } else if (node.Has("sample_time")) {
    node.Get("sample_time").Fail("sample_time is only used with mode: sampled");
  }
  if (const auto integrator = node.Find("integrator")) {
    integrator->ExpectKeys({"kind", "rk4_step", "rtol", "atol", "max_steps"});
    const std::string kind = integrator->Get("kind").AsChoice({"cvode", "rk4"});
    simulation::IntegratorOptions& o = config.options.integrator;
    o.kind = kind == "rk4" ? simulation::IntegratorKind::kRk4 : simulation::IntegratorKind::kCvode;
    o.rk4_step = integrator->GetDoubleOr("rk4_step", o.rk4_step, NumberRule::Positive());
    o.relative_tolerance = integrator->GetDoubleOr("rtol", o.relative_tolerance, NumberRule::Positive());
    o.absolute_tolerance = integrator->GetDoubleOr("atol", o.absolute_tolerance, NumberRule::Positive());
    if (const auto steps = integrator->Find("max_steps")) {
      // CVODE steps of one run; bounded like every step count (core/time_grid.h).
      o.max_steps = steps->AsInt(1);
      const double limit = core::GridLimit(core::GridKind::kSteps);
      if (static_cast<double>(o.max_steps) > limit) {
        steps->Fail(fmt::format("expected at most {:.0f} steps, found {} (set NINATUNE_MAX_STEPS=<count> "
                                "to raise the limit)",
                                limit, o.max_steps));
      }
    }
  }
  const YamlNode list = node.Get("controllers");
  std::set<std::string> names;
  for (const YamlNode& entry : list.Elements()) {
    entry.ExpectKeys({"name", "gains"});
    CompareRun run;
    run.name = entry.GetString("name");
    if (!IsPlainName(run.name)) {
      entry.Get("name").Fail(fmt::format(
          "expected a plain name (letters, digits, _ or -; it names a directory), found '{}'", run.name));
    }
    if (!names.insert(run.name).second) {
      entry.Get("name").Fail(fmt::format("duplicate controller name '{}'", run.name));
    }
    run.gains_path = ReferencedFile(entry.Get("gains"), "a gains file");
    config.controllers.push_back(run);
  }
  if (config.controllers.empty()) list.Fail("expected at least one controller, found none");
  if (const auto sweep = node.Find("sweep")) {
    sweep->ExpectKeys({"parameter", "values"});
    CompareSweep s;
    s.parameter = sweep->Get("parameter").AsChoice({"load_scale", "link_length_scale", "stiffness_scale"});
    const YamlNode values = sweep->Get("values");
    s.values = values.AsDoubleList(NumberRule::Positive());
    if (s.values.empty()) values.Fail("expected at least one value, found none");
    // The run directory's name -> the value that named it first, as written.
    std::map<std::string, std::string> directories;
    const std::vector<YamlNode> written = values.Elements();
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      const std::string directory = SweepDirectoryName(s.parameter, s.values[i]);
      const std::string text = written[i].AsString();
      const auto [first, inserted] = directories.emplace(directory, text);
      if (inserted) continue;
      const auto earlier = std::find(s.values.begin(), s.values.end(), s.values[i]);
      values.Fail(fmt::format(
          "the values {} and {} both name the run directory '{}'{}", first->second, text,
          directory,
          earlier < s.values.begin() + static_cast<std::ptrdiff_t>(i)
              ? " (the same value twice)"
              : " (the name keeps six significant digits)"));
    }
    config.sweep = s;
  }
  config.recovery_tolerance_deg =
      node.GetDoubleOr("recovery_tolerance_deg", config.recovery_tolerance_deg, NumberRule::Positive());
  return config;
}

std::string SweepDirectoryName(const std::string& parameter, double value) {
  return fmt::format("{}_{:g}", parameter, value);
}

void ApplySweepValue(const std::string& parameter, double value, simulation::Scenario* scenario) {
  models::PlantPerturbation& p = scenario->perturbation;
  if (parameter == "load_scale") {
    p.load_scale = value;
  } else if (parameter == "link_length_scale") {
    p.link_length_scale = value;
  } else {
    NINATUNE_CHECK(parameter == "stiffness_scale", "unknown sweep parameter " + parameter);
    p.stiffness_scale = value;
  }
}

}  // namespace ninatune::io
