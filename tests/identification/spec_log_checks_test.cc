// Spec values and logs that are legal but would turn the identification into garbage, named
// at their key before any fitting (identification/spec_log_checks.h, experiment_log.h,
// experiment_spec.h): a given delay as long as the log, a cut-off outside the log's band, a
// column scale of no unit, a dead encoder, a log far larger than identification needs. Each
// of these used to reach the fit, which then named its own fault (not_identifiable,
// no_convergence, non_finite_model) or, for the size, ran for minutes.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "identification/identify.h"
#include "identification/spec_log_checks.h"
#include "identification/synthetic_log.h"
#include "tests/identification/truth_rig.h"
#include "src/io/text_file.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

using io::testing::ThrowsInputError;

// A 2 s, 1 kHz log of the truth rig (2001 rows).
std::string ShortLog() {
  ExcitationSpec e;
  e.duration = 2.0;
  e.ramp_time = 0.5;
  e.substeps = 4;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  return SynthesizeRigLog(TruthRig(), e, 5);
}

// `log` with its header row and every data row split into cells and passed through
// `edit(&cells, column, row)`: `column` is the index of column `name` in the header (which
// must have it), `row` is -1 for the header and counts the data rows from 0. Comment and
// blank lines are kept as they are.
template <typename Edit>
std::string EditRows(const std::string& log, const std::string& name, Edit edit) {
  std::istringstream in(log);
  std::ostringstream out;
  std::size_t column = 0;
  int row = -1;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') {
      out << line << '\n';
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream split(line);
    for (std::string c; std::getline(split, c, ',');) cells.push_back(c);
    if (row < 0) {
      const auto at = std::find(cells.begin(), cells.end(), name);
      EXPECT_NE(at, cells.end()) << "no column " << name;
      if (at == cells.end()) return log;
      column = static_cast<std::size_t>(at - cells.begin());
    }
    edit(&cells, column, row++);
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << '\n';
  }
  return out.str();
}

// `log` with column `name` replaced: every data row's cell by `cell(row index)`, the header's
// name by `header` (the same name when empty).
template <typename Cell>
std::string ReplaceColumn(const std::string& log, const std::string& name, Cell cell,
                          const std::string& header = "") {
  return EditRows(log, name, [&](std::vector<std::string>* cells, std::size_t column, int row) {
    if (row >= 0) {
      (*cells)[column] = cell(row);
    } else if (!header.empty()) {
      (*cells)[column] = header;
    }
  });
}

// `log` without its last data row.
std::string DropLastRow(const std::string& log) {
  const std::size_t end = log.find_last_of('\n', log.size() - 2);
  return log.substr(0, end + 1);
}

// `log` without column `name`.
std::string RemoveColumn(const std::string& log, const std::string& name) {
  return EditRows(log, name, [](std::vector<std::string>* cells, std::size_t column, int) {
    cells->erase(cells->begin() + static_cast<std::ptrdiff_t>(column));
  });
}

IdentifyOptions OptionsFor(const std::string& log, const std::string& spec = "") {
  IdentifyOptions options;
  options.logs = {log};
  if (!spec.empty()) options.spec_path = spec;
  return options;
}

// A given delay of 0.9 s on a 2 s log: the advanced channel was its last sample for half
// the log (the fit then ended in not_identifiable / no_convergence). Now exit 2 at the key.
TEST(SpecLogChecksTest, AGivenDelayOfAQuarterOfTheLogIsNamedAtItsKey) {
  const io::testing::ScratchDir dir;
  const std::string log = dir.Write("log.csv", ShortLog());
  const std::string spec =
      dir.Write("delay.yaml", "identification:\n  alignment:\n    q_load: 0.9\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, spec)); }, spec, 3,
                               "identification.alignment.q_load",
                               "expected |delay| below a quarter of the log (0.5 s)"));
  const std::string negative =
      dir.Write("negative.yaml", "identification:\n  alignment: {tau_motor: -0.6}\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, negative)); }, negative, 2,
                               "identification.alignment.tau_motor", "shifts tau_motor by 600 samples"));
  const std::string nan = dir.Write("nan.yaml", "identification:\n  alignment: {q_load: .nan}\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, nan)); }, nan, 2,
                               "identification.alignment.q_load", "finite"));
}

