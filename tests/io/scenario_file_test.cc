#include "src/io/scenario_file.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <numbers>

#include "src/io/plant_file.h"
#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

using controllers::MultisineReference;
using controllers::RampSwingReference;
using controllers::ReferenceSpec;
using controllers::SinusoidReference;
using controllers::StepReference;
using controllers::TableReference;
using simulation::MeasurementNoise;
using simulation::Scenario;
using testing::ScratchDir;
using testing::SourcePath;
using testing::ThrowsInputError;

constexpr double kPi = std::numbers::pi;

constexpr char kBase[] =
    "scenario:\n"                                                        // 1
    "  duration: 2.0\n"                                                  // 2
    "  reference:\n"                                                     // 3
    "    - {type: step, final: 0.5}\n"                                   // 4
    "    - {type: sinusoid, amplitude: 0.1, angular_frequency: 2.0}\n";  // 5

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Scenario Parse(const std::string& text) { return ParseScenarioFile(text, "dir/scen.yaml"); }

uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void ExpectSameDoubles(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(Bits(a[i]), Bits(b[i])) << i;
}

void ExpectSameReference(const ReferenceSpec& a, const ReferenceSpec& b) {
  EXPECT_EQ(Bits(a.prefilter_bandwidth), Bits(b.prefilter_bandwidth));
  ASSERT_EQ(a.shape.index(), b.shape.index());
  std::visit(
      [&](const auto& x) {
        using S = std::decay_t<decltype(x)>;
        const S& y = std::get<S>(b.shape);
        if constexpr (std::is_same_v<S, SinusoidReference>) {
          ExpectSameDoubles({x.offset, x.amplitude, x.angular_frequency, x.phase},
                            {y.offset, y.amplitude, y.angular_frequency, y.phase});
        } else if constexpr (std::is_same_v<S, StepReference>) {
          ExpectSameDoubles({x.initial, x.final, x.time}, {y.initial, y.final, y.time});
        } else if constexpr (std::is_same_v<S, RampSwingReference>) {
          ExpectSameDoubles(
              {x.start, x.ramp_start_time, x.rate, x.target, x.amplitude, x.frequency},
              {y.start, y.ramp_start_time, y.rate, y.target, y.amplitude, y.frequency});
        } else if constexpr (std::is_same_v<S, MultisineReference>) {
          EXPECT_EQ(Bits(x.offset), Bits(y.offset));
          ASSERT_EQ(x.components.size(), y.components.size());
          for (std::size_t i = 0; i < x.components.size(); ++i) {
            ExpectSameDoubles(
                {x.components[i].amplitude, x.components[i].frequency, x.components[i].phase},
                {y.components[i].amplitude, y.components[i].frequency, y.components[i].phase});
          }
        } else {
          ExpectSameDoubles(x.time, y.time);  // `source` says where the samples came from
          ExpectSameDoubles(x.value, y.value);
        }
      },
      a.shape);
}

void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  ExpectSameDoubles({a.duration, a.output_period, a.steady_state_start, a.estimation_steady_start},
                    {b.duration, b.output_period, b.steady_state_start, b.estimation_steady_start});
  ASSERT_EQ(a.reference.size(), b.reference.size());
  for (std::size_t j = 0; j < a.reference.size(); ++j)
    ExpectSameReference(a.reference[j], b.reference[j]);
  ExpectSameDoubles(a.initial.q, b.initial.q);
  ExpectSameDoubles(a.initial.q_dot, b.initial.q_dot);
  ExpectSameDoubles(a.initial.motor, b.initial.motor);
  ExpectSameDoubles(a.initial.motor_dot, b.initial.motor_dot);
  ASSERT_EQ(a.disturbances.size(), b.disturbances.size());
  for (std::size_t i = 0; i < a.disturbances.size(); ++i) {
    EXPECT_EQ(a.disturbances[i].joint, b.disturbances[i].joint);
    ExpectSameDoubles(
        {a.disturbances[i].magnitude, a.disturbances[i].start, a.disturbances[i].stop},
        {b.disturbances[i].magnitude, b.disturbances[i].start, b.disturbances[i].stop});
  }
  ExpectSameDoubles(
      {a.perturbation.load_scale, a.perturbation.link_length_scale, a.perturbation.stiffness_scale},
      {b.perturbation.load_scale, b.perturbation.link_length_scale,
       b.perturbation.stiffness_scale});
  const MeasurementNoise& n = a.noise;
  const MeasurementNoise& m = b.noise;
  ExpectSameDoubles(
      {n.load_position_std, n.motor_position_std, n.load_velocity_std, n.motor_velocity_std},
      {m.load_position_std, m.motor_position_std, m.load_velocity_std, m.motor_velocity_std});
  EXPECT_EQ(n.load_encoder_counts, m.load_encoder_counts);
  EXPECT_EQ(n.motor_encoder_counts, m.motor_encoder_counts);
  EXPECT_EQ(n.velocity_source, m.velocity_source);
  EXPECT_EQ(n.seed, m.seed);
}

