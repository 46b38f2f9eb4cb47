// Flat walls (segments, half-planes) against the analytic results a disk pair already meets:
// restitution, rolling resistance, Coulomb sliding and rolling on an incline, a moving wall's
// kick, the recorded reaction, and bit-identity over thread counts.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "runner/analysis/line_fit.hpp"
#include "scene_builder.hpp"

using namespace dssi;

namespace {

constexpr double kR = 0.01, kG = 9.81;

Wall floor_plane(double tilt = 0.0) {
  Wall w;
  w.name = "floor";
  w.kind = Wall::Kind::half_plane;
  w.nx = -std::sin(tilt);
  w.ny = std::cos(tilt);
  return w;
}

Wall floor_segment(double half_length) {
  Wall w;
  w.name = "floor";
  w.ax = -half_length;
  w.bx = half_length;
  return w;
}

// Clipped spring-dashpot restitution (verification note 1(b), as test_normal_impact.cpp).
double clipped_restitution(double zeta) {
  const double s = std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta * (std::numbers::pi - std::atan2(2 * zeta * s, 1 - 2 * zeta * zeta)) / s);
}

// A disk falling (no gravity, v0 down) onto the wall; returns the rebound velocity / v0.
double bounce(const Wall& wall, double zeta, double omega_dt, double wall_speed = 0.0) {
  const double k = 1e6, m = test::disk_mass(kR, 2500), v0 = 1.0;
  test::MaterialSpec spec;
  spec.k_n = k;
  spec.c_n = test::damping_for(zeta, k, m);  // a wall is infinitely heavy: m_eff = m
  Scene s = test::empty_scene(omega_dt / std::sqrt(k / m), {test::material(spec)});
  auto d = test::disk(s, 0.0, kR + 1e-7, kR);
  d.vy = wall_speed > 0 ? 0.0 : -v0;
  s.particles.add(d);
  Wall w = wall;
  w.vy = wall_speed;
  s.walls.push_back(w);
  World world(std::move(s));
  test::step_through_impact(world, 0, 200000);
  return world.particles().vy[0] / (wall_speed > 0 ? wall_speed : v0);
}

}  // namespace

TEST_CASE("a disk bounces off a wall with the restitution of a disk against a fixed disk") {
  // omega0 dt = 0.02: the leapfrog's restitution is within 2e-3 of the clipped solution
  for (double zeta : {0.0, 0.1, 0.3, 0.7}) {
    CAPTURE(zeta);
    const double e = clipped_restitution(zeta);
    CHECK(std::abs(bounce(floor_plane(), zeta, 0.02) - e) < 2e-3);
    CHECK(std::abs(bounce(floor_segment(1.0), zeta, 0.02) - e) < 2e-3);
  }
}

TEST_CASE("a wall moving at V kicks a resting disk to (1 + e) V") {
  // in the wall's frame the disk arrives at V and leaves at e V; the wall moves on at V
  for (double zeta : {0.0, 0.3}) {
    CAPTURE(zeta);
    Wall w = floor_plane();
    w.ay = 1e-7 - 0.05 * 1e-3;  // 1 ms of the wall's travel below the touching position
    const double got = bounce(w, zeta, 0.02, 0.05);
    CHECK(std::abs(got - (1 + clipped_restitution(zeta))) < 2e-3);  // the bound on e
  }
}

namespace {

struct Incline {
  double tilt = 0, mu_t = 0.5, mu_r = 0, v0 = 0;
  test::RollingModel rolling = test::RollingModel::none;
};

// A disk resting on a half-plane tilted by `tilt` (gravity straight down), at its static overlap.
World incline_scene(const Incline& u) {
  const double m = test::disk_mass(kR, 2500);
  const test::MaterialSpec spec = test::floor_contact(m, u.mu_t, u.mu_r, u.rolling);
  Scene s = test::empty_scene(1e-5, {test::material(spec)});
  s.gravity = {0, -kG};
  const Wall w = floor_plane(u.tilt);
  const double h = kR - m * kG * std::cos(u.tilt) / spec.k_n;  // centre height above the face
  auto d = test::disk(s, h * w.nx, h * w.ny, kR);
  const double ex = std::cos(u.tilt), ey = std::sin(u.tilt);  // up the slope
  d.vx = u.v0 * ex;
  d.vy = u.v0 * ey;
  d.omega = -u.v0 / kR;  // rolling without slip
  s.particles.add(d);
  s.walls.push_back(w);
  return World(std::move(s));
}

// Least-squares acceleration along the slope (up positive) over t in (t0, t1).
double slope_acceleration(World& w, double tilt, double t0, double t1) {
  std::vector<double> ts, vs;
  while (w.time() < t1) {
    w.step();
    if (w.time() > t0) {
      ts.push_back(w.time());
      vs.push_back(w.particles().vx[0] * std::cos(tilt) + w.particles().vy[0] * std::sin(tilt));
    }
  }
  return analysis::least_squares_slope(ts, vs);
}

}  // namespace

