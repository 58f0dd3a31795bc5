// RK4 sub-steps of the output error's step (identification/shooting_model.h StableSubsteps,
// spec shooting_substeps): 1 where one step is stable, enough where the Coulomb band's
// friction slope puts one step outside RK4's stability interval (the KUKA logs at 4 ms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <stdexcept>
#include <string>
#include <vector>

#include "identification/experiment_spec.h"
#include "identification/identify.h"
#include "identification/shooting_model.h"
#include "identification/shooting_substeps.h"
#include "identification/synthetic_log.h"
#include "identification/validation.h"
#include "tests/app/cli_runner.h"
#include "tests/identification/truth_rig.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

// ParameterNames order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor,
// tau_sensor_offset, q_load_offset, tau_load_bias.
constexpr double kTruth[11] = {1.25, 0.08, 16.5, 850.0, 1.8, 5.2e-4, 3e-4, 0.012, 0.0, 0.0, 0.0};
// The axis 2 A plant of reports/kuka/ (gear ratio 267.43, v_c 0.005654, 4 ms samples).
constexpr double kKuka[11] = {24.1, 0.0, 1205.0, 3.37e5, 600.0, 0.0366, 0.027, 2.24, 0.0, 0.0, 0.0};
const ShootingConstants kTruthConstants{50.0, 0.05};
const ShootingConstants kKukaConstants{267.42857142857144, 0.005654};

TEST(ShootingSubstepsTest, OneStepWhereOneStepIsStableEnoughWhereItIsNot) {
  // The truth rig at 1 ms: h lambda = 1e-3 (3e-4 + 0.012 / 0.05 + 1.8 / 2500) / 5.2e-4 = 0.46.
  EXPECT_NEAR(1e-3 * RigShootingModel::StiffestSlope(kTruth, kTruthConstants),
              1e-3 * (3e-4 + 0.012 / 0.05 + 1.8 / 2500.0) / 5.2e-4, 1e-12);
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kTruth, kTruthConstants, 1e-3), 1);
  // The KUKA plant at 4 ms: h lambda = 43.3, so ceil(43.3 / 2) = 22 sub-steps.
  const double eta = kKukaConstants.gear_ratio;
  const double h_lambda = 4e-3 * (0.027 + 2.24 / 0.005654 + 600.0 / (eta * eta)) / 0.0366;
  EXPECT_NEAR(4e-3 * RigShootingModel::StiffestSlope(kKuka, kKukaConstants), h_lambda, 1e-9);
  EXPECT_NEAR(h_lambda, 43.3, 0.05);
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3),
            static_cast<int>(std::ceil(h_lambda / 2.0)));
  // Just inside RK4's interval (2.785) one step stays; just outside, two.
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3 * 2.78 / h_lambda), 1);
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3 * 2.79 / h_lambda), 2);
  // The rigid axis: (F_v + F_c / v_c) / M.
  const double axis[4] = {2.0, 5.0, 0.3, 0.0};
  EXPECT_NEAR(RigidAxisShootingModel::StiffestSlope(axis, {1.0, 1e-3}), (5.0 + 0.3 / 1e-3) / 2.0,
              1e-12);
}

// The motor coasting inside the Coulomb band (0.001 rad/s, v_c 0.0057): one RK4 step of 4 ms
// throws its velocity out of the band, to more than 30x where it started (h lambda 43: the
// step amplifies by about 43^4 / 24 until tanh saturates), the sub-steps let it decay as
// friction does.
TEST(ShootingSubstepsTest, SubstepsKeepTheCoulombBandStable) {
  const auto plant = RigShootingModel::Rig(kKuka, kKukaConstants);
  const int n = StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3);
  auto largest_velocity = [&](int substeps) {
    double x[4] = {0.0, 0.0, 0.0, 1e-3};
    double largest = 0.0;
    for (int k = 0; k < 50; ++k) {
      Rk4Substeps<RigShootingModel>(plant, 0.0, 4e-3, substeps, x);
      largest = std::max(largest, std::isfinite(x[3]) ? std::abs(x[3]) : INFINITY);
    }
    return largest;
  };
  EXPECT_GT(largest_velocity(1), 30.0 * 1e-3);
  EXPECT_LE(largest_velocity(n), 1e-3);
  // One sub-step is exactly one RK4 step of h.
  double a[4] = {0.01, 2.0, 0.1, -0.5}, b[4] = {0.01, 2.0, 0.1, -0.5};
  Rk4Substeps<RigShootingModel>(plant, 3.0, 4e-3, 1, a);
  Rk4Step<RigShootingModel>(plant, 3.0, 4e-3, b);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a[i], b[i]);
}