// A 1.999 s log (2000 rows at 1 ms): a delay of exactly 1.999 / 4 s was accepted, the
// bound having been (rows - 1) x the median period, a few ulps above the time span.
TEST(SpecLogChecksTest, ADelayOfExactlyAQuarterOfTheLogsSpanIsRefused) {
  const io::testing::ScratchDir dir;
  const std::string log = dir.Write("log.csv", DropLastRow(ShortLog()));
  const std::string spec = dir.Write("q.yaml", "identification:\n  alignment: {q_load: 0.49975}\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, spec)); }, spec, 2,
                               "identification.alignment.q_load",
                               "of the 2000-sample log " + log + " (1.999 s): expected |delay| below "
                               "a quarter of the log (0.49975 s)"));
}

// A delay for tau_load on a log without that channel was silently dropped.
TEST(SpecLogChecksTest, ADelayForAChannelTheLogLacksIsRefused) {
  const io::testing::ScratchDir dir;
  const std::string log = dir.Write("notl.csv", RemoveColumn(ShortLog(), "tau_load"));
  const std::string spec = dir.Write("tl.yaml", "identification:\n  alignment: {tau_load: 0.001}\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, spec)); }, spec, 2,
                               "identification.alignment.tau_load",
                               "the log " + log + " has no tau_load channel"));
}

// A cut-off of 1e-300 Hz left the mean of the log (no_excitation blamed the log); 600 Hz at
// 1 kHz was silently clamped to 450 Hz. Now both are exit 2 at the key, or at the flag.
TEST(SpecLogChecksTest, ACutoffOutsideTheLogsBandIsNamedAtItsKeyOrFlag) {
  const io::testing::ScratchDir dir;
  const std::string log = dir.Write("log.csv", ShortLog());
  const std::string tiny = dir.Write(
      "tiny.yaml", "identification:\n  preprocessing:\n    order: 4\n    cutoff_hz: 1e-300\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, tiny)); }, tiny, 4,
                               "identification.preprocessing.cutoff_hz",
                               "below the frequency resolution of " + log + " (1 / 2 s = 0.5 Hz)"));
  const std::string high =
      dir.Write("high.yaml", "identification:\n  preprocessing: {cutoff_hz: 600}\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, high)); }, high, 2,
                               "identification.preprocessing.cutoff_hz",
                               "above the Nyquist frequency of " + log + " (500 Hz"));
  IdentifyOptions flag = OptionsFor(log, high);
  flag.cutoff_hz = 0.1;
  EXPECT_TRUE(ThrowsInputError([&] { Identify(flag); }, "--cutoff-hz", 0, "--cutoff-hz",
                               "a low-pass cut-off of 0.1 Hz is below the frequency resolution"));
  // The remedy names what set the cut-off: the flag, or the spec key.
  EXPECT_TRUE(ThrowsInputError([&] { Identify(flag); }, "--cutoff-hz", 0, "--cutoff-hz",
                               "(drop --cutoff-hz to choose it from the data)"));
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, high)); }, high, 2,
                               "identification.preprocessing.cutoff_hz",
                               "(leave identification.preprocessing.cutoff_hz out to choose it"));
}

// A time scale that makes the sampling period implausible: the message names the scale the
// spec set, not the advice for a millisecond column with no scale.
TEST(SpecLogChecksTest, AnImplausibleScaledPeriodNamesTheTimeScaleThatWasSet) {
  const io::testing::ScratchDir dir;
  const std::string log = dir.Write("log.csv", ShortLog());
  const std::string spec =
      dir.Write("t.yaml", "identification:\n  columns:\n    t: {column: t, scale: 1e-9}\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, spec)); }, log, 0, "t",
                               "s after scaling, not a plausible period for a joint"));
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, spec)); }, log, 0, "t",
                               "the spec scales column 't' by identification.columns.t.scale: 1e-09"));
}

// A scale of 0, 1e-300 or 1e300 is no unit factor (0 and 1e-300 made the signal vanish, the
// fit ended in not_identifiable or non_finite_model); a time scale must be positive. A
// negative angle or torque scale stays legal: it is the frame check's remedy for an encoder
// counting the other way round.
TEST(SpecLogChecksTest, AColumnScaleThatIsNoUnitFactorIsNamedAtItsLine) {
  auto spec = [](const std::string& mapping) {
    return "identification:\n  columns:\n    " + mapping + "\n";
  };
  auto throws = [&](const std::string& mapping, const std::string& key, const std::string& what) {
    return ThrowsInputError([&] { ParseExperimentSpec(spec(mapping), "s.yaml"); }, "s.yaml", 3,
                            key, what);
  };
  EXPECT_TRUE(throws("q_load: {column: enc, scale: 0}", "identification.columns.q_load.scale",
                     "expected a non-zero scale"));
  EXPECT_TRUE(throws("q_load: {column: enc, scale: 1e-300}", "identification.columns.q_load.scale",
                     "expected a unit factor of magnitude within [1e-09, 1e+09]"));
  EXPECT_TRUE(throws("tau_motor: {column: u, scale: -1e300}",
                     "identification.columns.tau_motor.scale", "found -1e+300"));
  EXPECT_TRUE(throws("t: {column: time, scale: -0.001}", "identification.columns.t.scale",
                     "expected a positive time scale"));
  EXPECT_TRUE(throws("q_load: {column: enc, scale: .inf}", "identification.columns.q_load.scale",
                     "finite"));
  EXPECT_NO_THROW(ParseExperimentSpec(spec("q_motor: {column: enc, scale: -1}"), "s.yaml"));
  EXPECT_NO_THROW(ParseExperimentSpec(spec("q_load: {column: enc, scale: 1.5e-9}"), "s.yaml"));
}

