// The tuning problem file (DESIGN.md section 7): what `ninatune tune` searches, over which
// scenario set, for which objective, under which Theorem-2 margin, with which budget.
//
//   tuning:
//     plant: ../plants/rig_2kg.yaml          # nominal plant (overridden by --plant)
//     start_gains: ../gains/rig_table5.yaml  # starting point and template (inverse map,
//                                            # torque limits, fixed gains)
//     start_inverse_map: plant               # plant | start_gains (default plant): where the
//                                            # k_s, k_d of Eq. (51) come from (see below)
//     mode: sampled                          # continuous | sampled (how scenarios run)
//     sample_time: 0.001                     # deployment T_c, s; required for sampled; written
//                                            # to the tuned gains (omitted: continuous-only)
//     free:                                  # the decision vector, searched in log10 space
//       - {gain: K, subsystems: [load_1], bounds: [0.1, 100]}
//       - {gain: B, subsystems: [load_1, load_2], bounds: [10, 1e4]}   # two names: tied
//     scenarios:                             # the scenario set (at least one)
//       - file: ../scenarios/section7_ramp_swing.yaml
//         name: swing_4kg                    # optional; default: the scenario's own name
//         plant: ../plants/rig_4kg.yaml      # optional; default: the nominal plant
//         duration: 14.0                     # optional override, s
//         load_scale: 1.0                    # optional perturbations (> 0)
//         stiffness_scale: 1.0
//         link_length_scale: 1.0
//         disturbances: [{joint: 1, magnitude: 2.0, start: 12.0, stop: 12.5}]  # appended
//         noise_seed: 7                      # optional: replaces the scenario's noise seed
//     covariance_samples: {count: 0, seed: 1}  # optional: N plants drawn from the plant
//                                            # file's covariance, each run on every scenario
//                                            # (samples 0 .. N-1 of tuners/plant_sampling.h)
//     objective:
//       aggregation: mean                    # mean | worst (over scenarios)
//       terms:                               # weight and scale: term value / scale * weight
//         itae: {weight: 1.0, scale: 0.01}   # load-side ITAE, rad s^2, summed over joints
//         ise: ...                           # load-side ISE, rad^2 s
//         max_error: ...                     # load-side max |e| after t_M1, deg
//         convergence_time: ...              # load-side CTP, s
//         chattering: ...                    # motor torque total variation per s, N m/s
//         peak_torque: ...                   # motor-side peak |tau|, N m
//         estimation_error: ...              # max |F - F_hat| after t_M2, all subsystems
//       failure_penalty: 1000.0              # cost of a failed simulation (see objective.h)
//     theorem2: {margin: 0.1, window: 0.1, safety_factor: 1.2}
//     search:
//       seed: 1
//       max_evals: 200                       # total budget (binding budget: deterministic)
//       wall_time: 0                         # s, 0 = none (a safety stop: see tuner.h)
//       lhs_points: 8                        # seeded Latin-hypercube points
//       global: {algorithm: isres, evals: 80, population: 0,   # isres | cmaes | crs2_lm |
//                sigma: 0.2, sigma_of: each, resamples: 0,     # esch | none;
//                from: best}                                   # each | shortest; best | centre
//       # with algorithm: cmaes also restarts: 0, stall: 10, growth: 1 (refused otherwise)
//       local: {algorithm: cobyla, evals: 40, starts: 2,       # cobyla | bobyqa | sbplx |
//               constraints: native, restarts: 0, step: 0.1,   # neldermead | none
//               step_of: range}                                # range | cmaes
//     simulation: {rtol: 1e-6, atol: 1e-8, budget: 60,        # budget: s per simulation
//                  newton_coefficient: 0.01, motor_velocity_atol_scale: 100}  # continuous CVODE
//
// start_inverse_map: the motor reference of Eq. (51) inverts the joint spring with k_s and k_d.
// `plant` (the default) takes them from the nominal plant (per joint: the rig's k_s, k_d; the
// arm's k_s1, k_d1, k_s2, k_d2), so gains tuned for an identified plant (`tune --plant`, the
// tune stage of `run`, both through this one option) carry its stiffness and damping, not the
// template's; `start_gains` keeps the start gains file's inverse_map as written.
//
// Paths are relative to the problem file. Unknown keys, unknown gain or subsystem names, a
// gain listed twice, inverted or non-positive bounds, an empty scenario set or free list are
// core::InputError naming file, line and key.
//
// Thread safety: a TuningProblem is immutable after loading and read concurrently by the
// evaluator's threads.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/models/plant.h"
#include "src/simulation/scenario.h"
#include "src/simulation/simulator.h"
#include "tuners/theorem2_bound.h"