TEST_CASE("rolling resistance on a flat wall decelerates a rolling disk at (2/3) mu_r g (R_r = r)") {
  // a = M_r / (m r + I / r), M_r = mu_r r m g, I = m r^2 / 2: exactly (2/3) mu_r g on a wall
  const double mu_r = 0.1, a = 2.0 / 3.0 * mu_r * kG, v0 = 0.5, t_stop = v0 / a;
  for (auto model : {test::RollingModel::constant, test::RollingModel::epsd}) {
    CAPTURE(static_cast<int>(model));
    World w = incline_scene({0.0, 0.5, mu_r, v0, model});
    // after the tangential spring's transient (zeta 0.3, about 1 ms), before the disk stops
    CHECK(-slope_acceleration(w, 0.0, 0.1 * t_stop, 0.8 * t_stop) == doctest::Approx(a).epsilon(1e-4));
  }
}

TEST_CASE("a disk on a tilted wall slides by Coulomb above tan(theta) = 3 mu_t and rolls below it") {
  const double mu_t = 0.1;
  SUBCASE("sliding: a = g (sin - mu_t cos) down the slope, spin-up 2 mu_t g cos / r") {
    const double tilt = std::atan(5 * mu_t);
    World w = incline_scene({tilt, mu_t});
    const double a = -slope_acceleration(w, tilt, 0.01, 0.2);
    CHECK(a == doctest::Approx(kG * (std::sin(tilt) - mu_t * std::cos(tilt))).epsilon(1e-4));
    const double t = w.time(), omega = w.particles().omega[0];
    w.run(10000);
    const double alpha = (w.particles().omega[0] - omega) / (w.time() - t);
    CHECK(alpha == doctest::Approx(2 * mu_t * kG * std::cos(tilt) / kR).epsilon(1e-4));
  }
  SUBCASE("rolling without slip: a = (2/3) g sin") {
    const double tilt = std::atan(2 * mu_t);
    World w = incline_scene({tilt, mu_t});
    const double a = -slope_acceleration(w, tilt, 0.01, 0.2);
    CHECK(a == doctest::Approx(2.0 / 3.0 * kG * std::sin(tilt)).epsilon(1e-4));
  }
}

TEST_CASE("a wall's recorded reaction is the weight it carries - its position follows its velocity") {
  World w = incline_scene({});
  w.run(20000);  // 0.2 s: the bounce of the start (zeta 0.3) has died out
  const double m = test::disk_mass(kR, 2500);
  CHECK(w.walls().fy[0] == doctest::Approx(-m * kG).epsilon(1e-9));
  CHECK(std::abs(w.walls().fx[0]) < 1e-9 * m * kG);

  test::MaterialSpec spec;
  Scene s = test::empty_scene(1e-4, {test::material(spec)});
  s.particles.add(test::disk(s, 5.0, 5.0, kR));
  Wall moving = floor_segment(1.0);
  moving.vx = 0.3;
  moving.vy = -0.2;
  s.walls.push_back(moving);
  World free(std::move(s));
  free.run(1000);
  CHECK(free.walls().ux[0] == doctest::Approx(0.3 * free.time()).epsilon(1e-12));
  CHECK(free.walls().uy[0] == doctest::Approx(-0.2 * free.time()).epsilon(1e-12));
  CHECK(free.walls().fx[0] == 0.0);
}