TEST(ScenarioFileTest, ShippedSection6SinusoidMatchesThePaper) {
  const Scenario s = LoadScenarioFile(SourcePath("configs/scenarios/section6_sinusoid.yaml"));
  EXPECT_EQ(s.name, "section6_sinusoid");
  EXPECT_EQ(s.duration, 10.0);
  EXPECT_EQ(s.steady_state_start, 4.0);
  EXPECT_EQ(s.estimation_steady_start, 4.0);
  ASSERT_EQ(s.reference.size(), 2u);
  const auto& joint1 = std::get<SinusoidReference>(s.reference[0].shape);
  const auto& joint2 = std::get<SinusoidReference>(s.reference[1].shape);
  EXPECT_EQ(joint1.offset, kPi / 6);
  EXPECT_EQ(joint1.amplitude, kPi / 6);
  EXPECT_EQ(joint1.angular_frequency, 2.0);
  EXPECT_EQ(joint1.phase, 0.0);
  EXPECT_EQ(joint2.phase, kPi / 2);
  // alpha_r2 = pi/6 (1 + cos 2t).
  const controllers::Reference r2(s.reference[1], s.duration);
  for (const double t : {0.0, 0.3, 1.7, 9.2}) {
    EXPECT_NEAR(r2.At(t)[0], kPi / 6 * (1 + std::cos(2 * t)), 1e-15) << t;
  }
  EXPECT_EQ(s.initial.q, (std::vector<double>{0, 0}));
  EXPECT_TRUE(s.disturbances.empty());
  EXPECT_TRUE(s.noise.IsClean());
}

TEST(ScenarioFileTest, ShippedSection6StepImpulse) {
  const Scenario s = LoadScenarioFile(SourcePath("configs/scenarios/section6_step_impulse.yaml"));
  ASSERT_EQ(s.reference.size(), 2u);
  EXPECT_EQ(std::get<StepReference>(s.reference[0].shape).final, kPi / 4);
  EXPECT_EQ(std::get<StepReference>(s.reference[1].shape).final, kPi / 6);
  ASSERT_EQ(s.disturbances.size(), 2u);
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(s.disturbances[j].joint, j);
    EXPECT_EQ(s.disturbances[j].magnitude, 10.0);
    EXPECT_EQ(s.disturbances[j].start, 4.0);
    EXPECT_EQ(s.disturbances[j].stop, 6.0);
  }
}

TEST(ScenarioFileTest, ShippedSection7RampSwing) {
  const Scenario s = LoadScenarioFile(SourcePath("configs/scenarios/section7_ramp_swing.yaml"));
  EXPECT_EQ(s.duration, 20.0);
  ASSERT_EQ(s.reference.size(), 1u);
  const auto& r = std::get<RampSwingReference>(s.reference[0].shape);
  EXPECT_EQ(r.start, 0.0);
  EXPECT_EQ(r.ramp_start_time, 3.0);
  EXPECT_DOUBLE_EQ(r.rate, 18.0 * kPi / 180);
  EXPECT_DOUBLE_EQ(r.target, kPi / 2);
  EXPECT_DOUBLE_EQ(r.amplitude, 21.6 * kPi / 180);
  EXPECT_EQ(r.frequency, 0.8);
  EXPECT_DOUBLE_EQ(r.SwitchTime(), 8.0);  // the paper's switching phase starts at 8 s
}

