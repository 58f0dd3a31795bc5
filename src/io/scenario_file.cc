#include "src/io/scenario_file.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "src/core/input_error.h"
#include "src/core/time_grid.h"
#include "src/io/atomic_file.h"
#include "src/io/reference_csv.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"

namespace ninatune::io {
namespace {

namespace fs = std::filesystem;
using controllers::MultisineComponent;
using controllers::MultisineReference;
using controllers::RampSwingReference;
using controllers::ReferenceSpec;
using controllers::SinusoidReference;
using controllers::StepReference;
using controllers::TableReference;
using simulation::Disturbance;
using simulation::MeasurementNoise;
using simulation::Scenario;

const NumberRule kAny = NumberRule::Any();
const NumberRule kPositive = NumberRule::Positive();
const NumberRule kNonNegative = NumberRule::NonNegative();

void CheckIncreasing(const YamlNode& node, const std::vector<double>& time) {
  for (std::size_t k = 1; k < time.size(); ++k) {
    if (!(time[k] > time[k - 1])) {
      node.Elements()[k].Fail(fmt::format("time must be strictly increasing: {} follows {}",
                                          FormatDouble(time[k]), FormatDouble(time[k - 1])));
    }
  }
}

ReferenceSpec ReadReference(const YamlNode& node, const fs::path& base_directory) {
  node.ExpectMap();
  const std::string type =
      node.Get("type").AsChoice({"sinusoid", "step", "ramp_swing", "multisine", "csv", "table"});
  ReferenceSpec spec;
  if (type == "sinusoid") {
    node.ExpectKeys(
        {"type", "prefilter_bandwidth", "offset", "amplitude", "angular_frequency", "phase"});
    SinusoidReference s;
    s.offset = node.GetDoubleOr("offset", 0.0);
    s.amplitude = node.GetDouble("amplitude");
    s.angular_frequency = node.GetDouble("angular_frequency", kNonNegative);
    s.phase = node.GetDoubleOr("phase", 0.0);
    spec.shape = s;
  } else if (type == "step") {
    node.ExpectKeys({"type", "prefilter_bandwidth", "initial", "final", "time"});
    StepReference s;
    s.initial = node.GetDoubleOr("initial", 0.0);
    s.final = node.GetDouble("final");
    s.time = node.GetDoubleOr("time", 0.0, kNonNegative);
    spec.shape = s;
  } else if (type == "ramp_swing") {
    node.ExpectKeys({"type", "prefilter_bandwidth", "start", "ramp_start_time", "rate", "target",
                     "amplitude", "frequency"});
    RampSwingReference s;
    s.start = node.GetDoubleOr("start", 0.0);
    s.ramp_start_time = node.GetDoubleOr("ramp_start_time", 0.0, kNonNegative);
    s.rate = node.GetDouble("rate", kPositive);
    s.target = node.GetDouble("target");
    s.amplitude = node.GetDoubleOr("amplitude", 0.0);
    s.frequency = node.GetDoubleOr("frequency", 0.0, kNonNegative);
    spec.shape = s;
  } else if (type == "multisine") {
    node.ExpectKeys({"type", "prefilter_bandwidth", "offset", "components"});
    MultisineReference s;
    s.offset = node.GetDoubleOr("offset", 0.0);
    const YamlNode components = node.Get("components");
    for (const YamlNode& c : components.Elements()) {
      c.ExpectKeys({"amplitude", "frequency", "phase"});
      MultisineComponent component;
      component.amplitude = c.GetDouble("amplitude");
      component.frequency = c.GetDouble("frequency", kNonNegative);
      component.phase = c.GetDoubleOr("phase", 0.0);
      s.components.push_back(component);
    }
    if (s.components.empty()) components.Fail("expected at least one component, found none");
    spec.shape = s;
  } else if (type == "csv") {
    node.ExpectKeys({"type", "prefilter_bandwidth", "file", "column"});
    const YamlNode file = node.Get("file");
    fs::path path = file.AsString();
    if (path.is_relative()) path = base_directory / path;
    std::error_code error;
    if (!fs::is_regular_file(path, error)) {
      file.Fail(
          fmt::format("the reference file '{}' does not exist or is not a file", path.string()));
    }
    spec.shape = ReadReferenceCsv(path.string(), node.GetStringOr("column", "r"));
  } else {
    node.ExpectKeys({"type", "prefilter_bandwidth", "time", "value"});
    TableReference s;
    s.source = fmt::format("{}:{}", node.file(), node.line());
    const YamlNode time = node.Get("time");
    s.time = time.AsDoubleList();
    if (s.time.size() < 2) {
      time.Fail(
          fmt::format("a reference table needs at least two samples, found {}", time.Describe()));
    }
    CheckIncreasing(time, s.time);
    s.value = node.Get("value").AsDoubleList(kAny, s.time.size());
    spec.shape = s;
  }
  spec.prefilter_bandwidth = node.GetDoubleOr("prefilter_bandwidth", 0.0, kNonNegative);
  return spec;
}

Disturbance ReadDisturbance(const YamlNode& node) {
  node.ExpectKeys({"joint", "magnitude", "start", "stop"});
  Disturbance d;
  d.joint = node.Get("joint").AsInt(1) - 1;
  d.magnitude = node.GetDouble("magnitude");
  d.start = node.GetDoubleOr("start", 0.0, kNonNegative);
  if (const auto stop = node.Find("stop")) {
    d.stop = stop->AsDouble();
    if (!(d.stop > d.start)) {
      stop->Fail(fmt::format("expected a stop time after start ({}), found {}",
                             FormatDouble(d.start), FormatDouble(d.stop)));
    }
  }
  return d;
}

MeasurementNoise ReadNoise(const YamlNode& node) {
  node.ExpectKeys({"load_position_std", "motor_position_std", "load_velocity_std",
                   "motor_velocity_std", "load_encoder_counts", "motor_encoder_counts",
                   "velocity_source", "seed"});
  MeasurementNoise n;
  n.load_position_std = node.GetDoubleOr("load_position_std", 0.0, kNonNegative);
  n.motor_position_std = node.GetDoubleOr("motor_position_std", 0.0, kNonNegative);
  n.load_velocity_std = node.GetDoubleOr("load_velocity_std", 0.0, kNonNegative);
  n.motor_velocity_std = node.GetDoubleOr("motor_velocity_std", 0.0, kNonNegative);
  if (const auto c = node.Find("load_encoder_counts")) n.load_encoder_counts = c->AsInt(0);
  if (const auto c = node.Find("motor_encoder_counts")) n.motor_encoder_counts = c->AsInt(0);
  if (const auto v = node.Find("velocity_source")) {
    n.velocity_source = v->AsChoice({"state", "difference"}) == "difference"
                            ? MeasurementNoise::VelocitySource::kDifference
                            : MeasurementNoise::VelocitySource::kState;
  }
  if (const auto seed = node.Find("seed")) n.seed = seed->AsUint64();
  return n;
}

Scenario ReadScenario(const YamlNode& root) {
  root.ExpectKeys({"scenario"});
  const YamlNode node = root.Get("scenario");
  node.ExpectKeys({"name", "duration", "output_period", "steady_state_start",
                   "estimation_steady_start", "reference", "initial_state", "disturbances",
                   "perturbation", "noise"});
  Scenario s;
  const fs::path file(node.file());
  s.name = node.GetStringOr("name", file.stem().string());
  if (s.name.empty()) node.Get("name").Fail("expected a non-empty scenario name");
  s.duration = node.GetDouble("duration", kPositive);
  const NumberRule within = NumberRule::Between(0.0, s.duration);
  if (const auto period = node.Find("output_period")) {
    s.output_period = period->AsDouble(kPositive);
    if (const std::string problem = core::PeriodProblem(s.output_period, s.duration,
                                                        core::GridKind::kSamples, "output period");
        !problem.empty()) {
      period->Fail(problem);
    }
  } else if (const std::string problem = core::PeriodProblem(
                 s.output_period, s.duration, core::GridKind::kSamples, "output period");
             !problem.empty()) {
    node.Get("duration").Fail(problem + " (the default output_period)");
  }
  s.steady_state_start = node.GetDoubleOr("steady_state_start", s.steady_state_start, within);
  s.estimation_steady_start =
      node.GetDoubleOr("estimation_steady_start", s.estimation_steady_start, within);

  const YamlNode references = node.Get("reference");
  for (const YamlNode& entry : references.Elements()) {
    s.reference.push_back(ReadReference(entry, file.parent_path()));
  }
  if (s.reference.empty()) references.Fail("expected one reference per joint, found none");

  if (const auto initial = node.Find("initial_state")) {
    initial->ExpectKeys({"q", "q_dot", "motor", "motor_dot"});
    auto list = [&](std::string_view key) {
      const auto child = initial->Find(key);
      return child ? child->AsDoubleList() : std::vector<double>{};
    };
    s.initial.q = list("q");
    s.initial.q_dot = list("q_dot");
    s.initial.motor = list("motor");
    s.initial.motor_dot = list("motor_dot");
  }
  if (const auto disturbances = node.Find("disturbances")) {
    for (const YamlNode& entry : disturbances->Elements()) {
      s.disturbances.push_back(ReadDisturbance(entry));
    }
  }
  if (const auto perturbation = node.Find("perturbation")) {
    perturbation->ExpectKeys({"load_scale", "link_length_scale", "stiffness_scale"});
    models::PlantPerturbation& p = s.perturbation;
    p.load_scale = perturbation->GetDoubleOr("load_scale", 1.0, kPositive);
    p.link_length_scale = perturbation->GetDoubleOr("link_length_scale", 1.0, kPositive);
    p.stiffness_scale = perturbation->GetDoubleOr("stiffness_scale", 1.0, kPositive);
  }
  if (const auto noise = node.Find("noise")) s.noise = ReadNoise(*noise);
  return s;
}

std::string List(const std::vector<double>& values) {
  std::string cells;
  for (const double v : values) cells += (cells.empty() ? "" : ", ") + FormatDouble(v);
  return "[" + cells + "]";
}

// The fields of each reference shape, in the file's order, without the braces.
std::string ShapeFields(const SinusoidReference& shape) {
  return fmt::format("type: sinusoid, offset: {}, amplitude: {}, angular_frequency: {}, phase: {}",
                     FormatDouble(shape.offset), FormatDouble(shape.amplitude),
                     FormatDouble(shape.angular_frequency), FormatDouble(shape.phase));
}

std::string ShapeFields(const StepReference& shape) {
  return fmt::format("type: step, initial: {}, final: {}, time: {}", FormatDouble(shape.initial),
                     FormatDouble(shape.final), FormatDouble(shape.time));
}

std::string ShapeFields(const RampSwingReference& shape) {
  return fmt::format(
      "type: ramp_swing, start: {}, ramp_start_time: {}, rate: {}, target: {}, amplitude: {}, "
      "frequency: {}",
      FormatDouble(shape.start), FormatDouble(shape.ramp_start_time), FormatDouble(shape.rate),
      FormatDouble(shape.target), FormatDouble(shape.amplitude), FormatDouble(shape.frequency));
}

std::string ShapeFields(const MultisineReference& shape) {
  std::string components;
  for (const MultisineComponent& c : shape.components) {
    components += fmt::format("{}{{amplitude: {}, frequency: {}, phase: {}}}",
                              components.empty() ? "" : ", ", FormatDouble(c.amplitude),
                              FormatDouble(c.frequency), FormatDouble(c.phase));
  }
  return fmt::format("type: multisine, offset: {}, components: [{}]", FormatDouble(shape.offset),
                     components);
}

std::string ShapeFields(const TableReference& shape) {
  return fmt::format("type: table, time: {}, value: {}", List(shape.time), List(shape.value));
}

// One reference entry as a flow map: the shape's fields, then the prefilter when set.
std::string FormatReference(const ReferenceSpec& spec) {
  std::string fields =
      std::visit([](const auto& shape) { return ShapeFields(shape); }, spec.shape);
  if (spec.prefilter_bandwidth != 0.0 || std::signbit(spec.prefilter_bandwidth)) {
    fields += fmt::format(", prefilter_bandwidth: {}", FormatDouble(spec.prefilter_bandwidth));
  }
  return "{" + fields + "}";
}

[[noreturn]] void FailFit(const std::string& file, const std::string& key,
                          const std::string& message) {
  throw core::InputError(file, 0, key, message);
}

}  // namespace

Scenario LoadScenarioFile(const std::string& path) {
  return ReadScenario(YamlNode::LoadFile(path));
}

Scenario ParseScenarioFile(const std::string& text, const std::string& source_name) {
  return ReadScenario(YamlNode::Parse(text, source_name));
}

std::string FormatScenarioFile(const Scenario& s) {
  const auto f = [](double v) { return FormatDouble(v); };
  std::string out = "# Simulation scenario (ninatune scenario file).\nscenario:\n";
  out += fmt::format("  name: {}\n", QuoteYamlString(s.name));
  out += fmt::format("  duration: {}  # s\n", f(s.duration));
  out += fmt::format("  output_period: {}  # s\n", f(s.output_period));
  // The metric windows only when not the defaults, which may lie beyond a short duration.
  const Scenario defaults;
  if (s.steady_state_start != defaults.steady_state_start) {
    out += fmt::format("  steady_state_start: {}  # t_M1, s\n", f(s.steady_state_start));
  }
  if (s.estimation_steady_start != defaults.estimation_steady_start) {
    out += fmt::format("  estimation_steady_start: {}  # t_M2, s\n", f(s.estimation_steady_start));
  }
  out += "  reference:  # per joint\n";
  for (const ReferenceSpec& spec : s.reference) out += "    - " + FormatReference(spec) + "\n";
  const simulation::InitialCondition& init = s.initial;
  if (!init.q.empty() || !init.q_dot.empty() || !init.motor.empty() || !init.motor_dot.empty()) {
    out += "  initial_state:\n";
    if (!init.q.empty()) out += fmt::format("    q: {}\n", List(init.q));
    if (!init.q_dot.empty()) out += fmt::format("    q_dot: {}\n", List(init.q_dot));
    if (!init.motor.empty()) out += fmt::format("    motor: {}\n", List(init.motor));
    if (!init.motor_dot.empty()) out += fmt::format("    motor_dot: {}\n", List(init.motor_dot));
  }
  if (!s.disturbances.empty()) {
    out += "  disturbances:  # link-side torque, N m; joint from 1\n";
    for (const Disturbance& d : s.disturbances) {
      out += fmt::format("    - {{joint: {}, magnitude: {}, start: {}", d.joint + 1, f(d.magnitude),
                         f(d.start));
      if (!std::isinf(d.stop)) out += fmt::format(", stop: {}", f(d.stop));
      out += "}\n";
    }
  }
  if (!s.perturbation.IsNominal()) {
    out += fmt::format(
        "  perturbation: {{load_scale: {}, link_length_scale: {}, "
        "stiffness_scale: {}}}\n",
        f(s.perturbation.load_scale), f(s.perturbation.link_length_scale),
        f(s.perturbation.stiffness_scale));
  }
  const MeasurementNoise& n = s.noise;
  if (!n.IsClean() || n.seed != MeasurementNoise().seed) {
    out += "  noise:\n";
    out += fmt::format("    load_position_std: {}\n", f(n.load_position_std));
    out += fmt::format("    motor_position_std: {}\n", f(n.motor_position_std));
    out += fmt::format("    load_velocity_std: {}\n", f(n.load_velocity_std));
    out += fmt::format("    motor_velocity_std: {}\n", f(n.motor_velocity_std));
    out += fmt::format("    load_encoder_counts: {}\n", n.load_encoder_counts);
    out += fmt::format("    motor_encoder_counts: {}\n", n.motor_encoder_counts);
    out += fmt::format("    velocity_source: {}\n",
                       n.velocity_source == MeasurementNoise::VelocitySource::kDifference
                           ? "difference"
                           : "state");
    out += fmt::format("    seed: {}\n", n.seed);
  }
  return out;
}

void WriteScenarioFile(const std::string& path, const Scenario& scenario) {
  WriteFileAtomically(path, FormatScenarioFile(scenario));
}

void CheckScenarioFitsPlant(const Scenario& s, int num_joints, const std::string& file) {
  const std::size_t n = static_cast<std::size_t>(num_joints);
  if (s.reference.size() != n) {
    FailFit(file, "scenario.reference",
            fmt::format("the plant has {} joint{}, so expected {} reference entr{}, found {}",
                        num_joints, num_joints == 1 ? "" : "s", num_joints,
                        num_joints == 1 ? "y" : "ies", s.reference.size()));
  }
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const int joint = s.disturbances[i].joint;
    if (joint < 0 || joint >= num_joints) {
      FailFit(file, fmt::format("scenario.disturbances[{}].joint", i),
              fmt::format("expected a joint in 1..{}, found {}", num_joints, joint + 1));
    }
  }
  const std::pair<const char*, const std::vector<double>*> lists[] = {
      {"q", &s.initial.q},
      {"q_dot", &s.initial.q_dot},
      {"motor", &s.initial.motor},
      {"motor_dot", &s.initial.motor_dot}};
  for (const auto& [key, values] : lists) {
    if (!values->empty() && values->size() != n) {
      FailFit(file, fmt::format("scenario.initial_state.{}", key),
              fmt::format("expected {} value{} (one per joint), found {}", num_joints,
                          num_joints == 1 ? "" : "s", values->size()));
    }
  }
}

void CheckScenarioFitsPlant(const Scenario& scenario, const models::FlexiblePlant& plant,
                            const std::string& file) {
  CheckScenarioFitsPlant(scenario, models::NumJoints(plant), file);
  if (std::holds_alternative<models::FlexibleJointRig<double>>(plant) &&
      scenario.perturbation.link_length_scale != 1.0) {
    FailFit(file, "scenario.perturbation.link_length_scale",
            fmt::format("the flexible_joint_rig has no link length to scale: expected 1, found {}",
                        FormatDouble(scenario.perturbation.link_length_scale)));
  }
}

}  // namespace ninatune::io
