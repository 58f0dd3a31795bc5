#include "src/io/trace_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "src/core/check.h"
#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

using simulation::SubsystemTrace;
using simulation::Trace;
using testing::ScratchDir;

SubsystemTrace Subsystem(const std::string& name, std::size_t rows, double base, bool nina) {
  SubsystemTrace s;
  s.name = name;
  for (std::size_t k = 0; k < rows; ++k) {
    const double x = base + static_cast<double>(k);
    s.ref.push_back(x + 0.1);
    s.ref_dot.push_back(-1.0);
    s.q.push_back(x + 0.2);
    s.q_dot.push_back(-2.0);
    s.e.push_back(x + 0.3);
    s.xi.push_back(x + 0.4);
    s.tau.push_back(x + 0.5);
    s.F.push_back(x + 0.6);
    s.F_hat.push_back(x + 0.7);
    if (nina) {
      s.W_hat.push_back(x + 0.8);
      s.Fs_hat.push_back(x + 0.9);
      s.saturated.push_back(k % 2 == 1 ? 1 : 0);
    }
  }
  return s;
}

Trace TwoJointTrace(std::size_t rows, bool nina, bool joint_series) {
  Trace trace;
  for (std::size_t k = 0; k < rows; ++k) trace.time.push_back(1e-3 * static_cast<double>(k));
  trace.subsystems = {Subsystem("load_1", rows, 0, nina), Subsystem("motor_1", rows, 10, nina),
                      Subsystem("load_2", rows, 20, nina), Subsystem("motor_2", rows, 30, nina)};
  if (joint_series) {
    trace.elastic_torque = {std::vector<double>(rows, 1.5), std::vector<double>(rows, 2.5)};
    trace.disturbance = {std::vector<double>(rows, 0.0), std::vector<double>(rows, 10.0)};
  }
  return trace;
}

TEST(TraceCsvTest, HeaderIsExactlyAsSpecified) {
  const Trace trace = TwoJointTrace(3, true, true);
  std::string expected = "t";
  for (const char* name : {"load_1", "motor_1", "load_2", "motor_2"}) {
    for (const char* column : {"ref", "q", "e", "xi", "tau", "F", "F_hat"}) {
      expected += std::string(",") + name + "." + column;
    }
  }
  for (const char* name : {"load_1", "motor_1", "load_2", "motor_2"}) {
    for (const char* column : {"W_hat", "Fs_hat", "saturated"}) {
      expected += std::string(",") + name + "." + column;
    }
  }
  expected += ",tau_e_1,tau_e_2,dist_1,dist_2";
  const std::string text = FormatTraceCsv(trace);
  EXPECT_EQ(text.substr(0, text.find('\n')), expected);
  const std::vector<std::string> names = TraceColumnNames(trace);
  ASSERT_EQ(names.size(), 1u + 4 * 7 + 4 * 3 + 4);
  EXPECT_EQ(names[1], "load_1.ref");
  EXPECT_EQ(names[7], "load_1.F_hat");
  EXPECT_EQ(names[8], "motor_1.ref");
}

TEST(TraceCsvTest, ExtraColumnsOnlyWhenRecorded) {
  const std::vector<std::string> names = TraceColumnNames(TwoJointTrace(2, false, false));
  ASSERT_EQ(names.size(), 1u + 4 * 7);
  EXPECT_EQ(names.back(), "motor_2.F_hat");
}

TEST(TraceCsvTest, LoadReferenceDerivativesFollowLastWhenRecorded) {
  Trace trace = TwoJointTrace(2, true, true);
  const std::vector<std::string> before = TraceColumnNames(trace);
  for (SubsystemTrace& s : trace.subsystems) {
    s.motor_side = s.name.starts_with("motor");
    s.ref_ddot = {-3.0, -4.0};
  }
  const std::vector<std::string> names = TraceColumnNames(trace);
  ASSERT_EQ(names.size(), before.size() + 4);
  EXPECT_TRUE(std::equal(before.begin(), before.end(), names.begin()));
  EXPECT_EQ(std::vector<std::string>(names.end() - 4, names.end()),
            (std::vector<std::string>{"load_1.ref_dot", "load_1.ref_ddot", "load_2.ref_dot",
                                      "load_2.ref_ddot"}));
  ScratchDir dir;
  const std::string path = dir.File("trace.csv");
  WriteTraceCsv(path, trace);
  const NumericCsv table = ReadTraceCsv(path);
  EXPECT_EQ(table.Column("load_2.ref_dot"), (std::vector<double>{-1.0, -1.0}));
  EXPECT_EQ(table.Column("load_1.ref_ddot"), (std::vector<double>{-3.0, -4.0}));
  trace.subsystems[2].ref_ddot.pop_back();
  EXPECT_THROW(FormatTraceCsv(trace), core::InvariantError);
}

TEST(TraceCsvTest, RowsFollowTheHeaderAndReadBack) {
  ScratchDir dir;
  Trace trace = TwoJointTrace(4, true, true);
  trace.subsystems[0].e[2] = 1.0 / 3.0;
  trace.subsystems[3].F_hat[3] = -1.234567890123e-7;
  const std::string path = dir.File("trace.csv");
  WriteTraceCsv(path, trace);
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"trace.csv"});
  const std::string text = testing::ReadText(path);
  const std::size_t second_line = text.find('\n') + 1;
  EXPECT_EQ(text.substr(second_line, text.find(',', second_line) - second_line), "0");

  const NumericCsv table = ReadTraceCsv(path);
  EXPECT_EQ(table.columns, TraceColumnNames(trace));
  ASSERT_EQ(table.num_rows(), 4u);
  EXPECT_EQ(table.Column("t")[3], 0.003);
  EXPECT_EQ(table.Column("load_1.e")[2], 1.0 / 3.0);  // every double reads back to its bits
  EXPECT_EQ(table.Column("motor_2.F_hat")[3], -1.234567890123e-7);
  EXPECT_EQ(table.Column("load_2.saturated"), (std::vector<double>{0, 1, 0, 1}));
  EXPECT_EQ(table.Column("dist_2"), (std::vector<double>(4, 10.0)));
  EXPECT_EQ(table.Column("motor_1.q")[1], 11.2);
}

TEST(TraceCsvTest, NonFiniteValuesAreWrittenAndReadBack) {
  ScratchDir dir;
  Trace trace = TwoJointTrace(2, false, false);
  trace.subsystems[1].xi[1] = std::numeric_limits<double>::infinity();
  trace.subsystems[1].F[1] = std::numeric_limits<double>::quiet_NaN();
  const std::string path = dir.File("trace.csv");
  WriteTraceCsv(path, trace);
  const NumericCsv table = ReadTraceCsv(path);
  EXPECT_TRUE(std::isinf(table.Column("motor_1.xi")[1]));
  EXPECT_TRUE(std::isnan(table.Column("motor_1.F")[1]));
}

TEST(TraceCsvTest, SeriesOfTheWrongLengthIsAnInvariantError) {
  Trace trace = TwoJointTrace(3, true, false);
  trace.subsystems[2].tau.pop_back();
  EXPECT_THROW(FormatTraceCsv(trace), core::InvariantError);
  trace = TwoJointTrace(3, true, false);
  trace.subsystems[0].saturated.pop_back();
  EXPECT_THROW(FormatTraceCsv(trace), core::InvariantError);
}

}  // namespace
}  // namespace ninatune::io