// A motor encoder that changes in 3 samples of 2001 while the link travels 0.5 rad: the fit
// used to take the joint for a spring. Now exit 2 naming the column before any fit.
TEST(SpecLogChecksTest, ADeadMotorEncoderIsNamedBeforeAnyFit) {
  const io::testing::ScratchDir dir;
  const std::string few = dir.Write("few.csv", ReplaceColumn(ShortLog(), "q_motor", [](int row) {
                                      return row < 500 ? "0" : (row < 1000 ? "0.1" : (row < 1500 ? "0.2" : "0.3"));
                                    }));
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(few)); }, few, 0, "q_motor",
                               "a dead encoder: column 'q_motor' (q_motor) changes in 3 of 2001 "
                               "samples while q_load travels"));
}

// A load encoder that is constant while the motor moves (a dead encoder, or a clamped link:
// the data cannot tell them apart) ran the output error into no_convergence after 50
// iterations. Now a not_identifiable fault of the link's parameters, naming the column and
// the spec keys, before any fit (the equation error names them by its zero columns,
// IdentificationFaultTest.ZeroRegressorColumnsNameTheirParameters).
TEST(SpecLogChecksTest, AStillLoadEncoderIsNamedBeforeTheOutputError) {
  const io::testing::ScratchDir dir;
  const std::string renamed = dir.Write(
      "renamed.csv", ReplaceColumn(ShortLog(), "q_load", [](int) { return "0.25"; }, "link_enc"));
  const std::string spec =
      dir.Write("map.yaml", "identification:\n  columns: {q_load: {column: link_enc}}\n");
  const IdentifyResult r = Identify(OptionsFor(renamed, spec));
  ASSERT_EQ(r.faults.size(), 1u) << FormatFaults(r.faults);
  EXPECT_EQ(r.faults[0].kind, FaultKind::kNotIdentifiable);
  EXPECT_EQ(r.faults[0].parameters, (std::vector<std::string>{"J_load", "b_load", "g_load"}));
  EXPECT_NE(r.faults[0].message.find(renamed + ": column 'link_enc' (q_load) changes in 0 of 2001 "
                                     "samples while q_motor changes in"),
            std::string::npos) << r.faults[0].message;
  EXPECT_NE(r.faults[0].message.find("identification.columns.q_load"), std::string::npos);
  EXPECT_EQ(r.output_error.residual_evaluations, 0);  // nothing was fitted
  EXPECT_TRUE(r.plant.identification_yaml.empty());
}

// The still load encoder's remedy, "fix J_load, b_load and g_load" (or priors), used to give
// the same fault. Now the spec deciding all three lets the fit run; two of three do not.
TEST(SpecLogChecksTest, AStillLoadEncoderIsNoFaultWhenTheSpecDecidesTheLink) {
  const io::testing::ScratchDir dir;
  const std::string still =
      dir.Write("still.csv", ReplaceColumn(ShortLog(), "q_load", [](int) { return "0.25"; }));
  const std::string two = "identification:\n  parameters:\n"
                          "    J_load: {initial: 1.25, fixed: true}\n"
                          "    b_load: {initial: 0.08, fixed: true}\n";
  const std::string spec_two = dir.Write("two.yaml", two);
  const std::string spec_all =
      dir.Write("all.yaml", two + "    g_load: {prior: {mean: 16.5, sigma: 1.0}}\n");
  auto still_fault = [](const IdentifyResult& r) {
    return std::any_of(r.faults.begin(), r.faults.end(), [](const IdentificationFault& f) {
      return f.kind == FaultKind::kNotIdentifiable &&
             f.message.find("(q_load) changes in 0 of 2001 samples") != std::string::npos;
    });
  };
  const IdentifyResult partly = Identify(OptionsFor(still, spec_two));
  EXPECT_TRUE(still_fault(partly)) << FormatFaults(partly.faults);
  const IdentifyResult decided = Identify(OptionsFor(still, spec_all));
  EXPECT_FALSE(still_fault(decided)) << FormatFaults(decided.faults);
  EXPECT_GT(decided.output_error.residual_evaluations, 0);  // the fit ran
}