// A 2 s log of the truth rig under the default excitation (0.5 s ramp), seed 5.
std::string TwoSecondTruthLog() {
  ExcitationSpec e;
  e.duration = 2.0;
  e.ramp_time = 0.5;
  e.substeps = 4;
  return SynthesizeRigLog(TruthRig(), e, 5);
}

std::vector<ParameterStart> StartOf(const double (&p)[11]) {
  std::vector<ParameterStart> start(11);
  for (int j = 0; j < 11; ++j) start[j].value = p[j];
  return start;
}

// A 4 ms log of `rows` samples (only its size and period matter to the choice).
ExperimentLog LogOf(int rows) {
  ExperimentLog log;
  log.sample_time = 4e-3;
  log.signals["t"].assign(static_cast<std::size_t>(rows), 0.0);
  return log;
}

// The equation error's J_motor of -1.5e-3 (a torque column scaled 1e-9) was raised to its
// floor 1e-6, whose slope made auto pick the cap of 1000 sub-steps and the fit ran for
// minutes in silence. Now a floored slope parameter says what the start is and takes 1.
TEST(ShootingSubstepsTest, AStartRaisedToAFloorDoesNotChooseTheCount) {
  KnownConstants constants;
  constants.gear_ratio = kKukaConstants.gear_ratio;
  constants.coulomb_velocity = kKukaConstants.coulomb_velocity;
  const std::vector<ExperimentLog> logs = {LogOf(2500)};
  std::vector<ParameterStart> start = StartOf(kKuka);
  const OutputErrorOptions automatic;
  const SubstepChoice physical = ChooseShootingSubsteps(ModelKind::kRig, logs, constants, start, automatic);
  EXPECT_EQ(physical.substeps, 22);
  EXPECT_EQ(physical.steps_per_evaluation, 22.0 * 2500);
  EXPECT_EQ(physical.start_problem, "");
  const std::string note = SubstepNote(ExperimentSpec{}, physical);
  EXPECT_NE(note.find("RK4 in 22 sub-steps per step (auto; one step has h lambda 43.3"), std::string::npos) << note;
  EXPECT_NE(note.find("costs about 22 times"), std::string::npos) << note;
  EXPECT_NE(note.find("identification.shooting_substeps"), std::string::npos) << note;

  start[5].value = 1e-6;
  start[5].below_floor = -1.5e-3;
  const SubstepChoice floored = ChooseShootingSubsteps(ModelKind::kRig, logs, constants, start, automatic);
  EXPECT_EQ(floored.substeps, 1);
  EXPECT_NE(floored.start_problem.find("J_motor = -0.0015 from the equation error, raised to 1e-06"),
            std::string::npos) << floored.start_problem;
  EXPECT_NE(SubstepNote(ExperimentSpec{}, floored).find("using 1"), std::string::npos);
  OutputErrorOptions given;
  given.substeps = 7;  // the spec's count is the spec's, whatever the start
  EXPECT_EQ(ChooseShootingSubsteps(ModelKind::kRig, logs, constants, start, given).substeps, 7);
}

// `shooting_substeps: 1000` was accepted on any log; now the work of one evaluation
// (decimated samples x sub-steps) is bounded before the fit, at the key.
TEST(ShootingSubstepsTest, TheWorkOfAnEvaluationIsBoundedBeforeTheFit) {
  SubstepChoice choice;
  choice.substeps = 250;
  choice.steps_per_evaluation = 250.0 * 2000;
  EXPECT_NO_THROW(CheckShootingWork(ExperimentSpec{}, choice));
  choice.steps_per_evaluation = 250.0 * 2001;
  EXPECT_TRUE(io::testing::ThrowsInputError([&] { CheckShootingWork(ExperimentSpec{}, choice); },
                                            "", 0, "identification.shooting_substeps",
                                            "the limit is 500000"));
  choice.substeps = 1;  // one step is never refused (max_samples bounds the log)
  choice.steps_per_evaluation = 2e6;
  EXPECT_NO_THROW(CheckShootingWork(ExperimentSpec{}, choice));

  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("log.csv", TwoSecondTruthLog())};
  options.spec_path = dir.Write("s.yaml", "identification:\n  shooting_substeps: 1000\n");
  EXPECT_TRUE(io::testing::ThrowsInputError(
      [&] { Identify(options); }, *options.spec_path, 2, "identification.shooting_substeps",
      "at the start values) over 2001 decimated samples are 2e+06 RK4 steps per evaluation of "
      "the output error; the limit is 500000"));
}

