#pragma once
// Whether the SIMD lanes or the scalar contact kernel is faster here, found by timing both.
//
// Where the lanes pay depends on the caches, not only on the bed: they load a window of pairs
// at once, which hides misses, but they compute every listed pair, touching or not. On one
// thread of a Zen 4 core they ran the 10^4-disk full-physics bed 1.8x faster than the scalar
// kernel (its arrays overflow the core's L2) and a 1,474-disk study bed at 0.85x (it fits)
// (docs/performance.md, "The lanes take EPSD rolling"). No size rule carries from one CPU or
// thread count to another, so the world measures: both kernels give the same bits, so which
// one runs moves only the speed.
//
// A trial first runs kWarmup steps untimed on the kernel held so far (the scalar kernel at
// first): on two threads the first 30-odd steps of a run ran 2-3x slower than the next on both
// kernels, a trend steep enough for the medians to pick the lanes where they lose by 10 %
// (docs/performance.md, "A warm-up before the trial"). Then it times kWindow steps with each
// kernel, taking turns step by step (scalar first), so
// that a change in the host's load between two halves cannot decide, and compares the medians
// of the kernel's time per listed pair (the median, so that a few steps the OS interrupted do
// not decide); the faster then runs for kHold steps, and a new trial starts. Only the steps
// where the lanes may run count. World keeps one trial per thread count.
//
// A new trial starts early too where a list's touching share has moved by more than
// kShareDrift from the share the last trial decided on: the scalar kernel's cost follows the
// touching pairs and its branch on them (mispredicted most near a share of a half), the lanes'
// the listed pairs. The 10^4 frictionless bed relaxes from 0.72 to 0.44 over its first 2,500
// steps: at 0.72 the two kernels tied, at 0.45 the lanes ran it 1.44x faster, and a trial
// decided at the start held whichever won the tie through the run (docs/performance.md, "A
// warm-up before the trial"). A share that swung by more than kShareDrift at every build would
// start a trial at every build: at most kWindow steps on the slower kernel a build.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace dssi {

class LaneTrial {
 public:
  static constexpr int kWarmup = 32;
  static constexpr int kWindow = 16;
  static constexpr std::uint64_t kHold = 4000;
  static constexpr double kShareDrift = 0.1;

  // Whether the next step runs in lanes.
  [[nodiscard]] bool lanes_next() const { return trying_ && done_ >= 0 ? done_ % 2 == 1 : chosen_lanes_; }
  // After a step run as lanes_next() said: the contact kernel's time (s), the pairs listed and
  // the share of them touching (touching_share, at the list's build).
  void timed(double seconds, std::size_t pairs, double share) {
    const double per_pair = pairs > 0 ? seconds / static_cast<double>(pairs) : seconds;
    if (!trying_) {
      if (++held_ >= kHold || std::abs(share - decided_share_) > kShareDrift) restart();
      return;
    }
    if (done_ < 0) {  // warming up
      ++done_;
      return;
    }
    (done_ % 2 == 1 ? lanes_ : scalar_)[static_cast<std::size_t>(done_ / 2)] = per_pair;
    if (++done_ < 2 * kWindow) return;
    chosen_lanes_ = median(lanes_) < median(scalar_);
    trying_ = false, done_ = 0, held_ = 0;
    decided_share_ = share;
    ++trials_;
  }
  // A new trial from the next step, its warm-up first.
  void restart() { trying_ = true, done_ = -kWarmup, held_ = 0; }
  // Trials finished, and whether the last chose the lanes.
  [[nodiscard]] std::uint64_t trials() const { return trials_; }
  [[nodiscard]] bool chose_lanes() const { return chosen_lanes_; }

 private:
  static double median(std::array<double, kWindow> v) {
    std::nth_element(v.begin(), v.begin() + kWindow / 2, v.end());
    return v[kWindow / 2];
  }
  bool trying_ = true;
  int done_ = -kWarmup;  // steps of this trial: the warm-up's negative, then the scalar kernel's even, the lanes' odd
  std::uint64_t held_ = 0, trials_ = 0;
  bool chosen_lanes_ = false;
  double decided_share_ = 0;  // the touching share the last trial decided on
  std::array<double, kWindow> scalar_{}, lanes_{};
};

}  // namespace dssi
