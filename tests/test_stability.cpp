// Critical time step: the estimate against the hexagonal-packing analytic value, a real run
// either side of it, and the refusal of a dt above it.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "scene_builder.hpp"

using namespace dssi;

namespace {

// The shared bonded patch, with dt in units of sqrt(m / k_n).
Scene hex_patch(double dt_factor, double kt_ratio, int n_side, bool allow) {
  Scene s = test::bonded_hex_patch(n_side, kt_ratio, 5, true);
  s.dt = dt_factor * std::sqrt(test::disk_mass(0.01, 2500) / 1e6);
  s.allow_unstable_dt = allow;
  return s;
}

}  // namespace

TEST_CASE("critical dt: exact for a hexagonal packing with k_t = 0 - conservative with k_t > 0") {
  // verification note 3: dt_c / sqrt(m / k_n) = 0.8165 (k_t = 0), 0.7845 (0.25), 0.5774 (0.5),
  // 0.4082 (k_t = k_n) for a dense hexagonal packing
  const double m = test::disk_mass(0.01, 2500);
  const std::pair<double, double> cases[] = {{0.0, 0.8165}, {0.25, 0.7845}, {0.5, 0.5774}, {1.0, 0.4082}};
  for (const auto& c : cases) {
    const double kt = c.first, exact = c.second;
    CAPTURE(kt);
    World w(hex_patch(0.1, kt, 4, false));
    const double est = w.critical_step().dt / std::sqrt(m / 1e6);
    if (kt == 0.0)
      CHECK(est == doctest::Approx(exact).epsilon(1e-4));
    else
      CHECK(est <= exact);
    // The uniform-spin mode (24 k_t / m) is an exact eigenmode and k_t only stiffens the
    // translational one (>= 6 k_n / m), so omega_max^2 >= max of the two, while the estimate
    // sums them: it is at most sqrt(2) too small.
    CHECK(est >= exact / std::sqrt(2.0));
  }
}

TEST_CASE("a hexagonal patch is stable just below the critical dt and blows up just above it") {
  // k_t = 0: the estimate is the lattice's own limit, omega_max^2 = 6 k_n / m.
  const double dt_c = 2.0 / std::sqrt(6.0);
  for (double f : {0.95, 1.05}) {
    CAPTURE(f);
    World w(hex_patch(f * dt_c, 0.0, 24, true));
    const double e0 = kinetic_energy(w.particles());
    double e_max = e0;
    for (int n = 0; n < 4000 && std::isfinite(e_max); ++n) {
      w.step();
      e_max = std::max(e_max, kinetic_energy(w.particles()));
    }
    if (f < 1)
      CHECK(e_max < 10 * e0);  // bounded: energy only moves between kinetic and elastic
    else
      CHECK(!(e_max < 1e6 * e0));  // grows without bound (or overflows)
  }
}

TEST_CASE("a dt above the critical one is refused with a message naming the limit") {
  const double dt_c = 2.0 / std::sqrt(6.0);
  CHECK_NOTHROW(World(hex_patch(0.99 * dt_c, 0.0, 4, false)));
  try {
    World w(hex_patch(1.01 * dt_c, 0.0, 4, false));
    FAIL("dt above critical was accepted");
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("critical time step") != std::string::npos);
    CHECK(msg.find("allow_unstable_dt") != std::string::npos);
  }
  CHECK_NOTHROW(World(hex_patch(1.01 * dt_c, 0.0, 4, true)));
}

TEST_CASE("fully prescribed particles do not limit the critical dt - partly prescribed ones do") {
  // a light, stiff disk next to a heavy soft one: it sets dt_c unless its motion is fully driven
  test::MaterialSpec soft, stiff;
  soft.k_n = 1e5;
  stiff.k_n = 1e8;
  stiff.density = 10;
  Scene s = test::empty_scene(1e-6, {test::material(soft), test::material(stiff)});
  s.groups = {"soil", "piston"};
  s.particles.add(test::disk(s, 0, 0, 0.01, 0));
  auto piston = test::disk(s, 0.05, 0, 0.01, 1);
  piston.group = 1;
  s.particles.add(piston);
  const double free_dt = World(s).critical_step().dt;
  GroupMotion drive;
  drive.group = 1;
  drive.x = drive.y = drive.rotation = MotionKind::velocity;
  s.motions = {drive};
  const double driven_dt = World(s).critical_step().dt;
  s.motions[0].rotation = MotionKind::free;  // its spin is still integrated
  const double partly_dt = World(s).critical_step().dt;
  CHECK(driven_dt > 100 * free_dt);
  CHECK(partly_dt == free_dt);
}

TEST_CASE("pass-through depth: a grain between two touching boundary disks reaches their line at an overlap of its own radius") {
  // Two fixed disks of radius r touching at x = 0, a free grain of radius R above the gap at
  // height h: its overlap with each is R + r - sqrt(r^2 + h^2), so its centre reaches the line
  // of their centres (h = 0), where it escapes, at an overlap of exactly R whatever r is.
  test::MaterialSpec m;
  m.k_n = 1e6;
  for (const auto& [r, big_r] : {std::pair{0.00125, 0.0036}, std::pair{0.005, 0.001}}) {
    CAPTURE(r);
    CAPTURE(big_r);
    for (double h : {0.0, 0.3 * r, 0.5 * big_r}) {
      CAPTURE(h);
      Scene s = test::empty_scene(1e-6, {test::material(m)});
      s.particles.add(test::disk(s, -r, 0, r, 0, true));
      s.particles.add(test::disk(s, r, 0, r, 0, true));
      s.particles.add(test::disk(s, 0, h, big_r));
      World w(s);
      const Overlap o = deepest_overlap(w.particles(), w.contacts());
      const double depth = big_r + r - std::hypot(r, h);
      CHECK(pass_through_depth(w.particles(), o.i, o.j) == big_r);
      CHECK(o.depth == doctest::Approx(depth).epsilon(1e-12));
      CHECK(o.ratio == doctest::Approx(depth / big_r).epsilon(1e-12));
    }
  }
  // between two free disks either may pass: the smaller radius counts
  Scene s = test::empty_scene(1e-6, {test::material(m)});
  s.particles.add(test::disk(s, 0, 0, 0.004));
  s.particles.add(test::disk(s, 0.005, 0, 0.002));
  World w(s);
  const Overlap o = deepest_overlap(w.particles(), w.contacts());
  CHECK(o.depth == doctest::Approx(0.001));
  CHECK(o.ratio == doctest::Approx(0.5));
}
