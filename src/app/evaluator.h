// The processes of one ninatune command and the batch evaluator its tuning and verification
// run on (tuners/batch_evaluator.h).
//
// Started by an MPI launcher (`mpirun -np N ninatune tune ...`, `srun ninatune verify ...`)
// and built with MPI (NINATUNE_MPI), the N processes form one job: `tune` and `verify` run on
// every rank, with the simulations of each batch split over the ranks
// (tuners/mpi_evaluator.h) and identical results; rank 0 alone prints and writes. Every other
// command runs on rank 0 only (the other ranks exit 0 at once). Started any other way, or
// built without MPI, there is one process and the OpenMP evaluator.
#pragma once

#include <memory>
#include <string>

#include "tuners/batch_evaluator.h"

namespace ninatune::app {

class ProcessGroup {
 public:
  // Joins the MPI job when an MPI launcher started this process (and MPI is built in).
  ProcessGroup(int* argc, char*** argv);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const;
  int size() const;
  // Called once the command is known: whether it runs on this process. Non-output ranks of
  // a distributed command get their stdout sent to /dev/null.
  bool RunsHere(const std::string& command);
  // After an error on this process: ends every process of the job with `code` (they may be
  // waiting for this one). Returns normally when there is only one process.
  void AbortOthers(int code) const;
};

// True on the process that prints results and writes files (rank 0; always without MPI).
bool IsOutputProcess();

// `threads` <= 0: OpenMP's default per process. The MPI evaluator inside a distributed
// command, else the OpenMP one.
std::unique_ptr<tuners::BatchEvaluator> MakeEvaluator(int threads);

}  // namespace ninatune::app
