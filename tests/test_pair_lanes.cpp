// The SIMD lane kernels (engine/pair_lanes.hpp) against the scalar kernel: the same trajectory,
// bit for bit, for every law the lanes cover and every lane width the CPU runs.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "scene_builder.hpp"
#include "state_hash.hpp"

using namespace dssi;

namespace {

// the particles' state and the pairs' tangential and rolling histories
std::uint64_t state_hash(const World& w) {
  std::uint64_t h = test::state_hash(w.particles());
  test::fnv_mix(h, w.contacts().tangential);
  test::fnv_mix(h, w.contacts().rolling);
  return h;
}

struct LawCase {
  bool friction = false;
  test::RollingModel rolling = test::RollingModel::none;
  bool damping = false, uniform = false;
  [[nodiscard]] std::string name() const {
    std::string n = friction ? "friction" : "frictionless";
    if (rolling == test::RollingModel::constant) n += " + constant rolling";
    if (rolling == test::RollingModel::epsd) n += " + EPSD rolling";
    n += damping ? ", damped" : ", undamped";
    n += uniform ? ", one material" : ", two materials";
    return n;
  }
};

// Polydisperse soil thrown about at 0.5 m/s in a box of fixed disks, every other column spinning:
// impacts, sliding, spin from rest (omega_rel exactly 0 at first touch), list rebuilds, pairs
// across the force pass's blocks.
Scene lane_bed(const LawCase& c) {
  test::MaterialSpec soil;
  soil.k_n = 1e6;
  soil.c_n = c.damping ? 40 : 0;
  soil.k_t = c.friction ? 2.5e5 : 0;
  soil.c_t = c.friction && c.damping ? 10 : 0;
  soil.mu_t = c.friction ? 0.3 : 0;
  const bool rolling = c.rolling != test::RollingModel::none;
  soil.mu_r = rolling ? 0.1 : 0;
  soil.rolling = c.rolling;
  test::MaterialSpec wall = soil;
  if (!c.uniform) {  // other parameters on the wall, so that the pairs' parameters are gathered
    wall.k_n = 3e6;
    if (c.friction) wall.mu_t = 0.5;
    if (rolling) wall.mu_r = 0.05;
  }
  Scene s = test::empty_scene(2e-5, {test::material(soil, "soil"), test::material(wall, "wall")});
  if (c.rolling == test::RollingModel::epsd) {  // a rolling spring without friction too, and its cap reached
    s.materials[0].keys.set("k_roll", 2e5);
    s.materials[1].keys.set("k_roll", c.uniform ? 2e5 : 6e5);
    if (!c.uniform) s.materials[1].keys.set("rolling_damping_ratio", 0.1);
  }
  s.groups = {"soil", "wall"};
  s.gravity = {0, -9.81};
  s.skin = 0.001;
  const double r = 0.005;
  const int columns = 30, rows = 24;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const double width = 2 * r * columns + 4 * r;
  for (double x = 0; x <= width; x += 2 * r) s.particles.add(test::disk(s, x, 0, r, 1, true));
  for (double y = 2 * r; y <= 2 * r * rows * 1.5; y += 2 * r) {
    s.particles.add(test::disk(s, 0, y, r, 1, true));
    s.particles.add(test::disk(s, width, y, r, 1, true));
  }
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns; ++col) {
      auto d = test::disk(s, 2.05 * r * (col + 1) + 0.2 * r * u(rng), 2.05 * r * (row + 1.5), r * (0.8 + 0.15 * u(rng)));
      d.vx = 0.5 * u(rng);
      d.vy = 0.5 * u(rng);
      if (col % 2 == 1) d.omega = 50 * u(rng);  // spin without friction too; the even columns start still
      s.particles.add(d);
    }
  return s;
}

}  // namespace

TEST_CASE("the lane kernels run every covered law to the scalar kernel's bits at every lane width") {
  const PairLanes widths[] = {PairLanes::sse2, PairLanes::avx2, PairLanes::avx512};
  const int steps = 1200;
  int compared = 0;
  const test::RollingModel rolling[] = {test::RollingModel::none, test::RollingModel::constant, test::RollingModel::epsd};
  for (int bits = 0; bits < 24; ++bits) {
    const LawCase c{(bits & 1) != 0, rolling[bits / 8], (bits & 2) != 0, (bits & 4) != 0};
    CAPTURE(c.name());
    const Scene s = lane_bed(c);
    REQUIRE(s.particles.size() >= kMinParallelItems);  // the parallel loop, several blocks
    World scalar(s, 2);
    scalar.use_pair_lanes(PairLanes::scalar);
    REQUIRE(scalar.pair_lanes() == PairLanes::scalar);
    scalar.run(steps);
    REQUIRE(scalar.contacts().builds > 1);
    const std::uint64_t expected = state_hash(scalar);
    for (PairLanes lanes : widths) {
      if (!cpu_has_pair_lanes(lanes)) continue;
      const std::string width = pair_lanes_name(lanes);
      CAPTURE(width);
      World w(s, 2);
      w.use_pair_lanes(lanes);
      REQUIRE(w.pair_lanes() == lanes);  // the lanes cover this law
      w.run(steps);
      CHECK(state_hash(w) == expected);
      ++compared;
    }
  }
  CHECK(compared >= 24);  // at least the SSE2 lanes, which every x86-64 CPU has
}