TEST(ShootingSubstepsTest, ACountBelowOneIsALogicError) {
  const auto plant = RigShootingModel::Rig(kTruth, kTruthConstants);
  double x[4] = {0.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(Rk4Substeps<RigShootingModel>(plant, 1.0, 1e-3, 0, x), std::logic_error);
}

// The validation used StableSubsteps at the estimates while the fit used the count of its
// start: the fit % then described another discretisation than the fitted one. A J_motor
// start 40x below the truth (h lambda 13.8 at 1 ms: auto takes 7) converges where one step
// is stable; the validation keeps the fit's 7, and the plant file records it.
TEST(ShootingSubstepsTest, TheValidationUsesTheFitsCount) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("log.csv", TwoSecondTruthLog())};
  options.spec_path =
      dir.Write("s.yaml", "identification:\n  parameters: {J_motor: {initial: 1.3e-5}}\n");
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.output_error_used);
  const int n = r.output_error.substeps;
  EXPECT_GT(n, 1);  // the start's h lambda (13.8) asks for sub-steps
  std::vector<double> estimates;
  for (const ParameterEstimate& p : r.parameters) estimates.push_back(p.value);
  // ... the estimates' do not: the validation used to take this count.
  EXPECT_EQ(ValidationSubsteps(ModelKind::kRig, 0, r.constants, estimates, 1e-3), 1);
  ASSERT_EQ(r.estimation_fit.size(), 1u);
  EXPECT_EQ(r.estimation_fit[0].substeps, n);
  const io::PlantFile& plant = r.faults.empty() || !r.rejected_plant ? r.plant : *r.rejected_plant;
  EXPECT_NE(plant.identification_yaml.find("rk4_substeps: " + std::to_string(n)), std::string::npos)
      << FormatFaults(r.faults);
}

// With auto choosing n > 1, the note came twice: from the library on stderr before the solve
// and again from the command after the fit (stdout). Now once, before the solve.
TEST(ShootingSubstepsTest, TheSubstepNoteIsPrintedOnce) {
  const std::filesystem::path dir = testing::FreshDirectory("substep_note");
  std::ofstream(dir / "log.csv") << TwoSecondTruthLog();
  std::ofstream(dir / "s.yaml") << "identification:\n  parameters: {J_motor: {initial: 1.3e-5}}\n";
  const std::string err = (dir / "stderr.txt").string();
  const testing::CliResult r = testing::RunCommand(
      "(" + std::string(NINATUNE_BINARY) + " identify --model rig --log " + (dir / "log.csv").string() +
      " --spec " + (dir / "s.yaml").string() + " --out " + (dir / "p.yaml").string() + " 2> " + err + ")");
  std::ifstream in(err);
  const std::string notes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto count = [](const std::string& text) {
    int n = 0;
    for (std::size_t at = text.find("sub-steps per step"); at != std::string::npos;
         at = text.find("sub-steps per step", at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count(notes), 1) << notes;
  EXPECT_NE(notes.find("output error: RK4 in 7 sub-steps per step (auto; one step has h lambda"),
            std::string::npos) << notes;
  EXPECT_EQ(count(r.output), 0) << r.output;  // stdout: not repeated after the fit
  EXPECT_NE(r.output.find("output error: "), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(ShootingSubstepsTest, TheSpecKeyIsAutoOrACount) {
  auto parse = [](const std::string& value) {
    return ParseExperimentSpec("identification:\n  shooting_substeps: " + value + "\n", "s.yaml");
  };
  EXPECT_EQ(ParseExperimentSpec("identification:\n  max_jitter: 0.1\n", "s.yaml").shooting_substeps, 0);
  EXPECT_EQ(parse("auto").shooting_substeps, 0);
  EXPECT_EQ(parse("8").shooting_substeps, 8);
  for (const char* bad : {"0", "1001", "2.5", "fast"}) {
    EXPECT_TRUE(io::testing::ThrowsInputError([&] { parse(bad); }, "s.yaml", 2,
                                              "identification.shooting_substeps", ""))
        << bad;
  }
}

}  // namespace
}  // namespace ninatune::identification