TEST(ScenarioFileTest, ShippedScenariosFitTheirPlants) {
  const models::FlexiblePlant arm =
      FlexiblePlantOrThrow(LoadPlantFile(SourcePath("configs/plants/two_link_table1.yaml")), "arm");
  const models::FlexiblePlant rig =
      FlexiblePlantOrThrow(LoadPlantFile(SourcePath("configs/plants/rig_2kg.yaml")), "rig");
  for (const char* name : {"section6_sinusoid.yaml", "section6_step_impulse.yaml"}) {
    const std::string path = SourcePath(std::string("configs/scenarios/") + name);
    EXPECT_NO_THROW(CheckScenarioFitsPlant(LoadScenarioFile(path), arm, path));
  }
  const std::string path = SourcePath("configs/scenarios/section7_ramp_swing.yaml");
  EXPECT_NO_THROW(CheckScenarioFitsPlant(LoadScenarioFile(path), rig, path));
  EXPECT_TRUE(ThrowsInputError([&] { CheckScenarioFitsPlant(LoadScenarioFile(path), arm, path); },
                               path, 0, "scenario.reference",
                               "the plant has 2 joints, so expected 2 reference entries, found 1"));
}

TEST(ScenarioFileTest, DefaultsWhenOptionalKeysAreAbsent) {
  const Scenario s = Parse(kBase);
  const Scenario defaults;
  EXPECT_EQ(s.name, "scen");  // the file name without extension
  EXPECT_EQ(s.output_period, defaults.output_period);
  EXPECT_EQ(s.steady_state_start, defaults.steady_state_start);
  EXPECT_TRUE(s.initial.q.empty());
  EXPECT_TRUE(s.perturbation.IsNominal());
  EXPECT_TRUE(s.noise.IsClean());
  EXPECT_EQ(s.noise.seed, defaults.noise.seed);
  EXPECT_EQ(std::get<StepReference>(s.reference[0].shape).initial, 0.0);
  EXPECT_EQ(std::get<StepReference>(s.reference[0].shape).time, 0.0);
  EXPECT_EQ(s.reference[0].prefilter_bandwidth, 0.0);
}

TEST(ScenarioFileTest, EveryReferenceTypeAndBlockIsRead) {
  const std::string text =
      "scenario:\n"
      "  name: all\n"
      "  duration: 5\n"
      "  output_period: 0.002\n"
      "  steady_state_start: 1\n"
      "  estimation_steady_start: 2\n"
      "  reference:\n"
      "    - {type: ramp_swing, start: 0, ramp_start_time: 1, rate: 0.5, target: 1, amplitude: "
      "0.2,\n"
      "       frequency: 0.8, prefilter_bandwidth: 20}\n"
      "    - type: multisine\n"
      "      offset: 0.1\n"
      "      components: [{amplitude: 0.1, frequency: 0.5}, {amplitude: 0.2, frequency: 1.5, "
      "phase: 1}]\n"
      "    - {type: table, time: [0, 1, 2], value: [0, 0.5, 0.25]}\n"
      "  initial_state: {q: [0.1, 0.2, 0.3], motor_dot: [0, 0, 1]}\n"
      "  disturbances:\n"
      "    - {joint: 3, magnitude: -2.5}\n"
      "  perturbation: {load_scale: 1.5, stiffness_scale: 0.8}\n"
      "  noise: {load_position_std: 1e-4, motor_encoder_counts: 4096, velocity_source: "
      "difference,\n"
      "          seed: 42}\n";
  const Scenario s = Parse(text);
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.output_period, 0.002);
  EXPECT_EQ(s.estimation_steady_start, 2.0);
  ASSERT_EQ(s.reference.size(), 3u);
  EXPECT_EQ(s.reference[0].prefilter_bandwidth, 20.0);
  EXPECT_EQ(std::get<RampSwingReference>(s.reference[0].shape).frequency, 0.8);
  const auto& multi = std::get<MultisineReference>(s.reference[1].shape);
  ASSERT_EQ(multi.components.size(), 2u);
  EXPECT_EQ(multi.components[1].phase, 1.0);
  EXPECT_EQ(multi.components[0].phase, 0.0);
  EXPECT_EQ(std::get<TableReference>(s.reference[2].shape).value[1], 0.5);
  EXPECT_EQ(s.initial.motor_dot, (std::vector<double>{0, 0, 1}));
  EXPECT_TRUE(s.initial.q_dot.empty());
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_EQ(s.disturbances[0].joint, 2);  // 1-based in the file, 0-based in the struct
  EXPECT_TRUE(std::isinf(s.disturbances[0].stop));
  EXPECT_EQ(s.disturbances[0].start, 0.0);
  EXPECT_EQ(s.perturbation.load_scale, 1.5);
  EXPECT_EQ(s.perturbation.link_length_scale, 1.0);
  EXPECT_EQ(s.noise.motor_encoder_counts, 4096);
  EXPECT_EQ(s.noise.velocity_source, MeasurementNoise::VelocitySource::kDifference);
  EXPECT_EQ(s.noise.seed, 42u);
}

