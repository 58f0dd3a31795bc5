#include "tuners/mpi_evaluator.h"

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

  std::vector<ScenarioOutcome> Evaluate(const EvaluationSettings& settings,
                                        const std::vector<EvaluationJob>& jobs,
                                        const std::function<void(long)>& on_job_done,
                                        const std::atomic<bool>* cancel) override {
    const long n = static_cast<long>(jobs.size());
    // This rank's share: [error flag][error text] or [0]([job index][outcome])...
    std::vector<std::uint8_t> bytes;
    std::exception_ptr error;
    std::vector<long> indices;
    std::vector<ScenarioOutcome> local;
    try {
      ClaimAndRun(settings, jobs, on_job_done, cancel, &indices, &local);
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
      for (std::size_t k = 0; k < local.size(); ++k) {
        const std::int64_t index = indices[k];
        const auto* raw = reinterpret_cast<const std::uint8_t*>(&index);
        bytes.insert(bytes.end(), raw, raw + sizeof index);
        EncodeOutcome(local[k], &bytes);
      }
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
    std::vector<int> placed(jobs.size(), 0);
    for (int r = 0; r < size_; ++r) {
      std::size_t at = static_cast<std::size_t>(offsets[r]);
      const std::size_t end = at + static_cast<std::size_t>(sizes[r]);
      if (all.at(at++) != 0) {
        if (error) std::rethrow_exception(error);  // this rank's own, with its type
        throw std::runtime_error("rank " + std::to_string(r) + ": " + DecodeText(all, &at));
      }
      while (at < end) {
        std::int64_t index = -1;
        if (end - at < sizeof index) throw std::runtime_error("MPI: truncated outcome index");
        std::memcpy(&index, all.data() + at, sizeof index);
        at += sizeof index;
        if (index < 0 || index >= n || placed[index]++ != 0) {
          throw std::runtime_error("MPI: job index " + std::to_string(index) + " out of place");
        }
        outcomes[index] = DecodeOutcome(all, &at);
      }
    }
    for (long i = 0; i < n; ++i) {
      if (placed[i] != 1) throw std::runtime_error("MPI: job " + std::to_string(i) + " never ran");
    }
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
  // Dynamic scheduling: the ranks take the jobs from a counter on rank 0 (one-sided
  // fetch-and-add, passive target; only this thread calls MPI), as many at a time as this
  // rank has threads, until none is left. Which rank runs a job changes from run to run;
  // its outcome does not (it is placed by job index).
  void ClaimAndRun(const EvaluationSettings& settings, const std::vector<EvaluationJob>& jobs,
                   const std::function<void(long)>& on_job_done, const std::atomic<bool>* cancel,
                   std::vector<long>* indices, std::vector<ScenarioOutcome>* outcomes) {
    const long n = static_cast<long>(jobs.size());
    const long chunk = std::max(1, local_->threads());
    std::int64_t* counter = nullptr;
    MPI_Win window = MPI_WIN_NULL;
    Check(MPI_Win_allocate(rank_ == 0 ? static_cast<MPI_Aint>(sizeof(std::int64_t)) : 0,
                           sizeof(std::int64_t), MPI_INFO_NULL, MPI_COMM_WORLD, &counter, &window),
          "MPI_Win_allocate");
    Check(MPI_Win_lock_all(0, window), "MPI_Win_lock_all");
    if (rank_ == 0) *counter = 0;
    Check(MPI_Win_sync(window), "MPI_Win_sync");
    Check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
    std::exception_ptr error;
    long finished = 0;
    while (!error) {
      std::vector<long> claimed;
      std::vector<EvaluationJob> batch;
      for (long k = 0; k < chunk; ++k) {
        const std::int64_t one = 1;
        std::int64_t next = 0;
        Check(MPI_Fetch_and_op(&one, &next, MPI_INT64_T, 0, 0, MPI_SUM, window), "MPI_Fetch_and_op");
        Check(MPI_Win_flush(0, window), "MPI_Win_flush");
        if (next >= n) break;
        claimed.push_back(static_cast<long>(next));
        batch.push_back(jobs[static_cast<std::size_t>(next)]);
      }
      if (claimed.empty()) break;
      try {
        // Progress from this rank's jobs, scaled to the whole batch (an estimate for the line).
        const std::vector<ScenarioOutcome> done = local_->Evaluate(
            settings, batch,
            [&](long k) {
              if (on_job_done) on_job_done(std::min(n, (finished + k) * size_));
            },
            cancel);
        indices->insert(indices->end(), claimed.begin(), claimed.end());
        outcomes->insert(outcomes->end(), done.begin(), done.end());
        finished += static_cast<long>(claimed.size());
      } catch (...) {
        error = std::current_exception();  // stop claiming; the others finish the batch
      }
    }
    Check(MPI_Win_unlock_all(window), "MPI_Win_unlock_all");
    Check(MPI_Win_free(&window), "MPI_Win_free");
    if (error) std::rethrow_exception(error);
  }

  std::unique_ptr<BatchEvaluator> local_;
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
