#include "tuners/tuning_problem.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <type_traits>
#include <variant>

#include "src/core/check.h"
#include "src/core/input_error.h"
#include "src/core/time_grid.h"
#include "src/io/scenario_file.h"
#include "src/io/text_file.h"
#include "src/io/yaml_reader.h"
#include "tuners/plant_sampling.h"
#include "tuners/search_cmaes.h"

namespace ninatune::tuners {
namespace {

namespace fs = std::filesystem;
using io::NumberRule;
using io::YamlNode;

bool IsGainName(const std::string& name) {
  for (const std::string_view n : controllers::NinaGains<double>::Names()) {
    if (n == name) return true;
  }
  return false;
}

// The enum whose name (in `names`, enum order) the node holds.
template <typename Enum, std::size_t N>
Enum ReadChoice(const YamlNode& node, const std::array<std::string_view, N>& names) {
  return static_cast<Enum>(node.AsChoiceIndex(names));
}

template <typename Enum, std::size_t N>
std::string_view NameIn(const std::array<std::string_view, N>& names, Enum value) {
  const auto index = static_cast<std::size_t>(value);
  NINATUNE_CHECK(index < N, "an enum value has a name");
  return names[index];
}

ObjectiveTerm ReadTerm(const YamlNode& node) {
  node.ExpectKeys({"weight", "scale"});
  ObjectiveTerm t;
  t.weight = node.GetDoubleOr("weight", 0.0, NumberRule::NonNegative());
  t.scale = node.GetDoubleOr("scale", 1.0, NumberRule::Positive());
  return t;
}

// The `objective` block (terms, aggregation, failure penalty) and the `theorem2` block.
ObjectiveSpec ReadObjective(const YamlNode& t) {
  ObjectiveSpec out;
  const YamlNode node = t.Get("objective");
  node.ExpectKeys({"aggregation", "terms", "failure_penalty"});
  if (node.Has("aggregation")) {
    out.aggregation = ReadChoice<Aggregation>(node.Get("aggregation"), kAggregationNames);
  }
  out.failure_penalty = node.GetDoubleOr("failure_penalty", 1000.0, NumberRule::Positive());
  const YamlNode terms = node.Get("terms");
  std::vector<std::string> keys;
  for (const ObjectiveTermField& field : kObjectiveTermFields) keys.emplace_back(field.key);
  terms.ExpectKeys(keys);
  double total = 0.0;
  for (const ObjectiveTermField& field : kObjectiveTermFields) {
    ObjectiveTerm& term = out.*field.member;
    if (terms.Has(field.key)) term = ReadTerm(terms.Get(field.key));
    total += term.weight;
  }
  if (total <= 0.0) terms.Fail("expected at least one term with a weight > 0");
  if (const auto th = t.Find("theorem2")) {
    th->ExpectKeys({"margin", "window", "safety_factor"});
    out.theorem2_margin = th->GetDoubleOr("margin", 0.1, NumberRule::NonNegative());
    out.theorem2.window = th->GetDoubleOr("window", 0.1, NumberRule::Positive());
    out.theorem2.safety_factor = th->GetDoubleOr("safety_factor", 1.0, NumberRule::Positive());
  }
  return out;
}

void ReadSearch(const YamlNode& node, SearchSpec* s) {
  node.ExpectKeys({"seed", "max_evals", "wall_time", "lhs_points", "global", "local"});
  if (node.Has("seed")) s->seed = node.Get("seed").AsUint64();
  if (node.Has("max_evals")) s->max_evals = node.Get("max_evals").AsInt(1);
  s->wall_time = node.GetDoubleOr("wall_time", 0.0, NumberRule::NonNegative());
  if (node.Has("lhs_points")) s->lhs_points = node.Get("lhs_points").AsInt(0);
  if (const auto g = node.Find("global")) {
    g->ExpectKeys(
        {"algorithm", "evals", "population", "sigma", "sigma_of", "resamples", "from",
         "restarts", "stall", "growth"});
    if (g->Has("from")) s->global_from = ReadChoice<CmaesStart>(g->Get("from"), kCmaesStartNames);
    if (g->Has("sigma_of")) {
      s->global_sigma_of = ReadChoice<SigmaOf>(g->Get("sigma_of"), kSigmaOfNames);
    }
    if (g->Has("algorithm")) {
      s->global_algorithm =
          ReadChoice<GlobalAlgorithm>(g->Get("algorithm"), kGlobalAlgorithmNames);
    }
    if (g->Has("sigma")) {
      s->global_sigma = g->Get("sigma").AsDouble(NumberRule::Positive());
      if (s->global_sigma > 1.0) g->Get("sigma").Fail("expected a fraction of the range in (0, 1]");
    }
    if (g->Has("evals")) s->global_evals = g->Get("evals").AsInt(0);
    if (g->Has("population")) s->global_population = g->Get("population").AsInt(0);
    if (g->Has("resamples")) s->global_resamples = g->Get("resamples").AsInt(0);
    if (g->Has("restarts")) s->global_restarts = g->Get("restarts").AsInt(0);
    if (g->Has("stall")) s->global_stall = g->Get("stall").AsInt(1);
    if (g->Has("growth")) s->global_growth = g->Get("growth").AsInt(1, kMaxCmaesGrowth);
    for (const char* key : {"restarts", "stall", "growth"}) {
      if (g->Has(key) && s->global_algorithm != GlobalAlgorithm::kCmaes) {
        g->Get(key).Fail("restarts a CMA-ES run: only with `algorithm: cmaes`");
      }
    }
  }
  if (const auto l = node.Find("local")) {
    l->ExpectKeys({"algorithm", "evals", "starts", "constraints", "restarts", "step", "step_of"});
    if (l->Has("algorithm")) {
      s->local_algorithm = ReadChoice<LocalAlgorithm>(l->Get("algorithm"), kLocalAlgorithmNames);
    }
    if (l->Has("evals")) s->local_evals = l->Get("evals").AsInt(0);
    if (l->Has("starts")) s->local_starts = l->Get("starts").AsInt(0);
    if (l->Has("constraints")) {
      s->local_constraints =
          ReadChoice<LocalConstraints>(l->Get("constraints"), kLocalConstraintsNames);
    }
    if (l->Has("step_of")) {
      s->local_step_of = ReadChoice<LocalStepOf>(l->Get("step_of"), kLocalStepOfNames);
    }
    if (l->Has("restarts")) s->local_restarts = l->Get("restarts").AsInt(0);
    if (l->Has("step")) {
      s->local_step = l->Get("step").AsDouble(NumberRule::Positive());
      if (s->local_step > 1.0) l->Get("step").Fail("expected a fraction of the range in (0, 1]");
    }
  }
}

}  // namespace

// Every enum value has its name, in enum order (the last value closes each table).
static_assert(kGlobalAlgorithmNames.size() == static_cast<std::size_t>(GlobalAlgorithm::kNone) + 1);
static_assert(kLocalAlgorithmNames.size() == static_cast<std::size_t>(LocalAlgorithm::kNone) + 1);
static_assert(kLocalConstraintsNames.size() ==
              static_cast<std::size_t>(LocalConstraints::kPenalty) + 1);
static_assert(kSigmaOfNames.size() == static_cast<std::size_t>(SigmaOf::kShortest) + 1);
static_assert(kCmaesStartNames.size() == static_cast<std::size_t>(CmaesStart::kCentre) + 1);
static_assert(kLocalStepOfNames.size() == static_cast<std::size_t>(LocalStepOf::kCmaes) + 1);

std::string_view GlobalAlgorithmName(GlobalAlgorithm algorithm) {
  return NameIn(kGlobalAlgorithmNames, algorithm);
}
std::string_view LocalAlgorithmName(LocalAlgorithm algorithm) {
  return NameIn(kLocalAlgorithmNames, algorithm);
}
std::string_view LocalConstraintsName(LocalConstraints constraints) {
  return NameIn(kLocalConstraintsNames, constraints);
}
std::string_view SigmaOfName(SigmaOf sigma_of) { return NameIn(kSigmaOfNames, sigma_of); }
std::string_view LocalStepOfName(LocalStepOf step_of) { return NameIn(kLocalStepOfNames, step_of); }
std::string_view CmaesStartName(CmaesStart start) { return NameIn(kCmaesStartNames, start); }
std::string_view AggregationName(Aggregation aggregation) {
  return NameIn(kAggregationNames, aggregation);
}
std::string_view ControlModeName(simulation::ControlMode mode) {
  return NameIn(simulation::kControlModeNames, mode);
}
std::string_view InverseMapSourceName(InverseMapSource source) {
  return NameIn(kInverseMapSourceNames, source);
}

std::vector<controllers::InverseMap> PlantInverseMap(const models::FlexiblePlant& plant) {
  return std::visit(
      [](const auto& model) -> std::vector<controllers::InverseMap> {
        const auto& q = model.parameters();
        if constexpr (std::is_same_v<std::decay_t<decltype(model)>,
                                     models::FlexibleJointRig<double>>) {
          return {{q.k_s, q.k_d}};
        } else {
          return {{q.k_s1, q.k_d1}, {q.k_s2, q.k_d2}};
        }
      },
      plant);
}

simulation::SimulationOptions SimulationOptionsOf(const RunSettings& runs) {
  simulation::SimulationOptions options;
  options.mode = runs.mode;
  if (runs.sample_time) options.sample_time = *runs.sample_time;
  options.integrator = runs.integrator;
  options.wall_clock_budget = runs.budget;
  options.record_trace = true;
  return options;
}

TuningProblem LoadTuningProblem(const std::string& path, const std::string& plant_override) {
  return ParseTuningProblem(io::ReadTextFile(path), path, plant_override);
}

namespace {

// mode, sample_time and the simulation block (integrator tolerances, per-run budget).
RunSettings ReadRunSettings(const YamlNode& t) {
  RunSettings p;
  p.mode = ReadChoice<simulation::ControlMode>(t.Get("mode"), simulation::kControlModeNames);
  p.sample_time = t.FindDouble("sample_time", NumberRule::Positive());
  if (p.mode == simulation::ControlMode::kSampled && !p.sample_time) {
    t.Fail("mode 'sampled' needs a sample_time (the deployment period T_c)");
  }
  if (const auto s = t.Find("simulation")) {
    s->ExpectKeys({"rtol", "atol", "newton_coefficient", "motor_velocity_atol_scale", "budget"});
    simulation::IntegratorOptions& integrator = p.integrator;
    integrator.relative_tolerance = s->GetDoubleOr("rtol", integrator.relative_tolerance, NumberRule::Positive());
    integrator.absolute_tolerance = s->GetDoubleOr("atol", integrator.absolute_tolerance, NumberRule::Positive());
    // The continuous-mode CVODE settings of IntegratorOptions (simulate's --newton-coefficient
    // and --motor-velocity-atol-scale).
    integrator.nonlinear_convergence_coefficient =
        s->GetDoubleOr("newton_coefficient", integrator.nonlinear_convergence_coefficient, NumberRule::Positive());
    integrator.motor_velocity_tolerance_scale = s->GetDoubleOr(
        "motor_velocity_atol_scale", integrator.motor_velocity_tolerance_scale, NumberRule::Positive());
    p.budget = s->GetDoubleOr("budget", p.budget, NumberRule::NonNegative());
  }
  return p;
}

// The free list: gain names, subsystem names of a plant with `joints` joints, bounds.
std::vector<FreeGain> ReadFreeGains(const YamlNode& t, int joints) {
  std::vector<FreeGain> out;
  std::set<std::string> subsystem_names;
  for (int j = 0; j < joints; ++j) {
    for (const controllers::SubsystemSide side : controllers::kSubsystemSides) {
      subsystem_names.insert(controllers::SubsystemName(side, j));
    }
  }
  std::set<std::pair<std::string, std::string>> seen;
  const std::vector<YamlNode> free = t.Get("free").Elements();
  if (free.empty()) t.Get("free").Fail("expected at least one free gain, found an empty list");
  for (const YamlNode& f : free) {
    f.ExpectKeys({"gain", "subsystems", "bounds"});
    FreeGain g;
    g.gain = f.GetString("gain");
    if (!IsGainName(g.gain)) {
      f.Get("gain").Fail(fmt::format("unknown gain '{}': expected theta_s, K, A, B or Lambda", g.gain));
    }
    const std::vector<YamlNode> subs = f.Get("subsystems").Elements();
    if (subs.empty()) f.Get("subsystems").Fail("expected at least one subsystem name");
    for (const YamlNode& s : subs) {
      const std::string name = s.AsString();
      if (!subsystem_names.count(name)) {
        s.Fail(fmt::format("unknown subsystem '{}' for a plant with {} joint(s)", name, joints));
      }
      if (!seen.insert({name, g.gain}).second) {
        s.Fail(fmt::format("gain {} of {} is listed twice", g.gain, name));
      }
      g.subsystems.push_back(name);
    }
    const std::vector<double> b = f.Get("bounds").AsDoubleList(NumberRule::Positive(), 2);
    if (!(b[0] < b[1])) {
      f.Get("bounds").Fail(fmt::format("expected [lower, upper] with lower < upper, found [{}, {}]",
                                       io::FormatDouble(b[0]), io::FormatDouble(b[1])));
    }
    g.lower = b[0];
    g.upper = b[1];
    out.push_back(g);
  }
  return out;
}

// One member of the scenario set (`s`, an element of `scenarios`) on the nominal plant
// unless it names its own, with its overrides checked against the (possibly shortened) run.
TuningScenario ReadScenario(const YamlNode& s, const YamlNode& t,
                            const models::FlexiblePlant& nominal, const RunSettings& runs) {
  const int joints = models::NumJoints(nominal);
  s.ExpectKeys({"file", "name", "plant", "duration", "load_scale", "stiffness_scale",
                "link_length_scale", "disturbances", "noise_seed"});
  TuningScenario ts;
  const std::string file = io::ReferencedFile(s.Get("file"), "a scenario file");
  ts.scenario = io::LoadScenarioFile(file);
  ts.plant = nominal;
  if (s.Has("plant")) {
    const std::string plant_path = io::ReferencedFile(s.Get("plant"), "a plant file");
    ts.plant = io::FlexiblePlantOrThrow(io::LoadPlantFile(plant_path), plant_path);
    if (models::NumJoints(ts.plant) != joints) {
      s.Get("plant").Fail("expected a plant with the same joints as the nominal plant");
    }
  }
  if (const auto d = s.FindDouble("duration", NumberRule::Positive())) {
    ts.scenario.duration = *d;
    // A shortened run keeps its metric windows: t_M1, t_M2 at or beyond the new end move to
    // half the run.
    if (ts.scenario.steady_state_start >= *d) ts.scenario.steady_state_start = 0.5 * *d;
    if (ts.scenario.estimation_steady_start >= *d) ts.scenario.estimation_steady_start = 0.5 * *d;
  }
  // The scenario's time grid against the (possibly shortened) duration and T_c: a T_c
  // longer than the run gave objective 0 and `holds: true` from no controller update.
  const YamlNode& span_node = s.Has("duration") ? s.Get("duration") : s.Get("file");
  if (const std::string problem =
          core::PeriodProblem(ts.scenario.output_period, ts.scenario.duration,
                              core::GridKind::kSamples, "output period");
      !problem.empty()) {
    span_node.Fail(problem);
  }
  if (runs.sample_time) {
    if (const std::string problem = core::PeriodProblem(*runs.sample_time, ts.scenario.duration,
                                                        core::GridKind::kSteps, "sample time");
        !problem.empty()) {
      t.Get("sample_time").Fail(fmt::format("scenario {} ({} s): {}", s.key_path(),
                                            io::FormatDouble(ts.scenario.duration), problem));
    }
  }
  ts.scenario.perturbation.load_scale =
      s.GetDoubleOr("load_scale", ts.scenario.perturbation.load_scale, NumberRule::Positive());
  ts.scenario.perturbation.stiffness_scale = s.GetDoubleOr(
      "stiffness_scale", ts.scenario.perturbation.stiffness_scale, NumberRule::Positive());
  ts.scenario.perturbation.link_length_scale = s.GetDoubleOr(
      "link_length_scale", ts.scenario.perturbation.link_length_scale, NumberRule::Positive());
  if (const auto dl = s.Find("disturbances")) {
    for (const YamlNode& d : dl->Elements()) {
      d.ExpectKeys({"joint", "magnitude", "start", "stop"});
      simulation::Disturbance dist;
      dist.joint = d.Get("joint").AsInt(1, joints) - 1;
      dist.magnitude = d.GetDouble("magnitude");
      dist.start = d.GetDoubleOr("start", 0.0, NumberRule::NonNegative());
      if (const auto stop = d.FindDouble("stop")) {
        if (!(*stop > dist.start)) d.Get("stop").Fail("expected stop > start");
        dist.stop = *stop;
      }
      ts.scenario.disturbances.push_back(dist);
    }
  }
  if (s.Has("noise_seed")) ts.scenario.noise.seed = s.Get("noise_seed").AsUint64();
  ts.name = s.GetStringOr("name", ts.scenario.name);
  ts.scenario.name = ts.name;
  io::CheckScenarioFitsPlant(ts.scenario, ts.plant, file);
  return ts;
}

// `covariance_samples`: every base scenario again on each of the N plants drawn from the
// plant file's covariance (appended after the base set, sample-major).
void ReadCovarianceSamples(const YamlNode& t, const io::PlantFile& plant_file,
                           const std::string& plant_path, ScenarioSet* set) {
  const std::vector<TuningScenario> base = set->scenarios;
  if (const auto c = t.Find("covariance_samples")) {
    c->ExpectKeys({"count", "seed"});
    const int count = c->Get("count").AsInt(0, 1000);
    const std::uint64_t seed = c->Has("seed") ? c->Get("seed").AsUint64() : 1;
    if (count > 0) {
      if (plant_file.covariance.empty()) {
        c->Fail(fmt::format("covariance samples requested, but the plant file {} has no covariance",
                            plant_path));
      }
      const auto plants = SamplePlants(plant_file, count, seed, plant_path);
      for (int k = 0; k < count; ++k) {
        for (const TuningScenario& b : base) {
          TuningScenario ts = b;
          ts.plant = plants[k];
          ts.covariance_sample = k + 1;
          ts.name = fmt::format("{}_cov{}", b.name, k + 1);
          ts.scenario.name = ts.name;
          set->scenarios.push_back(std::move(ts));
        }
      }
    }
  }
}

// The start gains (checked against the nominal plant) with the inverse map of
// `start_inverse_map`; the free list is read later, in the file's order of checks.
DecisionSpace ReadStartGains(const YamlNode& t, const models::FlexiblePlant& plant,
                             const std::string& start_gains_path) {
  DecisionSpace d;
  const int joints = models::NumJoints(plant);
  d.start_gains = io::LoadGainsFile(start_gains_path);
  if (d.start_gains.controller.type != controllers::ControllerType::kNina) {
    // Theorem 2, the tuner's constraint, bounds NINA gains only.
    t.Get("start_gains").Fail(fmt::format(
        "expected NINA gains (the tuner's constraint, Theorem 2, bounds NINA gains), found '{}' in {}",
        controllers::ControllerTypeName(d.start_gains.controller.type), start_gains_path));
  }
  if (d.start_gains.controller.num_joints() != joints) {
    t.Get("start_gains").Fail(fmt::format("the gains have {} joint(s), the plant {}",
                                          d.start_gains.controller.num_joints(), joints));
  }
  if (t.Has("start_inverse_map")) {
    d.inverse_map_source =
        ReadChoice<InverseMapSource>(t.Get("start_inverse_map"), kInverseMapSourceNames);
  }
  if (d.inverse_map_source == InverseMapSource::kPlant) {
    d.start_gains.controller.inverse_map = PlantInverseMap(plant);
  }
  return d;
}

// The scenario set: every listed scenario (at least one), then the covariance samples.
ScenarioSet ReadScenarioSet(const YamlNode& t, const io::PlantFile& plant_file,
                            models::FlexiblePlant plant, const RunSettings& runs,
                            const std::string& plant_path) {
  ScenarioSet set;
  set.plant = std::move(plant);
  const YamlNode scenarios = t.Get("scenarios");
  const std::vector<YamlNode> list = scenarios.Elements();
  if (list.empty()) scenarios.Fail("expected at least one scenario, found an empty list");
  for (const YamlNode& s : list) set.scenarios.push_back(ReadScenario(s, t, set.plant, runs));
  ReadCovarianceSamples(t, plant_file, plant_path, &set);
  return set;
}

}  // namespace

TuningProblem ParseTuningProblem(const std::string& text, const std::string& source_name,
                                 const std::string& plant_override) {
  TuningProblem p;
  p.files.source = source_name;
  p.files.text = text;
  const YamlNode root = YamlNode::Parse(text, source_name);
  root.ExpectKeys({"tuning"});
  const YamlNode t = root.Get("tuning");
  t.ExpectKeys({"plant", "start_gains", "start_inverse_map", "mode", "sample_time", "free",
                "scenarios", "covariance_samples", "objective", "theorem2", "search",
                "simulation"});

  // Referenced files are checked where they are named (io::ReferencedFile: the key's line).
  p.files.plant_path =
      plant_override.empty() ? io::ReferencedFile(t.Get("plant"), "a plant file") : plant_override;
  // One read: the plant hashed into the provenance is the plant loaded (an edit between two
  // reads would tune one plant under another's hash).
  p.files.plant_text = io::ReadTextFile(p.files.plant_path);
  const io::PlantFile plant_file = io::ParsePlantFile(p.files.plant_text, p.files.plant_path);
  models::FlexiblePlant plant = io::FlexiblePlantOrThrow(plant_file, p.files.plant_path);

  p.files.start_gains_path = io::ReferencedFile(t.Get("start_gains"), "a gains file");
  p.decision = ReadStartGains(t, plant, p.files.start_gains_path);
  p.runs = ReadRunSettings(t);
  p.decision.free = ReadFreeGains(t, models::NumJoints(plant));
  p.set = ReadScenarioSet(t, plant_file, std::move(plant), p.runs, p.files.plant_path);
  p.objective = ReadObjective(t);
  if (const auto s = t.Find("search")) ReadSearch(*s, &p.search);
  return p;
}

controllers::NinaGains<double>* FindGains(controllers::ControllerConfig* config,
                                          const std::string& name) {
  for (int j = 0; j < config->num_joints(); ++j) {
    if (controllers::SubsystemName(controllers::SubsystemSide::kLoad, j) == name) {
      return &config->load[j].gains;
    }
    if (controllers::SubsystemName(controllers::SubsystemSide::kMotor, j) == name) {
      return &config->motor[j].gains;
    }
  }
  return nullptr;
}

const controllers::NinaGains<double>* FindGains(const controllers::ControllerConfig& config,
                                                const std::string& name) {
  return FindGains(const_cast<controllers::ControllerConfig*>(&config), name);
}

namespace {
double* GainField(controllers::NinaGains<double>* g, const std::string& field) {
  for (const auto& f : controllers::NinaGains<double>::Fields()) {
    if (f.name == field) return &(g->*(f.member));
  }
  return nullptr;
}
}  // namespace

controllers::ControllerConfig ApplyDecision(const TuningProblem& problem,
                                            const std::vector<double>& x) {
  std::vector<double> values(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) values[i] = std::pow(10.0, x[i]);
  return ApplyGainValues(problem, values);
}

controllers::ControllerConfig ApplyGainValues(const TuningProblem& problem,
                                              const std::vector<double>& values) {
  const std::vector<FreeGain>& free = problem.decision.free;
  controllers::ControllerConfig c = problem.decision.start_gains.controller;
  c.sample_time = problem.runs.sample_time;
  for (std::size_t i = 0; i < free.size(); ++i) {
    for (const std::string& s : free[i].subsystems) {
      *GainField(FindGains(&c, s), free[i].gain) = values[i];
    }
  }
  return c;
}

std::vector<double> StartDecision(const DecisionSpace& decision) {
  controllers::ControllerConfig c = decision.start_gains.controller;
  std::vector<double> x;
  for (const FreeGain& f : decision.free) {
    const double v = *GainField(FindGains(&c, f.subsystems.front()), f.gain);
    const double lv = v > 0.0 ? std::log10(v) : std::log10(f.lower);
    x.push_back(std::clamp(lv, std::log10(f.lower), std::log10(f.upper)));
  }
  return x;
}

std::vector<double> LowerBounds(const DecisionSpace& decision) {
  std::vector<double> b;
  for (const FreeGain& f : decision.free) b.push_back(std::log10(f.lower));
  return b;
}

std::vector<double> UpperBounds(const DecisionSpace& decision) {
  std::vector<double> b;
  for (const FreeGain& f : decision.free) b.push_back(std::log10(f.upper));
  return b;
}

void CheckSampleTimeFitsScenarios(const std::vector<TuningScenario>& scenarios,
                                  double sample_time, const std::string& key) {
  for (const TuningScenario& s : scenarios) {
    if (const std::string p = core::PeriodProblem(sample_time, s.scenario.duration,
                                                  core::GridKind::kSteps, "sample time");
        !p.empty()) {
      throw core::InputError("", 0, key,
                             fmt::format("scenario {} ({:g} s): {}", s.name, s.scenario.duration, p));
    }
  }
}

}  // namespace ninatune::tuners