// A log with more rows than max_samples is refused when it is read, before anything is
// fitted (2e6 rows ran for more than 300 s and 2.2 GB); the limit is a spec key and a flag.
TEST(SpecLogChecksTest, ALogAboveTheSampleLimitIsRefusedWhenRead) {
  const io::testing::ScratchDir dir;
  const std::string log = dir.Write("log.csv", ShortLog());
  const std::string spec = dir.Write("limit.yaml", "identification:\n  max_samples: 2000\n");
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(log, spec)); }, log, 0,
                               "identification.max_samples",
                               "the log has 2001 samples, more than the limit of 2000 "
                               "(identification.max_samples at " + spec + ":2; default 200000)"));
  IdentifyOptions flag = OptionsFor(log, spec);
  flag.max_samples = 1000;
  EXPECT_TRUE(ThrowsInputError([&] { Identify(flag); }, log, 0, "--max-samples",
                               "more than the limit of 1000 (--max-samples; default 200000)"));
  const ExperimentSpec defaults = ParseExperimentSpec("identification:\n  max_jitter: 0.1\n", "d.yaml");
  EXPECT_EQ(defaults.max_samples, 200000);
}

// `log` with the sign of every cell of column `name` flipped in the text (exact: -(-x) = x).
std::string NegateColumn(const std::string& log, const std::string& name) {
  return EditRows(log, name, [](std::vector<std::string>* cells, std::size_t column, int row) {
    std::string& cell = (*cells)[column];
    if (row >= 0) cell = cell.starts_with('-') ? cell.substr(1) : "-" + cell;
  });
}

// The torque checks of one rig log as identify runs them (CheckMotorTorque on the log
// preprocessed with the spec's settings).
std::vector<std::string> TorqueWarnings(const std::string& text, const ExperimentSpec& spec) {
  const KnownConstants constants{50.0, 0.05, {}};
  const ExperimentLog log = ParseExperimentLog(text, "log.csv", ModelKind::kRig, spec);
  return CheckMotorTorque(ModelKind::kRig, spec, constants, log,
                          Preprocess(log, ModelKind::kRig, spec.preprocessing, constants));
}

