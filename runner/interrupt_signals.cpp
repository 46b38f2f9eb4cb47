#include "runner/interrupt_signals.hpp"

#include <time.h>

#include <csignal>

namespace dssi::runner {
namespace {

volatile std::sig_atomic_t g_received = 0;
timespec g_first = {};
struct sigaction g_old_int, g_old_term;

// Only async-signal-safe calls here (clock_gettime, signal, raise).
extern "C" void on_interrupt(int sig) {
  timespec now = {};
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (g_received == 0) {
    g_first = now;
    g_received = sig;
    return;
  }
  // One interrupt often arrives twice: Ctrl-C reaches a matrix runner and its jobs alike, and
  // the runner passes it on; Slurm signals every process of a job. Only a signal a second after
  // the first is the user's "now".
  const double since = static_cast<double>(now.tv_sec - g_first.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec - g_first.tv_nsec);
  if (since < 1.0) return;
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // blocked while this handler runs: delivered, and fatal, as it returns
}

}  // namespace

InterruptSignals::InterruptSignals() {
  g_received = 0;
  struct sigaction sa = {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptSignals::~InterruptSignals() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

int InterruptSignals::received() const { return g_received; }

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "signal";
  }
}

}  // namespace dssi::runner
