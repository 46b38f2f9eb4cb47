#include "runner/thread_tuner.hpp"

#include "runner/free_cores.hpp"

namespace dssi::runner {

int ThreadTuner::after_step(double stepping_s) {
  ++steps_at_[current()];
  if (fixed_ || most_ <= 1) return most_;  // nothing to choose
  if (window_start_ < 0) {  // the first step times nothing (the list was just built)
    window_start_ = stepping_s;
    start_probe(stepping_s);
    return current();
  }
  ++window_steps_;
  const double elapsed = stepping_s - window_start_;
  if (phase_ == Phase::one_before && free_cores_ && stepping_s >= next_look_) look(stepping_s);
  // A window is at least 3 steps, so that one slow step does not decide (a rebuild cannot: the
  // search phase is off this clock); in the first probe one step will do: beside a busy process
  // a 2-thread step can take a scheduler slice (several ms, docs/performance.md), and three of
  // them were most of what a sub-second run lost there.
  const std::uint64_t min_steps = probed_ ? 3 : 1;
  const bool done = elapsed >= window_length() && window_steps_ >= min_steps;
  // A window at `most` threads that has run at under half the 1-thread rate for 2 ms is over
  // too: beside a busy process each of its steps took a scheduler slice (16 ms for the footing),
  // and a later probe's 3 steps cost a sub-second run 49 ms. 2 ms is far above a sleeping
  // thread's wake-up (tens of us) and below a slice.
  const bool clearly_slower = phase_ == Phase::most && elapsed >= kSlowWindowS &&
                              static_cast<double>(window_steps_) < 0.5 * rate_one_before_ * elapsed;
  if (!done && !clearly_slower) return current();
  const double rate = static_cast<double>(window_steps_) / elapsed;
  window_steps_ = 0;
  window_start_ = stepping_s;
  switch (phase_) {
    case Phase::one_before:
      rate_one_before_ = rate;
      // No core for a second thread at each of 4 looks or more, a quarter window apart: 1
      // thread, untimed at `most`. A single look is not enough: on this idle machine 7 % of
      // instants have a second runnable thread (a kernel worker, a shell), and the first
      // milliseconds of a run more (its parent, writeback of the last run's files).
      // Held for a few windows only: looking again costs no 2-thread time, and a false "full"
      // (a burst of other work) then costs those windows, not a hold. Not fewer: a look reads
      // /proc (0.1 ms beside a busy process), and at 1 window they cost a run 1.5 %.
      if (looks_ >= 4 && full_looks_ == looks_) {
        ++probes_skipped_;
        choose(1, rate, kSkipHold);
      } else {
        phase_ = Phase::most;
      }
      break;
    case Phase::most:
      rate_most_ = rate;
      phase_ = Phase::one_after;
      break;
    case Phase::one_after: {
      // The windows at 1 thread come before and after the one at `most`, equally long, so a
      // rate that changes steadily as the scene does (a bed settling from loose to packed: 4
      // times slower in the bundled footing's first 0.3 s) weighs on both sides alike.
      const double rate_one = 0.5 * (rate_one_before_ + rate);
      if (rate_one > kMargin * rate_most_) choose(1, rate_one, hold_);
      else choose(most_, rate_most_, hold_);
      break;
    }
    case Phase::hold:
      // measure again after a while, or now if the machine got busier since the probe (a
      // machine that got freer shows at the next probe: a 1-thread run cannot see it)
      if (++held_ >= hold_for_) {
        start_probe(stepping_s);
      } else if (rate < 0.7 * rate_chosen_) {
        // Where the kernel says each of `most` threads has a core, the scene slowed, not the
        // machine (a settling bed: 4 times slower in its first 0.3 s), and a probe would only
        // cost its two 1-thread windows. One look will do: a CPU-bound competitor is always
        // runnable.
        const std::optional<int> free = free_cores_ && chosen_ == most_ ? free_cores_() : std::nullopt;
        if (free && *free >= most_) rate_chosen_ = rate;
        else start_probe(stepping_s);
      }
      break;
  }
  return current();
}

void ThreadTuner::choose(int threads, double rate, int windows) {
  chosen_ = threads;
  hold_for_ = windows;
  rate_chosen_ = rate;
  phase_ = Phase::hold;
  held_ = 0;
  probed_ = true;
}

void ThreadTuner::start_probe(double stepping_s) {
  phase_ = Phase::one_before;
  looks_ = full_looks_ = 0;
  if (free_cores_) look(stepping_s);
}

void ThreadTuner::look(double stepping_s) {
  ++looks_;
  if (no_core_for_second_thread(free_cores_())) ++full_looks_;
  next_look_ = stepping_s + window_length() / 4;
}

}  // namespace dssi::runner
