// Head-on impact against the linear spring-dashpot solution with the dashpot force clipped at
// zero (verification note 1(b): the engine's compression-only convention).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "scene_builder.hpp"

using namespace dssi;

namespace {

struct ImpactResult {
  double restitution, duration;
};

// Clipped spring-dashpot: contact ends when F = k d + c d' = 0.
ImpactResult clipped_solution(double zeta, double omega0) {
  const double wd = omega0 * std::sqrt(1 - zeta * zeta);
  const double s = std::sqrt(1 - zeta * zeta);
  const double tF = (std::numbers::pi - std::atan2(2 * zeta * s, 1 - 2 * zeta * zeta)) / wd;
  return {std::exp(-zeta * omega0 * tF), tF};
}

// Two disks (or a disk and a fixed disk) approaching along x at relative speed v0.
ImpactResult simulate(double zeta, bool against_fixed, double omega_dt) {
  const double r = 0.01, v0 = 1.0, k = 1e6;
  const double m = test::disk_mass(r, 2500);
  const double m_eff = against_fixed ? m : m / 2;
  const double omega0 = std::sqrt(k / m_eff);
  test::MaterialSpec spec;
  spec.k_n = k;
  spec.c_n = test::damping_for(zeta, k, m_eff);
  Scene s = test::empty_scene(omega_dt / omega0, {test::material(spec)});
  auto a = test::disk(s, 0.0, 0.0, r);
  auto b = test::disk(s, 2 * r + 1e-7, 0.0, r, 0, against_fixed);
  a.vx = against_fixed ? v0 : v0 / 2;
  b.vx = against_fixed ? 0 : -v0 / 2;
  s.particles.add(a);
  s.particles.add(b);
  World w(std::move(s));
  std::uint64_t contact_steps = 0;
  for (int n = 0; n < 100000; ++n) {
    w.step();
    const auto& p = w.particles();
    if (p.fx[0] != 0.0) ++contact_steps;
    const double gap = p.x[1] - p.x[0] - 2 * r;
    if (contact_steps > 0 && p.fx[0] == 0.0 && gap > 0) break;
  }
  const auto& p = w.particles();
  const double v_after = p.vx[1] - p.vx[0];
  return {v_after / v0, static_cast<double>(contact_steps) * w.dt()};
}

}  // namespace

TEST_CASE("head-on impact: restitution and duration match the clipped spring-dashpot solution") {
  const double omega_dt = 0.02;  // verification note 1: |e_num - e| < 2e-3 at omega0 dt <= 0.02
  for (bool fixed : {false, true}) {
    for (double zeta : {0.0, 0.1, 0.3, 0.5, 0.7, 0.9}) {
      CAPTURE(fixed);
      CAPTURE(zeta);
      const double r = 0.01, k = 1e6, m = test::disk_mass(r, 2500);
      const auto expect = clipped_solution(zeta, std::sqrt(k / (fixed ? m : m / 2)));
      const auto got = simulate(zeta, fixed, omega_dt);
      CHECK(std::abs(got.restitution - expect.restitution) < 2e-3);
      // Duration counts whole steps: the first and the last step of the contact are each
      // resolved to one dt.
      const double dt = omega_dt / std::sqrt(k / (fixed ? m : m / 2));
      CHECK(std::abs(got.duration - expect.duration) <= 2 * dt);
    }
  }
}

// Leapfrog map of the overlap d of a frictionless undamped pair: the reference the engine must
// reproduce to rounding (same placement of positions and velocities in time).
double leapfrog_map_restitution(double gap0, double v0, double k, double m_eff, double h) {
  double d = -gap0, u = v0;
  for (;;) {
    const double a = d > 0 ? -k * d / m_eff : 0.0;
    u += a * h;
    d += u * h;
    if (d < 0 && u < 0) return -u / v0;
  }
}

TEST_CASE("undamped impact: restitution follows the leapfrog map - error shrinks as h^2") {
  // Sup over the contact phase of |e - 1| for the leapfrog map is 0.126 (omega h)^2 for
  // omega h <= 0.3 (swept over 400 phases at 60 step sizes; the verification note's "about
  // 0.11" is its typical size), so 0.13 (omega h)^2 bounds every start.
  const double r = 0.01, k = 1e6, m_eff = test::disk_mass(r, 2500) / 2;
  for (double omega_dt : {0.2, 0.1, 0.05}) {
    CAPTURE(omega_dt);
    const auto got = simulate(0.0, false, omega_dt);
    const double h = omega_dt / std::sqrt(k / m_eff);
    CHECK(got.restitution == doctest::Approx(leapfrog_map_restitution(1e-7, 1.0, k, m_eff, h))
                                 .epsilon(1e-9));
    CHECK(std::abs(got.restitution - 1.0) <= 0.13 * omega_dt * omega_dt);
  }
}
