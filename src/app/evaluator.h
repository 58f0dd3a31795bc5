// The batch evaluator of the CLI's tuning and verification commands (tuners/batch_evaluator.h):
// one place decides whether evaluations run on this process's OpenMP threads or, when the
// process was started by an MPI launcher and MPI support is built in, over the MPI ranks.
#pragma once

#include <memory>

#include "tuners/batch_evaluator.h"

namespace ninatune::app {

// `threads` <= 0: OpenMP's default per process.
std::unique_ptr<tuners::BatchEvaluator> MakeEvaluator(int threads);

// True on the process that prints progress and writes files (always, without MPI; rank 0
// under MPI).
bool IsOutputProcess();

}  // namespace ninatune::app
