#include "runner/thread_tuner.hpp"

namespace dssi::runner {

int ThreadTuner::after_step(double now) {
  ++steps_at_[current()];
  if (fixed_ || most_ <= 1) return most_;  // nothing to choose
  if (window_start_ < 0) {  // the first step times nothing (the list was just built)
    window_start_ = now;
    return current();
  }
  ++window_steps_;
  const double elapsed = now - window_start_;
  // A window is at least 3 steps, so that one slow step (a rebuild) does not decide; in the
  // first probe one step will do: beside a busy process a 2-thread step can take a scheduler
  // slice (several ms, docs/performance.md), and three of them were most of what a sub-second
  // run lost there.
  const std::uint64_t min_steps = probed_ ? 3 : 1;
  if (elapsed < (probed_ ? window_s_ : first_window_s_) || window_steps_ < min_steps) return current();
  const double rate = static_cast<double>(window_steps_) / elapsed;
  window_steps_ = 0;
  window_start_ = now;
  switch (phase_) {
    case Phase::most:
      rate_most_ = rate;
      phase_ = Phase::one;
      break;
    case Phase::one:
      rate_one_ = rate;
      chosen_ = rate_one_ > rate_most_ ? 1 : most_;
      rate_chosen_ = chosen_ == 1 ? rate_one_ : rate_most_;
      phase_ = Phase::hold;
      held_ = 0;
      probed_ = true;
      break;
    case Phase::hold:
      // measure again after a while, or now if the machine got busier since the probe (a
      // machine that got freer shows at the next probe: a 1-thread run cannot see it)
      if (++held_ >= hold_ || rate < 0.7 * rate_chosen_) phase_ = Phase::most;
      break;
  }
  return current();
}

}  // namespace dssi::runner