TEST_CASE("the wall pass is thread-independent: 3000 disks in a box of four segments") {
  // overlapping random disks thrown apart against the walls (the floor 1 km long)
  auto run = [](int threads) {
    test::MaterialSpec spec;
    spec.k_n = 1e6;
    spec.k_t = 5e5;
    spec.mu_t = 0.3;
    spec.mu_r = 0.05;
    spec.rolling = test::RollingModel::epsd;
    spec.c_n = 5;
    spec.c_t = 2;
    Scene s = test::empty_scene(2e-5, {test::material(spec)});
    s.gravity = {0, -kG};
    s.skin = 5e-4;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 3000; ++i)
      s.particles.add(test::disk(s, 0.003 + 0.294 * u(rng), 0.003 + 0.6 * u(rng), 0.0015 + 0.001 * u(rng)));
    auto seg = [](double ax, double ay, double bx, double by) {
      Wall w;
      w.ax = ax, w.ay = ay, w.bx = bx, w.by = by;
      return w;
    };
    s.walls = {seg(-500, 0, 500, 0), seg(0, 0, 0, 1), seg(0.3, 0, 0.3, 1), seg(0, 1, 0.3, 1)};
    World w(std::move(s), threads);
    w.run(400);
    return w;
  };
  World one = run(1), two = run(2);
  CHECK(one.particles().x == two.particles().x);
  CHECK(one.particles().omega == two.particles().omega);
  CHECK(one.walls().fy == two.walls().fy);
  CHECK(one.walls().tangential == two.walls().tangential);
}

TEST_CASE("a servo wall closes at max_speed - then its force error follows the servo's recurrence") {
  // Five disks held still (every motion component prescribed) under a servo segment: the five
  // linear contacts are the only compliance, K = 5 k_n and C = 5 c_n, so once the speed is below
  // its cap e_{n+1} = (1 - alpha) e_n + beta e_{n-1}, beta = alpha C / (K dt + C) (engine/wall.hpp):
  // halving every step without dashpots.
  const double k = 1e6, target = 50, max_speed = 0.01, dt = 1e-5, alpha = 0.5;
  for (double c : {0.0, 20.0}) {
    CAPTURE(c);
    test::MaterialSpec spec;
    spec.k_n = k;
    spec.c_n = c;
    Scene s = test::empty_scene(dt, {test::material(spec)});
    for (int i = 0; i < 5; ++i) s.particles.add(test::disk(s, 0.025 * i, 0, kR));
    GroupMotion held;
    held.x = held.y = held.rotation = MotionKind::velocity;
    s.motions = {held};
    Wall lid = floor_segment(0.2);
    lid.ay = lid.by = kR + 1e-4;  // 0.1 mm above the disks: 1,000 steps at max_speed
    lid.servo = {.on = true, .kind = WallServo::Target::force, .target = TimeFunction::constant(target), .dx = 0, .dy = -1,
                 .max_speed = max_speed, .alpha = alpha};
    s.walls.push_back(lid);
    World w(std::move(s));
    w.run(500);
    CHECK(w.walls().uy[0] == doctest::Approx(-max_speed * w.time()).epsilon(1e-12));
    CHECK(w.walls().fy[0] == 0.0);
    std::vector<double> error;
    for (int n = 0; n < 3000; ++n) {
      w.step();
      if (w.walls().fy[0] > 0) error.push_back(w.walls().fy[0] - target);
    }
    REQUIRE(error.size() > 100);
    const double response = 5 * k * dt + 5 * c;
    CHECK(w.walls().stiffness[0] == doctest::Approx(response).epsilon(1e-9));
    const double beta = alpha * 5 * c / response;
    // the cap holds while |error| > max_speed (K dt + C) / alpha; from then on the recurrence
    std::size_t n0 = 1;
    while (std::abs(error[n0 - 1]) >= max_speed * response / alpha || std::abs(error[n0]) >= max_speed * response / alpha) ++n0;
    for (std::size_t n = n0; n + 1 < n0 + 30; ++n) {
      CAPTURE(n - n0);
      const double expect = (1 - alpha) * error[n] + beta * error[n - 1];
      CHECK(std::abs(error[n + 1] - expect) <= 1e-6 * (std::abs(error[n]) + std::abs(error[n - 1])) + 1e-10 * target);
    }
    CHECK(std::abs(error.back()) < 1e-10 * target);
  }
}
