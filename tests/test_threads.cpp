// Same input, bit-identical output for any thread count: a settling bed with every feature on
// (friction, both rolling models, damping, bonds, a prescribed group, contact-list rebuilds).
#include <doctest/doctest.h>

#include <cstring>
#include <random>

#include "scene_builder.hpp"

using namespace dssi;

namespace {

Scene settling_bed(int columns, int rows, bool full_physics = true) {
  test::MaterialSpec soil;
  soil.k_n = 1e6;
  soil.c_n = 40;
  soil.k_t = 2.5e5;
  soil.c_t = 10;
  soil.mu_t = 0.4;
  soil.mu_r = 0.1;
  soil.rolling = test::RollingModel::constant;
  if (!full_physics) soil.mu_t = soil.mu_r = 0;
  test::MaterialSpec block = soil;
  block.bonded = full_physics;
  block.rolling = test::RollingModel::epsd;
  test::MaterialSpec wall = soil;
  Scene s = test::empty_scene(2e-5, {test::material(soil, "soil"), test::material(block, "block"),
                                     test::material(wall, "wall")});
  s.groups = {"soil", "block", "wall"};
  s.gravity = {0, -9.81};
  s.skin = 0.001;
  const double r = 0.005;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  // box of fixed disks
  const double width = 2 * r * columns + 4 * r;
  for (double x = 0; x <= width; x += 2 * r) s.particles.add(test::disk(s, x, 0, r, 2, true));
  for (double y = 2 * r; y <= 2 * r * rows * 1.5; y += 2 * r) {
    s.particles.add(test::disk(s, 0, y, r, 2, true));
    s.particles.add(test::disk(s, width, y, r, 2, true));
  }
  // loose polydisperse soil
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns; ++col) {
      auto d = test::disk(s, 2.1 * r * (col + 1) + 0.3 * r * u(rng), 2.1 * r * (row + 1.5),
                          r * (0.8 + 0.15 * u(rng)));
      d.vx = 0.1 * u(rng);
      d.vy = 0.1 * u(rng);
      s.particles.add(d);
    }
  // a bonded block on top, pushed down at constant speed
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 8; ++col) {
      auto d = test::disk(s, width / 2 + 2 * r * (col - 4), 2.1 * r * (rows + 3) + 2 * r * row, r, 1);
      d.group = 1;
      s.particles.add(d);
    }
  GroupMotion push;
  push.group = 1;
  push.y = MotionKind::velocity;
  push.fy = TimeFunction::constant(-0.05);
  s.motions = {push};
  return s;
}

std::uint64_t state_hash(const Particles& p) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the raw bits
  auto mix = [&](const std::vector<double>& v) {
    for (double d : v) {
      std::uint64_t b;
      std::memcpy(&b, &d, sizeof b);
      h = (h ^ b) * 1099511628211ull;
    }
  };
  for (const auto* v : {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque}) mix(*v);
  return h;
}

std::uint64_t run_with_threads(int threads, int steps) {
  World w(settling_bed(60, 40), threads);
  REQUIRE(w.threads() == threads);
  w.run(static_cast<std::uint64_t>(steps));
  REQUIRE(w.contacts().builds > 2);
  REQUIRE(w.bonds().size() > 0);
  return state_hash(w.particles());
}

}  // namespace

TEST_CASE("identical output for 1 and 2 threads on a settling bed with every feature on") {
  const int steps = 1500;
  const std::uint64_t one = run_with_threads(1, steps);
  const std::uint64_t two = run_with_threads(2, steps);
  const std::uint64_t three = run_with_threads(3, steps);
  CHECK(one == two);
  CHECK(one == three);
}

TEST_CASE("switching between 1 and 2 threads mid-run (the runner's thread tuner) changes no bit") {
  // the tuner may change the count at any step: here every 7 steps, against a run on 1 thread
  const int steps = 1500;
  const std::uint64_t one = run_with_threads(1, steps);
  World w(settling_bed(60, 40), 2);
  for (int s = 0; s < steps; ++s) {
    if (s % 7 == 0) w.set_threads(1 + (s / 7) % 2);
    w.step();
  }
  CHECK(state_hash(w.particles()) == one);
}
