#include "src/app/evaluator.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "src/core/input_error.h"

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
  std::string unsupported_launch;     // the launcher variable that says N > 1, without MPI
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
  // Started by an MPI launcher as one of several processes, but built without MPI: every
  // process would think it is the only one and write the same files.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value != nullptr && std::atoi(value) > 1) State().unsupported_launch = name;
  }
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
  if (!State().unsupported_launch.empty()) {
    throw core::InputError("", 0, State().unsupported_launch,
                           "started as one of several MPI processes, but this ninatune was "
                           "built without MPI (NINATUNE_MPI=OFF): run it as one process, or "
                           "rebuild it with MPI");
  }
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
  // libgomp crashed (SIGSEGV) when asked for 100000 threads; far more than any machine has
  // cores is a typo, not a request.
  constexpr int kMaxThreads = 1024;
  if (threads > kMaxThreads) {
    throw core::InputError("", 0, "--threads",
                           fmt::format("expected at most {} threads (this machine has {} hardware "
                                       "threads), found {}",
                                       kMaxThreads, std::thread::hardware_concurrency(), threads));
  }
#ifdef NINATUNE_HAVE_MPI
  if (State().distributed_command) return tuners::mpi::MakeMpiEvaluator(threads);
#endif
  return tuners::MakeOpenMpEvaluator(threads);
}

}  // namespace ninatune::app
