// The timing trial between the lanes and the scalar kernel (engine/lane_trial.hpp): fed made-up
// times, it must pick the kernel whose median step is faster, hold it, and try again.
#include <doctest/doctest.h>

#include <cstdint>

#include "engine/lane_trial.hpp"

using dssi::LaneTrial;

namespace {

// Runs a trial's kWarmup steps, each as slow as a first step can be, then its 2 * kWindow
// timed ones: each step's time from `scalar` or `lanes` (given the step's number after the
// warm-up) by the kernel the trial asked for, per listed pair of `pairs`. Returns the timed
// steps run in lanes.
// `share`: the lists' touching share throughout (kSteady: one that never drifts).
constexpr double kSteady = 0.5;
void warm_up(LaneTrial& t, double share = kSteady) {
  for (int k = 0; k < LaneTrial::kWarmup; ++k) t.timed(1.0, 1000, share);
}
template <class Scalar, class Lanes>
int run_trial(LaneTrial& t, Scalar scalar, Lanes lanes, std::size_t pairs = 1000, double share = kSteady) {
  warm_up(t, share);
  int in_lanes = 0;
  for (int k = 0; k < 2 * LaneTrial::kWindow; ++k) {
    const bool l = t.lanes_next();
    in_lanes += l;
    t.timed(l ? lanes(k) : scalar(k), pairs, share);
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
      t.timed(1.0, 1000, kSteady);  // a slow step while holding decides nothing
    }
    t.timed(1.0, 1000, kSteady);
    // held kHold steps: a new trial, its warm-up on the held kernel, then the scalar kernel first
    CHECK(t.lanes_next() == lanes_faster);
    warm_up(t);
    CHECK_FALSE(t.lanes_next());
  }
}

TEST_CASE("the lane trial warms up untimed on the kernel it holds - so a run's slow first steps do not decide") {
  LaneTrial t;
  for (int k = 0; k < LaneTrial::kWarmup; ++k) {
    REQUIRE_FALSE(t.lanes_next());  // nothing held yet: the scalar kernel
    t.timed(k % 2 == 0 ? 1.0 : 1e-9, 1000, kSteady);  // times that, counted, would make the lanes faster
  }
  CHECK(t.trials() == 0);
  // the lanes 20 % slower from here on: the trial must keep the scalar kernel
  for (int k = 0; k < 2 * LaneTrial::kWindow; ++k) t.timed(t.lanes_next() ? 1.2e-4 : 1e-4, 1000, kSteady);
  CHECK(t.trials() == 1);
  CHECK_FALSE(t.chose_lanes());
  // after a hold of the lanes the next warm-up runs the lanes
  LaneTrial u;
  run_trial(u, [](int) { return 2e-4; }, [](int) { return 1e-4; });
  REQUIRE(u.chose_lanes());
  for (std::uint64_t k = 0; k < LaneTrial::kHold; ++k) u.timed(1e-4, 1000, kSteady);
  for (int k = 0; k < LaneTrial::kWarmup; ++k) {
    REQUIRE(u.lanes_next());
    u.timed(1e-4, 1000, kSteady);
  }
  CHECK_FALSE(u.lanes_next());  // then the timed steps, the scalar kernel's first
}

TEST_CASE("the lane trial takes turns - so a host that slows halfway through does not decide") {
  LaneTrial t;
  warm_up(t);
  int k = 0;
  bool alternated = true;
  for (; k < 2 * LaneTrial::kWindow; ++k) {
    const bool l = t.lanes_next();
    alternated = alternated && l == (k % 2 == 1);
    // the lanes 10 % faster, and every step of the trial's second half twice as slow
    t.timed((l ? 1e-4 : 1.1e-4) * (k < LaneTrial::kWindow ? 1.0 : 2.0), 1000, kSteady);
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
  warm_up(t);
  // a list of 1,000 pairs for 17 steps, then one of 3,000 whose steps take three times as long,
  // the lanes 10 % faster per pair throughout: the scalar kernel had 9 steps on the short list,
  // the lanes 8, so the medians of the raw times would pick the scalar kernel
  for (int k = 0; k < 2 * LaneTrial::kWindow; ++k) {
    const std::size_t pairs = k < 17 ? 1000 : 3000;
    t.timed((t.lanes_next() ? 1e-7 : 1.1e-7) * static_cast<double>(pairs), pairs, kSteady);
  }
  CHECK(t.trials() == 1);
  CHECK(t.chose_lanes());
}

TEST_CASE("a restarted lane trial begins again from its warm-up - then its scalar window") {
  LaneTrial t;
  run_trial(t, [](int) { return 2e-4; }, [](int) { return 1e-4; });
  REQUIRE(t.lanes_next());
  t.restart();
  CHECK(t.lanes_next());  // warming up on the lanes it held
  warm_up(t);
  CHECK_FALSE(t.lanes_next());
  t.restart();  // a restart mid-trial warms up again
  CHECK(t.lanes_next());
  run_trial(t, [](int) { return 1e-4; }, [](int) { return 2e-4; });
  CHECK(t.trials() == 2);
  CHECK_FALSE(t.chose_lanes());
}

TEST_CASE("a held lane choice is tried again once the list's touching share drifts - and not before") {
  LaneTrial t;
  const double d = LaneTrial::kShareDrift;
  run_trial(t, [](int) { return 1e-4; }, [](int) { return 1.2e-4; }, 1000, 0.72);  // decided on 0.72: scalar
  REQUIRE(t.trials() == 1);
  REQUIRE_FALSE(t.chose_lanes());
  // lists within kShareDrift of 0.72 either way keep the choice
  for (double share : {0.72 - 0.9 * d, 0.72 + 0.9 * d, 0.7}) {
    t.timed(1e-4, 1000, share);
    CHECK_FALSE(t.lanes_next());
  }
  // the bed relaxes: the held step on the drifted list ends the hold; a new trial (its warm-up,
  // then timed steps by turns) finds the lanes
  t.timed(1e-4, 1000, 0.72 - 1.1 * d);
  const int in_lanes = run_trial(t, [](int) { return 1.3e-4; }, [](int) { return 1e-4; }, 1000, 0.72 - 1.1 * d);
  CHECK(in_lanes == LaneTrial::kWindow);
  CHECK(t.trials() == 2);
  CHECK(t.chose_lanes());
  // decided on the drifted share: a list near it holds; a trial under way ignores the share
  t.timed(1e-4, 1000, 0.72 - 1.05 * d);
  CHECK(t.lanes_next());
  t.restart();
  warm_up(t, 0.72);
  t.timed(1e-4, 1000, 0.95);  // the trial's first timed step (scalar), on a list far from 0.72
  CHECK(t.lanes_next());      // its second, in lanes: the same trial going on
}