TEST_CASE("a world starts scalar - and laws the lanes do not cover stay scalar when lanes are asked for") {
  Scene s = lane_bed({true, test::RollingModel::epsd, true, false});
  CHECK(World(s, 1).pair_lanes() == PairLanes::scalar);
  {
    World w(s, 1);
    w.use_pair_lanes(PairLanes::sse2);
    CHECK(w.pair_lanes() == PairLanes::sse2);
  }
  // the Hertz normal is not in the lanes
  s.materials[0] = test::hertz_material(1e8, 0.3, 0.5, 0.3, 2500, "soil");
  s.materials[1] = test::hertz_material(1e8, 0.3, 0.5, 0.3, 2500, "wall");
  World hertz(s, 1);
  hertz.use_pair_lanes(PairLanes::sse2);
  CHECK(hertz.pair_lanes() == PairLanes::scalar);
  const bool periodic_covered = select_lane_kernel(contact::Features{}, true, PairLanes::sse2) != nullptr;
  CHECK_FALSE(periodic_covered);  // nor periodic cells
}

namespace {

// A hexagonal patch squeezed to 0.95 of its touching spacing, free to burst: at first nearly
// every listed pair touches (the lanes pay), a few rebuilds later almost none does (they do not).
Scene bursting_patch(bool friction = true) {
  test::MaterialSpec soil;
  soil.k_n = 1e6;
  soil.c_n = 20;
  soil.k_t = 2.5e5;
  soil.c_t = 5;
  soil.mu_t = friction ? 0.3 : 0;
  Scene s = test::empty_scene(2e-5, {test::material(soil, "soil")});
  s.groups = {"soil"};
  s.skin = 0.001;
  const double r = 0.005, a = 1.9 * r;
  for (int row = 0; row < 24; ++row)
    for (int col = 0; col < 30; ++col)
      s.particles.add(test::disk(s, a * (col + 0.5 * (row % 2)), a * 0.8660254037844386 * row, r));
  return s;
}

}  // namespace

TEST_CASE("the share of touching pairs the lanes are chosen by counts the pairs that touch") {
  // against a count over every pair of disks (the list holds every touching pair: none is fixed)
  World w(bursting_patch(), 1);
  for (int round = 0; round < 4; ++round) {
    const Particles& p = w.particles();
    std::size_t touching = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], reach = p.radius[i] + p.radius[j];
        touching += dx * dx + dy * dy < reach * reach;
      }
    CAPTURE(round);
    REQUIRE(w.contacts().size() > 0);
    // a ratio of two counts: exact up to the division's rounding
    CHECK(touching_share(p, w.contacts()) ==
          doctest::Approx(static_cast<double>(touching) / static_cast<double>(w.contacts().size())).epsilon(1e-15));
    CHECK(touching_share(p, w.contacts(), 2) == touching_share(p, w.contacts(), 1));  // a count on either
    w.run(40);
  }
}

TEST_CASE("lanes where they pay: on for dense lists only - and the scalar kernel's bits on 1 and 2 threads") {
  const Scene s = bursting_patch();
  REQUIRE(s.particles.size() >= kMinParallelItems);  // the parallel loop, several blocks
  CHECK(lanes_may_pay(kLaneTouchingShare));
  CHECK_FALSE(lanes_may_pay(0.24));

  const int steps = 1000;
  World scalar(s, 1);
  scalar.run(steps);
  REQUIRE(scalar.contacts().builds > 3);
  CHECK(scalar.lane_steps() == 0);
  const std::uint64_t expected = state_hash(scalar);
  const PairLanes widest = widest_pair_lanes();
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    World w(s, threads);
    w.use_pair_lanes_where_they_pay(widest);
    REQUIRE(w.pair_lanes() == widest);
    w.run(steps);
    CHECK(w.lane_steps() > 0);      // the packed patch, in lanes (at least for its trial)
    CHECK(w.lane_steps() < steps);  // the burst one, not
    CHECK(state_hash(w) == expected);
  }
  // without friction the same: any law the lanes cover
  World without_friction(bursting_patch(false), 1);
  without_friction.use_pair_lanes_where_they_pay(widest);
  CHECK(without_friction.pair_lanes() == widest);
  without_friction.run(LaneTrial::kWarmup + 2 * LaneTrial::kWindow);
  CHECK(without_friction.lane_steps() == static_cast<std::uint64_t>(LaneTrial::kWindow));
}

TEST_CASE("where the lanes may pay the world times them against the scalar kernel - at each thread count on its own") {
  World w(bursting_patch(), 1);
  w.use_pair_lanes_where_they_pay(widest_pair_lanes());
  REQUIRE(w.pair_lanes() != PairLanes::scalar);
  CHECK(w.lane_trial().trials() == 0);
  w.run(LaneTrial::kWarmup + 2 * LaneTrial::kWindow);  // the packed patch: a warm-up, a window on each kernel
  CHECK(w.lane_trial().trials() == 1);
  CHECK(w.lane_steps() >= static_cast<std::uint64_t>(LaneTrial::kWindow));
  w.run(2 * LaneTrial::kWindow);  // held
  CHECK(w.lane_trial().trials() == 1);
  const bool chose_on_one = w.lane_trial().chose_lanes();
  w.set_threads(2);
  CHECK(w.lane_trial().trials() == 0);  // two threads: a trial of their own
  w.run(LaneTrial::kWarmup + 2 * LaneTrial::kWindow);
  CHECK(w.lane_trial().trials() == 1);
  w.set_threads(1);  // back to one: its choice still held, no new trial
  const std::uint64_t before = w.lane_steps();
  w.run(LaneTrial::kWindow);
  CHECK(w.lane_trial().trials() == 1);
  CHECK(w.lane_steps() - before == (chose_on_one ? static_cast<std::uint64_t>(LaneTrial::kWindow) : 0u));
}
