// ScenarioOutcome <-> bytes, for executors that move outcomes between processes (the MPI
// executor, tuners/mpi_evaluator.h). Doubles travel as their 8 bytes, so an outcome read back
// is bit-identical to the one written: the search sees the same numbers whichever process
// ran the simulation. The encoding is for processes of one job on machines of one kind (same
// byte order and double format), not a file format.
//
// Thread safety: pure functions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tuners/objective.h"

namespace ninatune::tuners {

// Appends `outcome` to `bytes`.
void EncodeOutcome(const ScenarioOutcome& outcome, std::vector<std::uint8_t>* bytes);
void EncodeText(const std::string& text, std::vector<std::uint8_t>* bytes);

// Reads one outcome at `*offset` and advances it. Throws std::runtime_error on truncated or
// malformed bytes (a broken transfer, never user input).
ScenarioOutcome DecodeOutcome(const std::vector<std::uint8_t>& bytes, std::size_t* offset);
std::string DecodeText(const std::vector<std::uint8_t>& bytes, std::size_t* offset);

}  // namespace ninatune::tuners
