// The MPI executor (DESIGN.md section 7; built when CMake finds MPI, NINATUNE_MPI=ON).
//
// Model: every rank runs the same command on the same inputs, so every rank runs the same
// deterministic search (NLopt is cheap next to one simulation); only the batches are split.
// In each BatchEvaluator::Evaluate the ranks take the batch's jobs dynamically from a shared
// counter on rank 0 (MPI one-sided fetch-and-add; as many at a time as a rank has OpenMP
// threads), so a rank that drew cheap candidates takes more of them; every rank gets every
// outcome back (MPI_Allgatherv of the job index and the bit-exact encoding,
// tuners/outcome_codec.h), placed by job index. The search therefore sees
// the same numbers in the same order as a single process and takes the same decisions; the
// few decisions that depend on local state (wall time, a stop signal) go through Agree (rank
// 0's value is broadcast). Rank 0 alone prints progress and writes files (the checkpoint is
// rank 0's; resuming reads it on every rank, so any N can resume any run).
//
// An exception in a job (bad input, out of memory) does not leave the other ranks waiting:
// every rank still takes part in the exchange, and all of them throw (rank 0 its own
// exception, or a std::runtime_error naming the rank and the message).
//
// Thread safety: MPI is called from the thread that calls Evaluate only (MPI_THREAD_FUNNELED).
#pragma once

#include <memory>

#include "tuners/batch_evaluator.h"

namespace ninatune::tuners::mpi {

// True when an MPI launcher (mpirun, mpiexec, srun) started this process.
bool LaunchedByMpiLauncher();

// MPI_Init_thread (FUNNELED) in the constructor, MPI_Finalize in the destructor.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank of the job with `code` (after an error on this rank).
  [[noreturn]] void Abort(int code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

// `threads` <= 0: OpenMP's default per rank. Needs a live Session.
std::unique_ptr<BatchEvaluator> MakeMpiEvaluator(int threads);

}  // namespace ninatune::tuners::mpi
