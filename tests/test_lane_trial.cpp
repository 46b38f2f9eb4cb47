// The timing trial between the lanes and the scalar kernel (engine/lane_trial.hpp): fed made-up
// times, it must pick the kernel whose median step is faster, hold it, and try again.
#include <doctest/doctest.h>

#include <cstdint>

#include "engine/lane_trial.hpp"

using dssi::LaneTrial;

namespace {

// Runs one trial's 2 * kWindow steps: each step's time from `scalar` or `lanes` (given the
// step's number in the trial) by the kernel the trial asked for, per listed pair of `pairs`.
// Returns the steps run in lanes.
template <class Scalar, class Lanes>
int run_trial(LaneTrial& t, Scalar scalar, Lanes lanes, std::size_t pairs = 1000) {
  int in_lanes = 0;
  for (int k = 0; k < 2 * LaneTrial::kWindow; ++k) {
    const bool l = t.lanes_next();
    in_lanes += l;
    t.timed(l ? lanes(k) : scalar(k), pairs);
  }
  return in_lanes;
}

}  // namespace

TEST_CASE("the lane trial times both kernels by turns - and holds the faster") {
  for (const bool lanes_faster : {true, false}) {
    CAPTURE(lanes_faster);
    LaneTrial t;
    CHECK_FALSE(t.lanes_next());  // the scalar kernel first
    const double fast = 1e-4, slow = 1.2e-4;
    const int in_lanes = run_trial(t, [&](int) { return lanes_faster ? slow : fast; },
                                   [&](int) { return lanes_faster ? fast : slow; });
    CHECK(in_lanes == LaneTrial::kWindow);
    CHECK(t.trials() == 1);
    CHECK(t.chose_lanes() == lanes_faster);
    for (std::uint64_t k = 0; k + 1 < LaneTrial::kHold; ++k) {
      REQUIRE(t.lanes_next() == lanes_faster);
      t.timed(1.0, 1000);  // a slow step while holding decides nothing
    }
    t.timed(1.0, 1000);
    CHECK_FALSE(t.lanes_next());  // held kHold steps: a new trial, from the scalar kernel
  }
}

TEST_CASE("the lane trial takes turns - so a host that slows halfway through does not decide") {
  LaneTrial t;
  int k = 0;
  bool alternated = true;
  for (; k < 2 * LaneTrial::kWindow; ++k) {
    const bool l = t.lanes_next();
    alternated = alternated && l == (k % 2 == 1);
    // the lanes 10 % faster, and every step of the trial's second half twice as slow
    t.timed((l ? 1e-4 : 1.1e-4) * (k < LaneTrial::kWindow ? 1.0 : 2.0), 1000);
  }
  CHECK(alternated);
  CHECK(t.trials() == 1);
  CHECK(t.chose_lanes());
}

TEST_CASE("the lane trial goes by the median step - so a few interrupted steps do not decide") {
  LaneTrial t;
  // the lanes 10 % faster, but 7 of their 16 steps (fewer than half) hit by a 10 ms interruption
  run_trial(t, [](int) { return 1.1e-4; }, [](int k) { return k < 14 ? 1e-2 : 1e-4; });
  CHECK(t.chose_lanes());
}

TEST_CASE("the lane trial compares time per listed pair - so a list rebuilt mid-trial does not decide") {
  LaneTrial t;
  // a list of 1,000 pairs for 17 steps, then one of 3,000 whose steps take three times as long,
  // the lanes 10 % faster per pair throughout: the scalar kernel had 9 steps on the short list,
  // the lanes 8, so the medians of the raw times would pick the scalar kernel
  for (int k = 0; k < 2 * LaneTrial::kWindow; ++k) {
    const std::size_t pairs = k < 17 ? 1000 : 3000;
    t.timed((t.lanes_next() ? 1e-7 : 1.1e-7) * static_cast<double>(pairs), pairs);
  }
  CHECK(t.trials() == 1);
  CHECK(t.chose_lanes());
}

TEST_CASE("a restarted lane trial begins again from its scalar window") {
  LaneTrial t;
  run_trial(t, [](int) { return 2e-4; }, [](int) { return 1e-4; });
  REQUIRE(t.lanes_next());
  t.restart();
  CHECK_FALSE(t.lanes_next());
  run_trial(t, [](int) { return 1e-4; }, [](int) { return 2e-4; });
  CHECK(t.trials() == 2);
  CHECK_FALSE(t.chose_lanes());
}
