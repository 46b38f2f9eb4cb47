#pragma once
// The engine's thread count, chosen as a run goes. On a shared machine (a laptop, a cluster node
// with other jobs, a matrix beside an editor) one other busy process makes a 2-thread run 2-3
// times slower than a 1-thread run: each step ends at a barrier, and a descheduled thread holds
// its partner there. Neither a dynamic schedule nor a passive wait cures it at every size
// (docs/performance.md, "Contention"). Since results do not depend on the thread count (tested
// bit for bit), the runner can simply measure: it times a window of steps at the requested count
// and one at 1 thread, runs the faster, and measures again every so often, or at once when the
// rate it runs at falls. The choice changes no result, only the speed.
#include <cstdint>
#include <map>

namespace dssi::runner {

class ThreadTuner {
 public:
  // `most`: the requested thread count; `fixed`: run at it throughout (benchmarks), only counting
  // the steps. A window lasts `window_s` of wall time; after a probe of both counts the faster
  // runs for `hold` windows. The first probe's windows last `first_window_s`: it runs before
  // anything is known, so on a busy machine its window at `most` threads is the run's one slow
  // stretch, and a sub-second run pays it in full (docs/performance.md, "Contention").
  explicit ThreadTuner(int most, bool fixed = false, double window_s = 0.02, int hold = 100,
                       double first_window_s = 0.005)
      : most_(most), fixed_(fixed), window_s_(window_s), first_window_s_(first_window_s), hold_(hold) {}

  // After each step, with the wall clock (s): the thread count for the next step.
  int after_step(double now);
  [[nodiscard]] int current() const { return phase_ == Phase::one ? 1 : phase_ == Phase::hold ? chosen_ : most_; }
  // steps run at each count
  [[nodiscard]] const std::map<int, std::uint64_t>& steps_at() const { return steps_at_; }

 private:
  enum class Phase { most, one, hold };
  int most_;
  bool fixed_;
  double window_s_, first_window_s_;
  int hold_;
  bool probed_ = false;  // the first probe is over
  Phase phase_ = Phase::most;
  int chosen_ = 0, held_ = 0;
  double window_start_ = -1, rate_most_ = 0, rate_one_ = 0, rate_chosen_ = 0;
  std::uint64_t window_steps_ = 0;
  std::map<int, std::uint64_t> steps_at_;
};

}  // namespace dssi::runner
