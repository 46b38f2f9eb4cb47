// Fixed boundary particles and prescribed motion.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "scene_builder.hpp"

using namespace dssi;

TEST_CASE("a fixed particle never moves nor rotates - whatever hits it") {
  test::MaterialSpec spec;
  spec.k_n = 1e6;
  spec.c_n = 50;
  spec.k_t = 2e5;
  spec.mu_t = 0.5;
  spec.mu_r = 0.1;
  spec.rolling = test::RollingModel::constant;
  Scene s = test::empty_scene(1e-5, {test::material(spec)});
  s.gravity = {0, -9.81};
  s.particles.add(test::disk(s, 0, 0, 0.01, 0, true));
  auto d = test::disk(s, 0.004, 0.03, 0.01);
  d.vy = -2;
  d.omega = 30;
  s.particles.add(d);
  World w(std::move(s));
  bool hit = false;
  for (int n = 0; n < 20000; ++n) {
    w.step();
    const auto& p = w.particles();
    hit |= p.fx[0] != 0.0;
    REQUIRE(p.x[0] == 0.0);
    REQUIRE(p.y[0] == 0.0);
    REQUIRE(p.theta[0] == 0.0);
    REQUIRE(p.vx[0] == 0.0);
    REQUIRE(p.omega[0] == 0.0);
  }
  CHECK(hit);  // it did take contact forces
}

TEST_CASE("prescribed velocity and displacement are followed exactly - free components stay free") {
  test::MaterialSpec spec;
  Scene s = test::empty_scene(1e-4, {test::material(spec)});
  s.groups = {"free", "piston", "shaker"};
  auto a = test::disk(s, 0, 0, 0.01);
  a.group = 1;
  auto b = test::disk(s, 1, 0, 0.01);
  b.group = 2;
  s.particles.add(a);
  s.particles.add(b);
  // piston: v_y(t) = 0.01 + 0.005 sin(2 pi 3 t); x free under a constant 2 N pull
  GroupMotion piston;
  piston.group = 1;
  piston.y = MotionKind::velocity;
  piston.fy.terms = {TimeTerm{TimeTerm::Kind::constant, 0.01},
                     TimeTerm{TimeTerm::Kind::sine, 0, 0, 0, 0.005, 3.0, 0.0, -1}};
  GroupLoad pull;
  pull.group = 1;
  pull.fx = TimeFunction::constant(2.0);
  // shaker: u_x(t) = 0.002 sin(2 pi 5 t) about its start
  GroupMotion shaker;
  shaker.group = 2;
  shaker.x = MotionKind::displacement;
  shaker.fx.terms = {TimeTerm{TimeTerm::Kind::sine, 0, 0, 0, 0.002, 5.0, 0.0, -1}};
  s.motions = {piston, shaker};
  s.loads = {pull};
  const auto vfun = piston.fy, ufun = shaker.fx;
  World w(std::move(s));
  const double h = w.dt(), m = w.particles().mass[0];
  double y_sum = 0;
  for (int n = 0; n < 5000; ++n) {
    const double t = w.time();
    w.step();
    const auto& p = w.particles();
    y_sum += vfun(t + 0.5 * h) * h;
    REQUIRE(p.vy[0] == vfun(t + 0.5 * h));   // velocity at t_{n+1/2}, bit for bit
    REQUIRE(p.x[1] == 1.0 + ufun(t + h));    // displacement at t_{n+1}, bit for bit
    REQUIRE(p.y[0] == doctest::Approx(y_sum).epsilon(1e-12));
  }
  // Against the exact integral: the midpoint rule errs by at most T h^2 max|v''| / 24.
  const double T = w.time(), w3 = 2 * std::numbers::pi * 3;
  const double exact = 0.01 * T + 0.005 / w3 * (1 - std::cos(w3 * T));
  CHECK(std::abs(w.particles().y[0] - exact) <= T * h * h * 0.005 * w3 * w3 / 24 + 1e-15);
  // x is free: leapfrog under a constant force from v_{-1/2} = 0 gives x_n = a h^2 n (n + 1) / 2
  const double n = static_cast<double>(w.step_count()), acc = 2.0 / m;
  CHECK(w.particles().x[0] == doctest::Approx(acc * h * h * n * (n + 1) / 2).epsilon(1e-12));
}
