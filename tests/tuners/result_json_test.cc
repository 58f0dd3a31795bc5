// The search settings' field table (tuners/result_json.h): tune.json's "search" object has
// these keys in this order, with the algorithms by name.
#include "tuners/result_json.h"

#include <gtest/gtest.h>

#include <string>

#include "src/io/json_value.h"

namespace ninatune::tuners {
namespace {

TEST(SearchJsonTest, WritesTheRecordedSettingsInTableOrder) {
  SearchSpec s;
  s.seed = 18446744073709551615ULL;  // the largest seed reads back unchanged
  s.max_evals = 11;
  s.lhs_points = 2;
  s.global_algorithm = GlobalAlgorithm::kCmaes;
  s.global_evals = 5;
  s.local_algorithm = LocalAlgorithm::kBobyqa;
  s.local_evals = 3;
  s.local_starts = 4;
  s.wall_time = 9.0;  // not recorded
  EXPECT_EQ(io::FormatJson(SearchJson(s)),
            R"({"seed":18446744073709551615,"max_evals":11,"lhs_points":2,"global":"cmaes",)"
            R"("global_evals":5,"local":"bobyqa","local_evals":3,"local_starts":4})");
}

}  // namespace
}  // namespace ninatune::tuners
