#include "src/io/reference_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

using testing::ScratchDir;
using testing::ThrowsInputError;

TEST(ReferenceCsvTest, ReadsCommentsHeaderAndColumns) {
  const NumericCsv table =
      ParseNumericCsv("# key: value\n\n t , r,x\r\n0, 1.5 ,+2\n\n1e-3,-2,3e2\n", "table.csv");
  EXPECT_EQ(table.columns, (std::vector<std::string>{"t", "r", "x"}));
  EXPECT_EQ(table.num_rows(), 2u);
  EXPECT_EQ(table.row_lines, (std::vector<int>{4, 6}));
  EXPECT_EQ(table.Column("t"), (std::vector<double>{0, 1e-3}));
  EXPECT_EQ(table.Column("x"), (std::vector<double>{2, 300}));
  EXPECT_EQ(table.ColumnIndex("r"), 1);
  EXPECT_EQ(table.ColumnIndex("q"), -1);
  EXPECT_TRUE(
      ThrowsInputError([&] { table.Column("q"); }, "table.csv", 1, "q", "missing column 'q'"));
}

TEST(ReferenceCsvTest, BadCellsAndRowsNameLineAndColumn) {
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("t,r\n0,1\n1,abc\n", "a.csv"); }, "a.csv", 3,
                               "r", "expected a finite number, found 'abc'"));
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("t,r\n0,nan\n", "a.csv"); }, "a.csv", 2, "r",
                               "expected a finite number, found 'nan'"));
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("t,r\n0,1,2\n", "a.csv"); }, "a.csv", 2, "",
                               "expected 2 comma-separated values (one per column), found 3"));
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("t,t\n", "a.csv"); }, "a.csv", 1, "t",
                               "duplicate column name"));
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("t,,r\n", "a.csv"); }, "a.csv", 1, "",
                               "empty column name"));
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("# only a comment\n", "a.csv"); }, "a.csv", 0,
                               "", "the file is empty"));
  const NumericCsv lenient = ParseNumericCsv("t,r\n0,nan\n1,-inf\n", "a.csv", true);
  EXPECT_TRUE(std::isnan(lenient.Column("r")[0]));
  EXPECT_EQ(lenient.Column("r")[1], -INFINITY);
}

TEST(ReferenceCsvTest, ReferenceNeedsStrictlyIncreasingTimeAndTwoRows) {
  ScratchDir dir;
  const std::string good = dir.Write("good.csv", "t,r\n0,0\n0.5,1\n");
  const controllers::TableReference reference = ReadReferenceCsv(good, "r");
  EXPECT_EQ(reference.source, good);
  EXPECT_EQ(reference.value, (std::vector<double>{0, 1}));

  const std::string repeated = dir.Write("repeated.csv", "t,r\n0,0\n0.5,1\n0.5,2\n");
  EXPECT_TRUE(ThrowsInputError([&] { ReadReferenceCsv(repeated, "r"); }, repeated, 4, "t",
                               "time must be strictly increasing"));
  const std::string one_row = dir.Write("one.csv", "t,r\n0,0\n");
  EXPECT_TRUE(ThrowsInputError([&] { ReadReferenceCsv(one_row, "r"); }, one_row, 0, "t",
                               "at least two rows"));
  const std::string no_t = dir.Write("no_t.csv", "time,r\n0,0\n1,1\n");
  EXPECT_TRUE(
      ThrowsInputError([&] { ReadReferenceCsv(no_t, "r"); }, no_t, 1, "t", "missing column 't'"));
  const std::string missing = dir.File("missing.csv");
  EXPECT_TRUE(
      ThrowsInputError([&] { ReadReferenceCsv(missing, "r"); }, missing, 0, "", "does not exist"));
  const std::string directory = dir.path().string();
  EXPECT_TRUE(
      ThrowsInputError([&] { ReadNumericCsv(directory); }, directory, 0, "", "is a directory"));
}

// A CR-only file (classic Mac OS) was read as one line: a leading comment made it "empty".
// Refused by name, on line 1; CRLF (the last line without an ending too) is still read.
TEST(ReferenceCsvTest, CrOnlyLineEndingsAreRefusedByName) {
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("# rig log\rt,r\r0,1\r1,2\r", "mac.csv"); },
                               "mac.csv", 1, "", "CR-only line endings"));
  EXPECT_TRUE(ThrowsInputError([] { ParseNumericCsv("t,r\r0,1\r", "mac.csv"); }, "mac.csv", 1, "",
                               "CR-only line endings"));
  const NumericCsv crlf = ParseNumericCsv("# rig log\r\nt,r\r\n0,1\r\n1,2", "dos.csv");
  EXPECT_EQ(crlf.Column("r"), (std::vector<double>{1, 2}));
}

// With `keep`, only the named columns are stored (a log of 20,000 columns took 568 MB when all
// were): the others' data stay empty, yet their cells are still checked, at their line and
// column, and the kept ones read as without `keep`.
TEST(ReferenceCsvTest, OnlyTheKeptColumnsAreStoredAndTheOthersStillChecked) {
  const std::string text = "# log\nt,unused,r,other\n0,5,1.5,7\n1e-3,6,-2,8\n";
  const NumericCsv all = ParseNumericCsv(text, "wide.csv");
  const NumericCsv kept =
      ParseNumericCsv(text, "wide.csv", false, std::vector<std::string>{"t", "r", "absent"});
  EXPECT_EQ(kept.columns, all.columns);
  EXPECT_EQ(kept.row_lines, all.row_lines);
  EXPECT_EQ(kept.Column("t"), all.Column("t"));
  EXPECT_EQ(kept.Column("r"), all.Column("r"));
  EXPECT_TRUE(kept.data[1].empty());
  EXPECT_TRUE(kept.data[3].empty());
  // A column not kept has no data: reading it is an error naming it, never an empty column
  // beside num_rows() rows.
  for (const std::string name : {"unused", "other"}) {
    try {
      (void)kept.Column(name);
      ADD_FAILURE() << "Column(\"" << name << "\") returned for a column not kept";
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find("column '" + name + "' was not kept"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(all.Column("other"), (std::vector<double>{7, 8}));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        ParseNumericCsv("t,unused\n0,1\n1,abc\n", "wide.csv", false, std::vector<std::string>{"t"});
      },
      "wide.csv", 3, "unused", "expected a finite number, found 'abc'"));
}

}  // namespace
}  // namespace ninatune::io
