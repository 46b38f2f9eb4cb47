#pragma once
// SIGINT and SIGTERM during a run (Ctrl-C; Slurm at a time limit or scancel): the first asks the
// run to stop at the end of the step it is in, so that it can write what it has. Another one a
// second or more later kills at once; one within the second is the same interrupt delivered
// twice (to a matrix runner's whole process group, then passed on by the runner).
namespace dssi::runner {

class InterruptSignals {
 public:
  InterruptSignals();   // installs the handlers
  ~InterruptSignals();  // puts back the ones before
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;

  [[nodiscard]] int received() const;  // 0 until a signal came, then its number
};

// "SIGINT", "SIGTERM", else "signal N".
const char* signal_name(int sig);

}  // namespace dssi::runner