TEST(ScenarioFileTest, CsvReferenceIsFoundNextToTheScenarioFile) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "refs");
  dir.Write("refs/ref.csv", "# recorded\nt,r,other\n0,0,9\n0.5,0.25,9\n1.0,0.5,9\n");
  const std::string path =
      dir.Write("scen.yaml",
                "scenario:\n  duration: 1\n  reference:\n    - {type: csv, file: refs/ref.csv}\n");
  const Scenario s = LoadScenarioFile(path);
  const auto& table = std::get<TableReference>(s.reference[0].shape);
  EXPECT_EQ(table.time, (std::vector<double>{0, 0.5, 1.0}));
  EXPECT_EQ(table.value, (std::vector<double>{0, 0.25, 0.5}));
  EXPECT_TRUE(testing::Contains(table.source, "ref.csv"));

  const std::string other = dir.Write("other.yaml",
                                      "scenario:\n  duration: 1\n  reference:\n    - {type: csv, "
                                      "file: refs/ref.csv, column: other}\n");
  EXPECT_EQ(std::get<TableReference>(LoadScenarioFile(other).reference[0].shape).value[0], 9.0);

  const std::string missing =
      dir.Write("missing.yaml",
                "scenario:\n  duration: 1\n  reference:\n    - {type: csv, file: nope.csv}\n");
  EXPECT_TRUE(ThrowsInputError([&] { LoadScenarioFile(missing); }, missing, 4,
                               "scenario.reference[0].file", "does not exist"));
  const std::string bad_column = dir.Write(
      "column.yaml",
      "scenario:\n  duration: 1\n  reference:\n    - {type: csv, file: refs/ref.csv, column: q}\n");
  const std::string csv = (dir.path() / "refs/ref.csv").string();
  EXPECT_TRUE(ThrowsInputError([&] { LoadScenarioFile(bad_column); }, csv, 1, "q",
                               "missing column 'q'; the file has: t, r, other"));
}

