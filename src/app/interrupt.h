// Clean stops on SIGINT (Ctrl-C) and SIGTERM (what `kill`, Slurm and mpirun send first) for
// long commands. While an InterruptGuard lives, the first such signal sets `flag()` and
// prints one line; the command finishes what is running, keeps its checkpoint and says how to
// resume. A second Ctrl-C ends the process at once (the default action is restored), which
// loses nothing either: every checkpoint line is flushed as soon as it is known.
#pragma once

#include <atomic>
#include <string>

namespace ninatune::app {

class InterruptGuard {
 public:
  // `note` (may be empty) is printed too when the signal arrives, e.g. how to resume; the
  // process may not get the chance later (mpirun follows SIGTERM with SIGKILL).
  explicit InterruptGuard(const std::string& note = "");
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  const std::atomic<bool>* flag() const;
  // The signal that set the flag (0: none).
  int signal_number() const;
};

}  // namespace ninatune::app
