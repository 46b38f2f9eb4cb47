#include "runner/thread_tuner.hpp"

namespace dssi::runner {

int ThreadTuner::after_step(double stepping_s) {
  ++steps_at_[current()];
  if (fixed_ || most_ <= 1) return most_;  // nothing to choose
  if (window_start_ < 0) {  // the first step times nothing (the list was just built)
    window_start_ = stepping_s;
    return current();
  }
  ++window_steps_;
  const double elapsed = stepping_s - window_start_;
  // A window is at least 3 steps, so that one slow step (a rebuild) does not decide; in the
  // first probe one step will do: beside a busy process a 2-thread step can take a scheduler
  // slice (several ms, docs/performance.md), and three of them were most of what a sub-second
  // run lost there.
  const std::uint64_t min_steps = probed_ ? 3 : 1;
  const bool full = elapsed >= (probed_ ? window_s_ : first_window_s_) && window_steps_ >= min_steps;
  // A window at `most` threads that has run at under half the 1-thread rate for 2 ms is over
  // too: beside a busy process each of its steps took a scheduler slice (16 ms for the footing),
  // and a later probe's 3 steps cost a sub-second run 49 ms. 2 ms is far above a sleeping
  // thread's wake-up (tens of us) and below a slice.
  const bool clearly_slower = phase_ == Phase::most && elapsed >= kSlowWindowS &&
                              static_cast<double>(window_steps_) < 0.5 * rate_one_before_ * elapsed;
  if (!full && !clearly_slower) return current();
  const double rate = static_cast<double>(window_steps_) / elapsed;
  window_steps_ = 0;
  window_start_ = stepping_s;
  switch (phase_) {
    case Phase::one_before:
      rate_one_before_ = rate;
      phase_ = Phase::most;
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
      chosen_ = rate_one > kMargin * rate_most_ ? 1 : most_;
      rate_chosen_ = chosen_ == 1 ? rate_one : rate_most_;
      phase_ = Phase::hold;
      held_ = 0;
      probed_ = true;
      break;
    }
    case Phase::hold:
      // measure again after a while, or now if the machine got busier since the probe (a
      // machine that got freer shows at the next probe: a 1-thread run cannot see it)
      if (++held_ >= hold_ || rate < 0.7 * rate_chosen_) phase_ = Phase::one_before;
      break;
  }
  return current();
}

}  // namespace dssi::runner