TEST(ScenarioFileTest, RoundTripIsBitIdentical) {
  Scenario s;
  s.name = "it's a test";
  s.duration = 10.0 / 3.0;
  s.output_period = 1e-3 / 3.0;
  s.steady_state_start = 0.1 + 0.2;
  s.estimation_steady_start = 4.0;
  s.reference.push_back({SinusoidReference{kPi / 6, kPi / 6, 2.0, kPi / 2}, 0.0});
  s.reference.push_back({StepReference{-0.0, kPi / 4, 1e-9}, 20.0 / 3.0});
  s.reference.push_back({RampSwingReference{0.0, 3.0, kPi / 10, kPi / 2, 0.12 * kPi, 0.8}, 0.0});
  s.reference.push_back({MultisineReference{0.5, {{0.1, 0.5, 0.0}, {1.0 / 3.0, 1.25, -1.0}}}, 0.0});
  s.reference.push_back(
      {TableReference{"x", {0.0, 0.1, 0.30000000000000004}, {1.0, -2.0, 1e-17}}, 0.0});
  s.initial.q = {0.1, 0.2, 0.3, 0.4, 0.5};
  s.initial.motor = {1.0 / 3.0, 0, 0, 0, 0};
  s.disturbances = {{0, 10.0, 4.0, 6.0},
                    {4, -1.0 / 7.0, 0.5, std::numeric_limits<double>::infinity()}};
  s.perturbation = {1.1, 0.9, 1.0 / 3.0};
  s.noise.load_position_std = 1e-5 / 3.0;
  s.noise.motor_velocity_std = 0.01;
  s.noise.load_encoder_counts = 4096;
  s.noise.velocity_source = MeasurementNoise::VelocitySource::kDifference;
  s.noise.seed = 18446744073709551557u;
  const std::string text = FormatScenarioFile(s);
  SCOPED_TRACE(text);
  ExpectSameScenario(s, Parse(text));

  ScratchDir dir;
  for (const char* name :
       {"section6_sinusoid.yaml", "section6_step_impulse.yaml", "section7_ramp_swing.yaml"}) {
    const Scenario shipped = LoadScenarioFile(SourcePath(std::string("configs/scenarios/") + name));
    WriteScenarioFile(dir.File(name), shipped);
    ExpectSameScenario(shipped, LoadScenarioFile(dir.File(name)));
  }
}

TEST(ScenarioFileTest, BadValuesAreRejectedWithLineAndKey) {
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kBase, "duration: 2.0", "duration: -2")); },
                               "dir/scen.yaml", 2, "scenario.duration", "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kBase, "  duration: 2.0\n", "")); },
                               "dir/scen.yaml", 1, "scenario.duration", "missing required key"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kBase, "  duration: 2.0\n", "  duration: 2.0\n  output_period: 3\n")); },
      "dir/scen.yaml", 3, "scenario.output_period", "expected the output period to be shorter than the 2 s it divides, found 3 s"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(Replace(kBase, "  duration: 2.0\n", "  duration: 2.0\n  steady_state_start: 3\n"));
      },
      "dir/scen.yaml", 3, "scenario.steady_state_start", "in [0, 2], found 3"));
  EXPECT_TRUE(
      ThrowsInputError([] { Parse(Replace(kBase, "type: step", "type: stair")); }, "dir/scen.yaml",
                       4, "scenario.reference[0].type",
                       "expected one of sinusoid, step, ramp_swing, multisine, csv, table"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kBase, "final: 0.5", "final: 0.5, amplitude: 1")); }, "dir/scen.yaml", 4,
      "scenario.reference[0].amplitude", "unknown key 'amplitude'"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kBase, "final: 0.5", "final: 0.5, prefilter_bandwidth: -1")); },
      "dir/scen.yaml", 4, "scenario.reference[0].prefilter_bandwidth", "expected a number >= 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kBase, "amplitude: 0.1, ", "")); },
                               "dir/scen.yaml", 5, "scenario.reference[1].amplitude",
                               "missing required key"));
  EXPECT_TRUE(
      ThrowsInputError([] { Parse(Replace(kBase, "  reference:\n", "  reference: []\n  x:\n")); },
                       "dir/scen.yaml", 4, "scenario.x", "unknown key 'x'"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(std::string(kBase) + "  initial_state: {q: [0, a]}\n"); },
                               "dir/scen.yaml", 6, "scenario.initial_state.q[1]",
                               "expected a number"));
  EXPECT_TRUE(
      ThrowsInputError([] { Parse(std::string(kBase) + "  initial_state: {theta: [0]}\n"); },
                       "dir/scen.yaml", 6, "scenario.initial_state.theta", "unknown key 'theta'"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(std::string(kBase) + "  disturbances:\n    - {joint: 0, magnitude: 1}\n"); },
      "dir/scen.yaml", 7, "scenario.disturbances[0].joint", "expected an integer in [1, "));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(std::string(kBase) +
              "  disturbances:\n    - {joint: 1, magnitude: 1, start: 4, stop: 4}\n");
      },
      "dir/scen.yaml", 7, "scenario.disturbances[0].stop",
      "expected a stop time after start (4), found 4"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(std::string(kBase) + "  perturbation: {load_scale: 0}\n"); }, "dir/scen.yaml", 6,
      "scenario.perturbation.load_scale", "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(std::string(kBase) + "  noise: {load_velocity_std: -0.1}\n"); }, "dir/scen.yaml",
      6, "scenario.noise.load_velocity_std", "expected a number >= 0"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(std::string(kBase) + "  noise: {velocity_source: encoder}\n"); }, "dir/scen.yaml",
      6, "scenario.noise.velocity_source", "expected one of state, difference"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(std::string(kBase) + "  noise: {seed: -1}\n"); },
                               "dir/scen.yaml", 6, "scenario.noise.seed",
                               "expected a non-negative integer"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(std::string(kBase) + "  noise: {load_encoder_counts: 1.5}\n"); }, "dir/scen.yaml",
      6, "scenario.noise.load_encoder_counts", "expected an integer"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(Replace(kBase, "{type: step, final: 0.5}",
                      "{type: table, time: [0, 1, 1], value: [0, 1, 2]}"));
      },
      "dir/scen.yaml", 4, "scenario.reference[0].time[2]", "time must be strictly increasing"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(
            Replace(kBase, "{type: step, final: 0.5}", "{type: table, time: [0, 1], value: [0]}"));
      },
      "dir/scen.yaml", 4, "scenario.reference[0].value", "expected a list of 2 numbers"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(Replace(kBase, "{type: step, final: 0.5}", "{type: multisine, components: []}"));
      },
      "dir/scen.yaml", 4, "scenario.reference[0].components", "at least one component"));
  EXPECT_TRUE(
      ThrowsInputError([] { Parse(Replace(kBase, "final: 0.5}", "final: 0.5, final: 1}")); },
                       "dir/scen.yaml", 4, "scenario.reference[0].final", "duplicate key"));
}

