#include "src/app/evaluator.h"

#include <cstdio>
#include <memory>

#ifdef NINATUNE_HAVE_MPI
#include "tuners/mpi_evaluator.h"
#endif

namespace ninatune::app {
namespace {

struct GroupState {
#ifdef NINATUNE_HAVE_MPI
  std::unique_ptr<tuners::mpi::Session> session;
#endif
  int rank = 0;
  int size = 1;
  bool distributed_command = false;  // the running command runs on every rank
};

GroupState& State() {
  static GroupState state;
  return state;
}

}  // namespace

ProcessGroup::ProcessGroup(int* argc, char*** argv) {
#ifdef NINATUNE_HAVE_MPI
  if (tuners::mpi::LaunchedByMpiLauncher()) {
    State().session = std::make_unique<tuners::mpi::Session>(argc, argv);
    State().rank = State().session->rank();
    State().size = State().session->size();
  }
#else
  (void)argc;
  (void)argv;
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef NINATUNE_HAVE_MPI
  State().session.reset();
#endif
}

int ProcessGroup::rank() const { return State().rank; }
int ProcessGroup::size() const { return State().size; }

bool ProcessGroup::RunsHere(const std::string& command) {
  State().distributed_command = State().size > 1 && (command == "tune" || command == "verify");
  if (State().rank == 0) return true;
  if (!State().distributed_command) return false;
  // Rank 0 prints the results; a failed redirect only means duplicate output.
  (void)std::freopen("/dev/null", "w", stdout);
  return true;
}

void ProcessGroup::AbortOthers(int code) const {
#ifdef NINATUNE_HAVE_MPI
  if (State().session && State().size > 1) {
    std::fflush(stdout);
    std::fflush(stderr);
    State().session->Abort(code);
  }
#else
  (void)code;
#endif
}

bool IsOutputProcess() { return State().rank == 0; }

std::unique_ptr<tuners::BatchEvaluator> MakeEvaluator(int threads) {
#ifdef NINATUNE_HAVE_MPI
  if (State().distributed_command) return tuners::mpi::MakeMpiEvaluator(threads);
#endif
  return tuners::MakeOpenMpEvaluator(threads);
}

}  // namespace ninatune::app