namespace ninatune::tuners {

// One decision variable: gain `gain` (a NinaGains field) of the listed subsystems (several:
// tied), searched as log10 in [log10 lower, log10 upper].
struct FreeGain {
  std::string gain;
  std::vector<std::string> subsystems;
  double lower = 0.0;
  double upper = 0.0;
};

// One member of the scenario set: a scenario on a plant.
struct TuningScenario {
  std::string name;
  models::FlexiblePlant plant;
  simulation::Scenario scenario;
  // 0: a scenario of the file (the base set); k >= 1: a base scenario run on covariance
  // sample k (`covariance_samples`, drawn by tuners/plant_sampling.h).
  int covariance_sample = 0;
};

// Over the scenario set: the mean cost or the worst one (`objective.aggregation`).
enum class Aggregation { kMean, kWorst };
inline constexpr std::array<std::string_view, 2> kAggregationNames = {"mean", "worst"};

struct ObjectiveTerm {
  double weight = 0.0;
  double scale = 1.0;
};

// The objective (`objective` and `theorem2`): the cost of a candidate over the scenario set
// and its constraint, Theorem 2 with margin m on every subsystem.
struct ObjectiveSpec {
  Aggregation aggregation = Aggregation::kMean;
  ObjectiveTerm itae, ise, max_error, convergence_time, chattering, peak_torque,
      estimation_error;
  double failure_penalty = 1000.0;
  double theorem2_margin = 0.1;  // m (`theorem2.margin`)
  Theorem2Options theorem2;      // how W_s, F_s are estimated from a run
};

// The objective's terms in the problem file's order: the file key and the member. The
// parser reads them and tune.json writes them from this one table.
struct ObjectiveTermField {
  std::string_view key;
  ObjectiveTerm ObjectiveSpec::*member;
};
inline constexpr std::array<ObjectiveTermField, 7> kObjectiveTermFields = {{
    {"itae", &ObjectiveSpec::itae},
    {"ise", &ObjectiveSpec::ise},
    {"max_error", &ObjectiveSpec::max_error},
    {"convergence_time", &ObjectiveSpec::convergence_time},
    {"chattering", &ObjectiveSpec::chattering},
    {"peak_torque", &ObjectiveSpec::peak_torque},
    {"estimation_error", &ObjectiveSpec::estimation_error},
}};

// The search's choices (`search.global`, `search.local`), parsed once from the problem file
// into these enums. Each k<Name> table lists the file's words in enum order: the parser reads
// them (io::YamlNode::AsChoiceIndex) and every file that names a choice (the history's
// stages, the provenance, tune.json) writes them through the *Name functions.
enum class GlobalAlgorithm { kIsres, kCmaes, kCrs2Lm, kEsch, kNone };
inline constexpr std::array<std::string_view, 5> kGlobalAlgorithmNames = {
    "isres", "cmaes", "crs2_lm", "esch", "none"};
enum class LocalAlgorithm { kCobyla, kBobyqa, kSbplx, kNelderMead, kNone };
inline constexpr std::array<std::string_view, 5> kLocalAlgorithmNames = {
    "cobyla", "bobyqa", "sbplx", "neldermead", "none"};
// How the local stage meets the Theorem-2 constraints: kNative (COBYLA's own; BOBYQA, SBPLX
// and Nelder-Mead under NLopt's AUGLAG) or kPenalty (any of them on the penalised cost of
// PenalisedCost, bound constraints only).
enum class LocalConstraints { kNative, kPenalty };
inline constexpr std::array<std::string_view, 2> kLocalConstraintsNames = {"native", "penalty"};
// CMA-ES: of which range its initial step is a fraction: kEach (every variable's own) or
// kShortest (the shortest log10 range, the same step in decades for every variable, as
// Optuna's CmaEsSampler does).
enum class SigmaOf { kEach, kShortest };
inline constexpr std::array<std::string_view, 2> kSigmaOfNames = {"each", "shortest"};
// CMA-ES: where its mean starts: kBest (the best point so far) or kCentre (of the box).
enum class CmaesStart { kBest, kCentre };
inline constexpr std::array<std::string_view, 2> kCmaesStartNames = {"best", "centre"};
// The local stage's initial step (its trust region): kRange (`step` times each variable's
// log10 range) or kCmaes (the CMA-ES stage's final standard deviation of each variable,
// sigma sqrt(C_ii), at most `step` times the range; kRange when no CMA-ES stage ran).
enum class LocalStepOf { kRange, kCmaes };
inline constexpr std::array<std::string_view, 2> kLocalStepOfNames = {"range", "cmaes"};

std::string_view GlobalAlgorithmName(GlobalAlgorithm algorithm);
std::string_view LocalAlgorithmName(LocalAlgorithm algorithm);
std::string_view LocalConstraintsName(LocalConstraints constraints);
std::string_view SigmaOfName(SigmaOf sigma_of);
std::string_view CmaesStartName(CmaesStart start);
std::string_view LocalStepOfName(LocalStepOf step_of);

struct SearchSpec {
  std::uint64_t seed = 1;
  int max_evals = 200;
  double wall_time = 0.0;  // s, 0 = none
  int lhs_points = 8;
  GlobalAlgorithm global_algorithm = GlobalAlgorithm::kIsres;
  int global_evals = 80;
  int global_population = 0;  // 0 = the algorithm's default
  double global_sigma = 0.2;  // cmaes: initial step, as a fraction of a log10 range
  SigmaOf global_sigma_of = SigmaOf::kEach;  // cmaes
  // cmaes: a sample outside the box is drawn again up to this many times, then clamped.
  int global_resamples = 0;
  CmaesStart global_from = CmaesStart::kBest;  // cmaes
  // cmaes: a run whose best has not improved for global_stall generations (>= 1, default
  // 10) restarts from the best point, its population global_growth (1..16) times larger, at
  // most global_restarts (>= 0) times (search_cmaes.h; 0 restarts = one run). The three keys
  // apply to `algorithm: cmaes` only; with another algorithm the reader refuses them.
  int global_restarts = 0;
  int global_stall = 10;
  int global_growth = 1;
  LocalAlgorithm local_algorithm = LocalAlgorithm::kCobyla;
  int local_evals = 40;
  int local_starts = 2;
  LocalConstraints local_constraints = LocalConstraints::kNative;
  // After the starts: this many more local runs from the best point so far, the initial step
  // halved each time (0 = none).
  int local_restarts = 0;
  double local_step = 0.1;  // initial step, as a fraction of each variable's log10 range
  LocalStepOf local_step_of = LocalStepOf::kRange;
};

// Where the start gains' inverse map (Eq. (51)) comes from: the `start_inverse_map` key.
enum class InverseMapSource { kPlant, kStartGains };
inline constexpr std::array<std::string_view, 2> kInverseMapSourceNames = {"plant",
                                                                          "start_gains"};

std::string_view AggregationName(Aggregation aggregation);
std::string_view ControlModeName(simulation::ControlMode mode);
std::string_view InverseMapSourceName(InverseMapSource source);

// The plant's k_s, k_d per joint (link side), the inverse map of Eq. (51).
std::vector<controllers::InverseMap> PlantInverseMap(const models::FlexiblePlant& plant);

// The provenance: the files a problem was read from, as read: their paths for the provenance
// and their bytes for its hashes (the problem hash, tuner.h; the plant hash). Nothing is
// parsed from here again.
struct ProblemFiles {
  std::string source;      // the problem file
  std::string text;        // its contents
  std::string plant_path;  // the nominal plant file actually used
  std::string plant_text;  // its contents
  std::string start_gains_path;
};

// What is searched (`start_gains`, `start_inverse_map`, `free`): the start gains, the template
// every candidate is built from, and the free gains that make up the decision vector.
struct DecisionSpace {
  io::GainsFile start_gains;  // with the inverse map of `inverse_map_source` applied
  InverseMapSource inverse_map_source = InverseMapSource::kPlant;
  std::vector<FreeGain> free;
};

// The scenario set (`scenarios`, `covariance_samples`): the nominal plant and every
// (scenario, plant) pair a candidate runs on, the covariance samples after the base set.
struct ScenarioSet {
  models::FlexiblePlant plant;  // the nominal plant
  std::vector<TuningScenario> scenarios;
};

// How every run of the set is simulated (`mode`, `sample_time`, `simulation`).
struct RunSettings {
  simulation::ControlMode mode = simulation::ControlMode::kContinuous;
  // The deployment period T_c (`sample_time`), s: the problem's one sample time. Required in
  // sampled mode, where the scenarios run at it; optional in continuous mode (the rate the
  // gains are written for and the sample-rate search starts from). SimulationOptionsOf puts
  // it into the simulator's options, ApplyGainValues into the candidates; nothing else holds
  // a copy.
  std::optional<double> sample_time;
  simulation::IntegratorOptions integrator;  // `simulation.rtol`, `atol`, ...
  double budget = 60.0;  // `simulation.budget`: wall clock of one run, s (0 = none)
};

// A tuning problem (the file's schema above), composed of what it is: where it came from,
// what is searched, on which scenario set, how the runs are simulated, against which
// objective, by which search. Each part is parsed once; code that needs one part takes that
// part (Search reads `search`, EvaluationSettingsOf `runs` and `objective`, ...).
struct TuningProblem {
  ProblemFiles files;
  DecisionSpace decision;
  ScenarioSet set;
  RunSettings runs;
  ObjectiveSpec objective;
  SearchSpec search;
};

// The simulator's options for the problem's runs: `mode`, T_c = `sample_time` (sampled mode),
// `integrator`, `budget`, traces recorded.
simulation::SimulationOptions SimulationOptionsOf(const RunSettings& runs);

// Loads a problem file; `plant_override` (non-empty) replaces `tuning.plant` for every
// scenario that does not name its own plant.
TuningProblem LoadTuningProblem(const std::string& path, const std::string& plant_override = "");
TuningProblem ParseTuningProblem(const std::string& text, const std::string& source_name,
                                 const std::string& plant_override = "");

// Throws core::InputError (naming `key`) when the controller period `sample_time` does not fit
// every scenario of `scenarios` (core/time_grid.h): a T_c longer than a run gives no
// controller update and an empty "ok". `verify` and `export` check --sample-time or the gains'
// own.
void CheckSampleTimeFitsScenarios(const std::vector<TuningScenario>& scenarios,
                                  double sample_time, const std::string& key);

// Number of decision variables.
inline int Dimension(const DecisionSpace& decision) {
  return static_cast<int>(decision.free.size());
}

// The controller for the decision vector `x` (log10 of each free gain): the start gains
// with the free gains replaced. The problem's sample_time (`runs`) becomes the controller's.
controllers::ControllerConfig ApplyDecision(const TuningProblem& problem,
                                            const std::vector<double>& x);
// The same with the free gains' values themselves (one per FreeGain, gain units): what
// ApplyDecision does with 10^x, so `ninatune evaluate` given a history's "gains" builds the
// very controller `tune` evaluated.
controllers::ControllerConfig ApplyGainValues(const TuningProblem& problem,
                                              const std::vector<double>& values);
// log10 of the start gains' values (the first subsystem of a tied group), clamped into the
// bounds.
std::vector<double> StartDecision(const DecisionSpace& decision);
// log10 bounds per variable.
std::vector<double> LowerBounds(const DecisionSpace& decision);
std::vector<double> UpperBounds(const DecisionSpace& decision);

// A pointer to the gains of subsystem `name` in `config` (nullptr if no such subsystem).
controllers::NinaGains<double>* FindGains(controllers::ControllerConfig* config,
                                          const std::string& name);
const controllers::NinaGains<double>* FindGains(const controllers::ControllerConfig& config,
                                                const std::string& name);

}  // namespace ninatune::tuners