TEST(ScenarioFileTest, CheckScenarioFitsPlantNamesTheKey) {
  Scenario s = Parse(kBase);
  EXPECT_NO_THROW(CheckScenarioFitsPlant(s, 2, "f.yaml"));
  EXPECT_TRUE(ThrowsInputError([&] { CheckScenarioFitsPlant(s, 1, "f.yaml"); }, "f.yaml", 0,
                               "scenario.reference",
                               "the plant has 1 joint, so expected 1 reference entry, found 2"));
  s.disturbances.push_back({2, 1.0, 0.0, 1.0});
  EXPECT_TRUE(ThrowsInputError([&] { CheckScenarioFitsPlant(s, 2, "f.yaml"); }, "f.yaml", 0,
                               "scenario.disturbances[0].joint",
                               "expected a joint in 1..2, found 3"));
  s.disturbances.clear();
  s.initial.q_dot = {0.0};
  EXPECT_TRUE(ThrowsInputError([&] { CheckScenarioFitsPlant(s, 2, "f.yaml"); }, "f.yaml", 0,
                               "scenario.initial_state.q_dot",
                               "expected 2 values (one per joint), found 1"));

  Scenario rig_scenario =
      LoadScenarioFile(SourcePath("configs/scenarios/section7_ramp_swing.yaml"));
  rig_scenario.perturbation.link_length_scale = 1.2;
  const models::FlexiblePlant rig =
      FlexiblePlantOrThrow(LoadPlantFile(SourcePath("configs/plants/rig_2kg.yaml")), "rig");
  EXPECT_TRUE(ThrowsInputError([&] { CheckScenarioFitsPlant(rig_scenario, rig, "f.yaml"); },
                               "f.yaml", 0, "scenario.perturbation.link_length_scale",
                               "no link length to scale"));
}

}  // namespace
}  // namespace ninatune::io