bool AnyContains(const std::vector<std::string>& warnings, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

// A scale of -1 on a correctly signed motor torque ran the fit into no_convergence or
// non_finite_model, which named neither the column nor the key. The sign is now read before
// the fit and a negative correlation is a warning naming the scale that inverts it, not a
// refusal: stretches of correctly signed closed-loop logs correlate negatively too (below).
TEST(SpecLogChecksTest, AnInvertedMotorTorqueIsWarnedWithTheScaleThatInvertsIt) {
  ExperimentSpec spec;
  EXPECT_TRUE(TorqueWarnings(ShortLog(), spec).empty());
  const std::vector<std::string> inverted = TorqueWarnings(NegateColumn(ShortLog(), "tau_motor"), spec);
  ASSERT_EQ(inverted.size(), 1u);
  EXPECT_TRUE(AnyContains(inverted, "log.csv: column 'tau_motor' (tau_motor = 1 x column) "
                                    "correlates with the motor acceleration at -"))
      << inverted[0];
  EXPECT_TRUE(AnyContains(inverted, "try identification.columns.tau_motor.scale: -1")) << inverted[0];
  spec.columns["tau_motor"] = ColumnMapping{"tau_motor", -2.0};
  spec.source = "s.yaml";
  spec.key_lines["columns.tau_motor.scale"] = 3;
  const std::vector<std::string> scaled = TorqueWarnings(ShortLog(), spec);
  EXPECT_TRUE(AnyContains(scaled, "(tau_motor = -2 x column (set at s.yaml:3))")) << scaled.at(0);
  EXPECT_TRUE(AnyContains(scaled, "try identification.columns.tau_motor.scale: 2")) << scaled.at(0);
}

TEST(SpecLogChecksTest, AnInvertedTorqueSensorIsWarnedWithTheScaleThatInvertsIt) {
  const ExperimentSpec spec;
  const std::vector<std::string> warnings = TorqueWarnings(NegateColumn(ShortLog(), "tau_load"), spec);
  EXPECT_TRUE(AnyContains(warnings, "column 'tau_load' (tau_load = 1 x column) correlates with "
                                    "the link acceleration at -"));
  EXPECT_FALSE(AnyContains(warnings, "tau_motor"));
}

// A correctly signed stretch of a closed-loop log whose torque correlates negatively with the
// acceleration (the feedback against a disturbance): identify must not refuse it.
TEST(SpecLogChecksTest, ACorrectlySignedStretchThatCorrelatesNegativelyIsNotRefused) {
  const std::string text = io::ReadTextFile(std::string(NINATUNE_SOURCE_DIR) +
                                            "/configs/examples/rig_2kg_estimation.csv");
  std::istringstream in(text);
  std::string line, stretch;
  for (int row = 0; std::getline(in, line); ++row) {
    if (line.starts_with('#')) continue;
    if (stretch.empty() || (row >= 1000 && row <= 1300)) stretch += line + "\n";
  }
  const ExperimentSpec spec;
  std::vector<std::string> warnings;
  EXPECT_NO_THROW(warnings = TorqueWarnings(stretch, spec));
  EXPECT_TRUE(AnyContains(warnings, "correlates with the motor acceleration at -"))
      << "the stretch no longer correlates negatively: pick another to keep this test meaningful";
}

// A motor torque column that is constant while the motor moves (a dead drive channel, the
// wrong column) ran the output error into no_convergence after 150 iterations, naming
// neither. Now exit 2 naming the column before any fit; a torque that switches a few times
// (bang-bang) is not dead.
TEST(SpecLogChecksTest, AConstantMotorTorqueWhileTheMotorMovesIsNamedBeforeAnyFit) {
  const io::testing::ScratchDir dir;
  const std::string dead =
      dir.Write("dead.csv", ReplaceColumn(ShortLog(), "tau_motor", [](int) { return "0"; }));
  EXPECT_TRUE(ThrowsInputError([&] { Identify(OptionsFor(dead)); }, dead, 0, "tau_motor",
                               "a dead torque channel: column 'tau_motor' (tau_motor) is constant "
                               "over its 2001 samples while q_motor moves"));
  const std::string switching = ReplaceColumn(ShortLog(), "tau_motor", [](int row) {
    return (row / 400) % 2 == 0 ? "0.5" : "-0.5";
  });
  EXPECT_NO_THROW(TorqueWarnings(switching, ExperimentSpec{}));
}

// The correlation the check reads: clearly positive on a correctly signed log, exactly the
// opposite on the inverted one (the balance is linear in the torque).
TEST(SpecLogChecksTest, TheTorqueCorrelationOfAnInvertedLogIsTheOpposite) {
  const ExperimentSpec spec;
  const KnownConstants constants{50.0, 0.05, {}};
  auto correlation = [&](const std::string& text) {
    const ExperimentLog log = ParseExperimentLog(text, "log.csv", ModelKind::kRig, spec);
    return TorqueAccelerationCorrelation(
        ModelKind::kRig, Preprocess(log, ModelKind::kRig, spec.preprocessing, constants), 50.0);
  };
  const double right = correlation(ShortLog());
  EXPECT_GT(right, 0.5);
  EXPECT_DOUBLE_EQ(correlation(NegateColumn(ShortLog(), "tau_motor")), -right);
}

// A log whose torque is recorded inverted, with the scale of -1 that corrects it, identifies
// exactly as the correctly signed log does (the scaled samples are the same numbers).
TEST(SpecLogChecksTest, AnInvertedTorqueWithScaleMinusOneFitsAsTheRightlySignedLog) {
  const io::testing::ScratchDir dir;
  const std::string right = dir.Write("right.csv", ShortLog());
  const std::string inverted = dir.Write("inverted.csv", NegateColumn(ShortLog(), "tau_motor"));
  const std::string spec = dir.Write(
      "neg.yaml", "identification:\n  columns:\n    tau_motor: {column: tau_motor, scale: -1}\n");
  const IdentifyResult a = Identify(OptionsFor(right));
  const IdentifyResult b = Identify(OptionsFor(inverted, spec));
  ASSERT_TRUE(a.faults.empty()) << FormatFaults(a.faults);
  ASSERT_TRUE(b.faults.empty()) << FormatFaults(b.faults);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  for (std::size_t j = 0; j < a.parameters.size(); ++j) {
    EXPECT_EQ(a.parameters[j].value, b.parameters[j].value) << a.parameters[j].name;
    EXPECT_EQ(a.parameters[j].sigma, b.parameters[j].sigma) << a.parameters[j].name;
  }
  EXPECT_EQ(a.output_error.final_cost, b.output_error.final_cost);
}

}  // namespace
}  // namespace ninatune::identification
