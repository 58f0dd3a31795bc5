#include "src/app/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

namespace ninatune::app {
namespace {

// Written from the signal handler: lock-free atomics only (async-signal-safe).
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

// The note, copied where the handler can write it without allocating.
char g_note[4096];
std::size_t g_note_length = 0;

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

extern "C" void OnStopSignal(int sig) {
  const int saved_errno = errno;  // write() may change it under the interrupted code
  g_signal.store(sig);
  g_stop.store(true);
  static constexpr char kMessage[] =
      "\nninatune: stopping after the running simulations (Ctrl-C again aborts; the checkpoint "
      "is kept either way)\n";
  ssize_t ignored = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  if (g_note_length > 0) ignored = write(STDERR_FILENO, g_note, g_note_length);
  (void)ignored;
  signal(sig, SIG_DFL);
  errno = saved_errno;
}

}  // namespace

InterruptGuard::InterruptGuard(const std::string& note) {
  g_note_length = std::min(note.size(), sizeof g_note);
  std::memcpy(g_note, note.data(), g_note_length);
  g_stop.store(false);
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = &OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const std::atomic<bool>* InterruptGuard::flag() const { return &g_stop; }

int InterruptGuard::signal_number() const { return g_signal.load(); }

}  // namespace ninatune::app
