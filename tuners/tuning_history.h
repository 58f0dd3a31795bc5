// The JSON-lines history of a tuning run, which is also its checkpoint (DESIGN.md section 7).
//
// Line 1 is a header {"ninatune_history":1,"problem_hash":"...","seed":S,"dimension":n,...};
// then one line per evaluation, written and flushed as soon as it is known:
//
//   {"eval":12,"stage":"isres","x":[...],"gains":{"load_1.K":...},"cost":...,
//    "feasible":true,"constraints":[...],"scenario_costs":[...],"failures":[0,1,0,0,0],
//    "simulations":3,"status":["ok","diverged",...],"k_min":[...],"margin":[...],
//    "steps":[...],"error_test_failures":[...],"jacobians":[...],"rhs":[...],
//    "nonlinear_failures":[...],"wall_seconds":[...]}
//
// The last six keys are the integrator's work per simulation, in scenario order (so a slow
// candidate shows as a slow candidate); they are informational and not read back. All but
// `wall_seconds` are deterministic; `wall_seconds` (the simulation's wall time in seconds)
// is the one value of the file that differs between two runs of the same command.
//
// Every double is the shortest decimal that reads back as the same double, so a resumed run
// replays the recorded evaluations bit for bit: the search is deterministic for a given
// problem and seed, so it asks for the same x in the same order, is answered from the file
// until the file runs out, and then continues live. Non-finite values are written as null
// in the informational k_min and margin fields; in the replayed cost, constraints and
// scenario_costs (an overflowing objective or constraint of an extreme but valid problem) as
// Infinity, -Infinity or NaN, as Python's json writes and reads them, so that they replay
// exactly. A truncated last line (a run killed while writing) is ignored.
//
// Read back through the one bounded reader (io::ReadTextFile): a history above
// NINATUNE_MAX_INPUT_MB (256 MiB) is refused by its size before it is read.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "tuners/objective.h"

namespace ninatune::tuners {

// What replay needs from one recorded evaluation.
struct RecordedEvaluation {
  int index = 0;
  std::vector<double> x;
  double cost = 0.0;
  bool feasible = false;
  std::vector<double> constraints;
  std::vector<double> scenario_costs;
  FailureCounts failures{};
  long simulations = 0;
};

struct HistoryHeader {
  std::string problem_hash;
  std::uint64_t seed = 0;
  int dimension = 0;
  int max_evals = 0;
};

std::string FormatHistoryHeader(const HistoryHeader& header);
std::string FormatHistoryLine(int index, const std::string& stage, const std::vector<double>& x,
                              const std::vector<std::string>& gain_labels,
                              const CandidateEvaluation& evaluation, long simulations);

// Reads a history file. Throws core::InputError naming the file and line when a complete line
// does not parse, when its decision vector is not `expected.dimension` long, or when the
// header does not match `expected` (another problem or seed); naming the file, `--resume`
// and the limit when the file is above the input limit.
// `complete_bytes` (optional): the length of the file up to its last complete line, where
// a resumed run must continue writing (after cutting off a torn last line).
std::vector<RecordedEvaluation> ReadHistory(const std::string& path,
                                            const HistoryHeader& expected,
                                            std::size_t* complete_bytes = nullptr);

}  // namespace ninatune::tuners
