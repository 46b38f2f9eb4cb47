#pragma once
// The engine's thread count, chosen as a run goes. On a shared machine (a laptop, a cluster node
// with other jobs, a matrix beside an editor) one other busy process makes a 2-thread run 2-3
// times slower than a 1-thread run: each step ends at a barrier, and a descheduled thread holds
// its partner there. Neither a dynamic schedule nor a passive wait cures it at every size
// (docs/performance.md, "Contention"). Since results do not depend on the thread count (tested
// bit for bit), the runner can simply measure: it times a window of steps at 1 thread, one at the
// requested count and one more at 1 thread, runs the faster, and measures again every so often,
// or at once when the rate it runs at falls. Where the kernel says no core is free for a second
// thread, it runs 1 without timing more. The choice changes no result, only the speed.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <utility>

namespace dssi::runner {

class ThreadTuner {
 public:
  // `most`: the requested thread count; `fixed`: run at it throughout (benchmarks), only counting
  // the steps. A window lasts `window_s` of stepping time; after a probe of both counts the faster
  // runs for `hold` windows. The first probe's windows last a quarter of that: it runs before
  // anything is known, so on a busy machine its window at `most` threads is the run's one slow
  // stretch, and a sub-second run pays it in full (docs/performance.md, "Contention").
  // `free_cores`, where given, says how many cores no other process wants (runner/free_cores.hpp;
  // empty where it cannot tell): with at most one, the window at `most` is not run at all.
  explicit ThreadTuner(int most, bool fixed = false, double window_s = 0.02, int hold = 100,
                       std::function<std::optional<int>()> free_cores = {})
      : most_(most), fixed_(fixed), window_s_(window_s), first_window_s_(window_s / 4), hold_(hold),
        free_cores_(std::move(free_cores)) {}

  // After each step, with the time spent stepping so far (s): the thread count for the next step
  // (and, before the first, current() is the count to start at). Only the steps' own time may be
  // on this clock. Output between steps (a VTK frame, a series row, a checkpoint) costs the same
  // at either count, but a window it lands in looks slow: one frame in the probe's window at
  // `most` threads had the bundled footing run 28,533 of its 30,000 steps on 1 thread on an idle
  // machine, where 2 threads are 1.5 times faster.
  int after_step(double stepping_s);
  [[nodiscard]] int current() const {
    if (fixed_ || most_ <= 1) return most_;
    return phase_ == Phase::hold ? chosen_ : phase_ == Phase::most ? most_ : 1;
  }
  // steps run at each count
  [[nodiscard]] const std::map<int, std::uint64_t>& steps_at() const { return steps_at_; }
  // probes that ran no window at `most`, the machine being full
  [[nodiscard]] int probes_skipped() const { return probes_skipped_; }

 private:
  // 1 thread is chosen only where it is this much faster. A window's rate scatters by 5-10 %
  // on an idle machine here, and where both counts are about as fast (a loose bed, a few hundred
  // disks) that scatter alone used to pick 1 thread, which then held for 2 s: the whole run of a
  // small scene, at a third less speed once the bed had packed. Running `most` threads where 1
  // would be at most 10 % faster costs at most that; beside a busy process 1 thread is 2-3
  // times faster and still chosen.
  static constexpr double kMargin = 1.1;
  static constexpr double kSlowWindowS = 0.002;
  static constexpr int kSkipHold = 5;  // windows held after a probe found the machine full
  enum class Phase { one_before, most, one_after, hold };
  void choose(int threads, double rate, int windows);  // and hold it so many windows
  void start_probe(double stepping_s);
  void look(double stepping_s);  // asks free_cores
  [[nodiscard]] double window_length() const { return probed_ ? window_s_ : first_window_s_; }

  int most_;
  bool fixed_;
  double window_s_, first_window_s_;
  int hold_;
  std::function<std::optional<int>()> free_cores_;
  int looks_ = 0, full_looks_ = 0;  // in this probe's first 1-thread window: looks, and of them, full
  double next_look_ = 0;
  int probes_skipped_ = 0;
  bool probed_ = false;  // the first probe is over
  // The probe starts at 1 thread, with the untimed first step: beside a busy process that step
  // (the first list build) took 15 ms at 2 threads.
  Phase phase_ = Phase::one_before;
  int chosen_ = 0, held_ = 0, hold_for_ = 0;
  double window_start_ = -1, rate_one_before_ = 0, rate_most_ = 0, rate_chosen_ = 0;
  std::uint64_t window_steps_ = 0;
  std::map<int, std::uint64_t> steps_at_;
};

}  // namespace dssi::runner
