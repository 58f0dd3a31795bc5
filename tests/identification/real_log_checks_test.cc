// Identification on logs with the defects of real rigs: no silent garbage (fixed
// means fixed, positive stays positive, no "converged" without a fit, a plant that fails its
// validation fit is rejected, true warnings, no duplicate keys in the plant file) and the
// unit and frame checks before fitting, each naming the spec key to change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "identification/validation.h"
#include "src/core/input_error.h"
#include "src/io/plant_file.h"
#include "src/io/yaml_reader.h"
#include "src/models/plant.h"
#include "tests/identification/truth_rig.h"

namespace ninatune::identification {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("ninatune_rl_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

models::FlexibleJointRig<double> Rig(double g_load) {
  models::RigParameters<double> p;
  p.J_load = 1.09;
  p.b_load = 0.05;
  p.g_load = g_load;
  p.k_s = 927.0;
  p.k_d = 1.54;
  p.J_motor = 4.65e-4;
  p.b_motor = 2e-4;
  p.tau_c_motor = 0.0;
  return models::FlexibleJointRig<double>(p, {50.0, 0.05});
}

ExcitationSpec Short() { return RealSensorExcitation(); }

// The first `lines` lines of a shipped example log, each through `edit` (data lines only).
// Whether the log keeps its `# gear_ratio` metadata line.
enum class GearRatioLine { kKeep, kDrop };

template <typename Edit>
std::string ExampleLog(int lines, Edit edit, GearRatioLine gear_ratio = GearRatioLine::kKeep) {
  std::ifstream in(std::string(NINATUNE_SOURCE_DIR) + "/configs/examples/rig_2kg_validation.csv");
  std::string line, out;
  bool header_seen = false;
  for (int n = 0; n < lines && std::getline(in, line); ++n) {
    if (!line.empty() && line[0] == '#') {
      if (gear_ratio == GearRatioLine::kKeep || line.rfind("# gear_ratio", 0) != 0) out += line + "\n";
      continue;
    }
    if (!header_seen) {
      header_seen = true;
      out += line + "\n";
      continue;
    }
    std::vector<double> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(std::stod(c));
    edit(&cells);
    std::string text;
    for (const double c : cells) text += (text.empty() ? "" : ",") + io::FormatDouble(c);
    out += text + "\n";
  }
  return out;
}

std::string IdentifyError(const std::string& log_text, const std::string& spec_text = "") {
  IdentifyOptions options;
  options.logs = {WriteTemp("units.csv", log_text)};
  options.output_error = false;
  if (!spec_text.empty()) options.spec_path = WriteTemp("units.yaml", spec_text);
  try {
    Identify(options);
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// `g_load: {initial: 0, fixed: true}` was held at 0.01 (the output-error start floor).
TEST(RealLogNoGarbageTest, FixedMeansExactlyTheGivenValue) {
  const std::string log = WriteTemp("level.csv", SynthesizeRigLog(Rig(0.0), Short(), 3));
  IdentifyOptions options;
  options.logs = {log};
  options.spec_path = WriteTemp("level.yaml",
                                "identification:\n  parameters:\n    g_load: {initial: 0, fixed: true}\n"
                                "    tau_c_motor: {initial: 0, fixed: true}\n");
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  EXPECT_EQ(r.parameters[2].value, 0.0);
  EXPECT_TRUE(r.parameters[2].fixed);
  EXPECT_EQ(r.parameters[7].value, 0.0);
  const auto& rig = std::get<models::FlexibleJointRig<double>>(r.plant.model);
  EXPECT_EQ(rig.parameters().g_load, 0.0);
  EXPECT_NEAR(r.parameters[3].value / 927.0, 1.0, 0.05);
}

// The unconstrained equation error gave b_load = -0.54 on this 0.3 s log (and wrote the plant).
TEST(RealLogNoGarbageTest, EquationErrorKeepsFrictionsNonNegative) {
  IdentifyOptions options;
  options.logs = {WriteTemp("short.csv", ExampleLog(305, [](std::vector<double>*) {}))};
  options.output_error = false;
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  for (const ParameterEstimate& p : r.parameters) {
    if (p.name == "tau_sensor_offset") continue;
    EXPECT_GE(p.value, 0.0) << p.name;
  }
  ASSERT_FALSE(r.equation_error.at_bound.empty());
  const auto& rig = std::get<models::FlexibleJointRig<double>>(r.plant.model);
  EXPECT_TRUE(models::ValidityProblems(rig.parameters()).empty());
  EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.find("below 0: held at 0") != std::string::npos;
  }));
}

// Every free-run fit must reach min_fit_percent; else no plant, the rejected one kept aside.
TEST(RealLogNoGarbageTest, PlantBelowMinFitIsRejected) {
  const std::string log = WriteTemp("minfit.csv", SynthesizeRigLog(Rig(15.12), Short(), 4));
  IdentifyOptions options;
  options.logs = {log};
  options.output_error = false;
  options.min_fit_percent = 99.999;
  const IdentifyResult r = Identify(options);
  ASSERT_EQ(r.faults.size(), 1u) << FormatFaults(r.faults);
  EXPECT_EQ(r.faults[0].kind, FaultKind::kValidationRejected);
  EXPECT_FALSE(IsDataFault(r.faults[0].kind));
  EXPECT_NE(r.faults[0].message.find("identification.min_fit_percent"), std::string::npos);
  EXPECT_TRUE(r.plant.identification_yaml.empty());
  ASSERT_TRUE(r.rejected_plant.has_value());
  EXPECT_NE(r.rejected_plant->identification_yaml.find("min_fit_percent: 99.999"),
            std::string::npos);
  // The default (50 %) accepts the same fit.
  options.min_fit_percent.reset();
  EXPECT_TRUE(Identify(options).faults.empty());
}

// One sign change is not "does not change sign".
TEST(RealLogNoGarbageTest, VelocityReversalsAreCounted) {
  PreprocessedLog log;
  log.source = "once.csv";
  const int n = 2000;
  std::vector<double> q(n), qd(n), zero(n, 0.0), qdd(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const double t = i * 1e-3;
    q[i] = 50.0 * std::sin(M_PI * t / 2.0);  // up then down: one reversal at t = 1 s
    qd[i] = 50.0 * M_PI / 2.0 * std::cos(M_PI * t / 2.0);
  }
  log.signals = {{"q_motor", q}, {"q_motor_dot", qd}, {"q_motor_ddot", qdd},
                 {"q_load", std::vector<double>(n, 0.5)}, {"q_load_ddot", qdd}};
  log.noise_rms = {{"q_motor", 1e-4}, {"q_load", 1e-5}};
  KnownConstants c;
  c.gear_ratio = 50.0;
  const std::vector<std::string> once = ExcitationWarnings(ModelKind::kRig, log, c);
  for (const std::string& w : once) EXPECT_EQ(w.find("does not change sign"), std::string::npos) << w;
  EXPECT_TRUE(std::any_of(once.begin(), once.end(), [](const std::string& w) {
    return w.find("changes sign only once") != std::string::npos;
  }));
  for (int i = 0; i < n; ++i) log.signals["q_motor_dot"][i] = 1.0 + 0.1 * std::sin(i * 0.01);
  const std::vector<std::string> never = ExcitationWarnings(ModelKind::kRig, log, c);
  EXPECT_TRUE(std::any_of(never.begin(), never.end(), [](const std::string& w) {
    return w.find("does not change sign") != std::string::npos;
  }));
}

// `--log a.csv --log a.csv` wrote the fit block as a map keyed by the log: a duplicate key.
TEST(RealLogNoGarbageTest, SameLogTwiceGivesAReadablePlantFile) {
  const std::string log = WriteTemp("twice.csv", SynthesizeRigLog(Rig(15.12), Short(), 5));
  IdentifyOptions options;
  options.logs = {log, log};
  options.output_error = false;
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const std::string text = io::FormatPlantFile(r.plant);
  const io::PlantFile back = io::ParsePlantFile(text, "twice.yaml");
  const io::YamlNode id = io::YamlNode::Parse(back.identification_yaml, "identification");
  EXPECT_EQ(id.Get("fit").Get("estimation").Elements().size(), 2u);
}

TEST(RealLogUnitsTest, TimeInMillisecondsNamesTheTimeScale) {
  const std::string msg = IdentifyError(ExampleLog(400, [](std::vector<double>* c) { (*c)[0] *= 1000.0; }));
  EXPECT_NE(msg.find("identification.columns.t.scale: 0.001"), std::string::npos) << msg;
}

TEST(RealLogUnitsTest, LinkAngleInDegreesNamesTheScale) {
  const std::string msg = IdentifyError(ExampleLog(4000, [](std::vector<double>* c) {
    (*c)[1] *= 180.0 / M_PI;
    (*c)[2] *= 180.0 / M_PI;
  }));
  EXPECT_NE(msg.find("identification.columns.q_load.scale: 0.017453292519943295"), std::string::npos)
      << msg;
}

TEST(RealLogUnitsTest, MotorAngleOnTheLinkSideNamesTheGearRatio) {
  // The KUKA export's motor column: motor angle / gear ratio. This gave "b_load, k_d are not
  // identifiable ... collinear".
  const std::string msg = IdentifyError(ExampleLog(400, [](std::vector<double>* c) { (*c)[2] /= 50.0; }));
  EXPECT_NE(msg.find("identification.columns.q_motor.scale: 50"), std::string::npos) << msg;
}

TEST(RealLogUnitsTest, OneEncoderInDegreesIsNamed) {
  const std::string msg = IdentifyError(
      ExampleLog(400, [](std::vector<double>* c) { (*c)[2] *= 180.0 / M_PI; }),
      "identification:\n  ranges: {q_motor: [-1e6, 1e6]}\n");
  EXPECT_NE(msg.find("identification.columns.q_motor.scale: 0.017453292519943295"),
            std::string::npos) << msg;
}

TEST(RealLogUnitsTest, WrongGearRatioIsNamedWithTheDataValue) {
  const std::string msg = IdentifyError(ExampleLog(400, [](std::vector<double>*) {}, GearRatioLine::kDrop),
                                        "identification:\n  constants: {gear_ratio: 120}\n");
  EXPECT_NE(msg.find("gear ratio of about 5"), std::string::npos) << msg;  // 50, to 4 digits
  EXPECT_NE(msg.find("identification.constants.gear_ratio"), std::string::npos) << msg;
}

TEST(RealLogUnitsTest, ReversedEncoderIsNamed) {
  const std::string msg = IdentifyError(ExampleLog(400, [](std::vector<double>* c) { (*c)[2] = -(*c)[2]; }));
  EXPECT_NE(msg.find("identification.columns.q_motor.scale: -1"), std::string::npos) << msg;
}

// Iterations, segment length, cut-off and decimation come from the spec (and the command
// line, which overrides it: IdentifyOptions); output error stopped at 50 iterations,
// settable nowhere.
TEST(RealLogLimitsTest, SpecLimitsReachTheFit) {
  const std::string log = WriteTemp("limits.csv", SynthesizeRigLog(Rig(15.12), Short(), 6));
  IdentifyOptions options;
  options.logs = {log};
  options.spec_path = WriteTemp("limits.yaml",
                                "identification:\n  max_iterations: 1\n  segment_duration: 0.1\n"
                                "  preprocessing: {cutoff_hz: 42, decimation: 2}\n");
  IdentifyResult r = Identify(options);
  ASSERT_FALSE(r.output_error.solves.empty());
  EXPECT_EQ(r.output_error.solves.front().iterations, 1);
  EXPECT_EQ(r.output_error.status, FitStatus::kNoConvergence);
  EXPECT_EQ(r.preprocessed.front().cutoff_hz, 42.0);
  EXPECT_EQ(r.preprocessed.front().decimation, 2);
  EXPECT_NEAR(r.output_error.num_segments, 3.0 / 0.1, 2.0);
  // The command line wins over the spec.
  options.output_error_max_iterations = 200;
  options.cutoff_hz = 30.0;
  r = Identify(options);
  EXPECT_EQ(r.output_error.status, FitStatus::kConverged) << r.output_error.message;
  EXPECT_EQ(r.preprocessed.front().cutoff_hz, 30.0);
}

}  // namespace
}  // namespace ninatune::identification
