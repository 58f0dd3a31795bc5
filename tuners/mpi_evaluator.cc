#include "tuners/mpi_evaluator.h"

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "tuners/outcome_codec.h"

namespace ninatune::tuners::mpi {
namespace {

void Check(int code, const char* what) {
  if (code != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(code, text, &length);
    throw std::runtime_error(std::string("MPI: ") + what + " failed: " + std::string(text, length));
  }
}

class MpiEvaluator final : public BatchEvaluator {
 public:
  explicit MpiEvaluator(int threads) : local_(MakeOpenMpEvaluator(threads)) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }

  std::vector<ScenarioOutcome> Evaluate(const TuningProblem& problem,
                                        const std::vector<EvaluationJob>& jobs,
                                        const std::function<void(long)>& on_job_done,
                                        const std::atomic<bool>* cancel) override {
    const long n = static_cast<long>(jobs.size());
    // Every rank computes the same assignment: the estimates come from gathered outcomes.
    const std::vector<std::vector<long>> assigned = AssignLongestFirst(costs_, jobs, size_);
    std::vector<EvaluationJob> mine;
    for (long i : assigned[static_cast<std::size_t>(rank_)]) mine.push_back(jobs[i]);

    // This rank's share: [error flag][error text][outcomes...].
    std::vector<std::uint8_t> bytes;
    std::exception_ptr error;
    std::vector<ScenarioOutcome> local;
    try {
      // Progress from rank 0's share, scaled to the whole batch (an estimate for the line).
      local = local_->Evaluate(
          problem, mine,
          [&](long finished) {
            if (on_job_done) on_job_done(std::min(n, finished * size_));
          },
          cancel);
    } catch (const std::exception& e) {
      error = std::current_exception();
      bytes.push_back(1);
      EncodeText(e.what(), &bytes);
    } catch (...) {
      error = std::current_exception();
      bytes.push_back(1);
      EncodeText("unknown error", &bytes);
    }
    if (!error) {
      bytes.push_back(0);
      for (const ScenarioOutcome& o : local) EncodeOutcome(o, &bytes);
    }

    const int my_size = static_cast<int>(bytes.size());
    std::vector<int> sizes(size_), offsets(size_);
    Check(MPI_Allgather(&my_size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD),
          "MPI_Allgather");
    long total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = static_cast<int>(total);
      total += sizes[r];
    }
    if (total > 2147483647L) throw std::runtime_error("MPI: a batch's outcomes exceed 2 GiB");
    std::vector<std::uint8_t> all(static_cast<std::size_t>(total));
    Check(MPI_Allgatherv(bytes.data(), my_size, MPI_BYTE, all.data(), sizes.data(),
                         offsets.data(), MPI_BYTE, MPI_COMM_WORLD),
          "MPI_Allgatherv");

    std::vector<ScenarioOutcome> outcomes(jobs.size());
    for (int r = 0; r < size_; ++r) {
      std::size_t at = static_cast<std::size_t>(offsets[r]);
      if (all.at(at++) != 0) {
        if (error) std::rethrow_exception(error);  // this rank's own, with its type
        throw std::runtime_error("rank " + std::to_string(r) + ": " + DecodeText(all, &at));
      }
      for (long i : assigned[static_cast<std::size_t>(r)]) outcomes[i] = DecodeOutcome(all, &at);
    }
    costs_.Record(jobs, outcomes);
    return outcomes;
  }

  bool Agree(bool value) override {
    int flag = value ? 1 : 0;
    Check(MPI_Bcast(&flag, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    return flag != 0;
  }

  int threads() const override { return local_->threads(); }
  int processes() const override { return size_; }

 private:
  std::unique_ptr<BatchEvaluator> local_;
  JobCostModel costs_;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace

bool LaunchedByMpiLauncher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

Session::Session(int* argc, char*** argv) {
  int provided = 0;
  Check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI: the library does not provide MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

void Session::Abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return
}

std::unique_ptr<BatchEvaluator> MakeMpiEvaluator(int threads) {
  return std::make_unique<MpiEvaluator>(threads);
}

}  // namespace ninatune::tuners::mpi
