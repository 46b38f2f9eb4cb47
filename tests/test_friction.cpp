// Oblique impact of a disk on a fixed wall with Coulomb friction, against rigid-body impulse
// theory for a disk (verification note 2). The wall is a fixed disk of radius 1e5 m, flat to
// within 1e-8 rad over the sliding distance.
#include <doctest/doctest.h>

#include <cmath>

#include "scene_builder.hpp"

using namespace dssi;

namespace {

constexpr double kR = 0.01, kWall = 1e5;

struct Rebound {
  double vx0, vy0, w0, vx, vy, w;
};

// Disk of radius kR coming down on the wall at (vx, -vn) with spin w.
Rebound impact(double vx, double vn, double w, double mu, double c_n, double c_t) {
  test::MaterialSpec spec;
  spec.k_n = 1e6;
  spec.c_n = c_n;
  spec.k_t = 2.0 / 7.0 * 1e6;
  spec.c_t = c_t;
  spec.mu_t = mu;
  Scene s = test::empty_scene(1e-6, {test::material(spec)});
  s.particles.add(test::disk(s, 0, -kWall, kWall, 0, true));
  auto d = test::disk(s, 0, kR + 1e-7, kR);
  d.vx = vx;
  d.vy = -vn;
  d.omega = w;
  s.particles.add(d);
  World world(std::move(s));
  test::step_through_impact(world, 1, 200000);
  const auto& p = world.particles();
  return {vx, -vn, w, p.vx[1], p.vy[1], p.omega[1]};
}

}  // namespace

TEST_CASE("oblique impact - gross sliding: tangential and spin rebound match impulse theory") {
  // Slip velocity of the contact point (bottom of the disk): V_s = v_x + w r. Gross sliding
  // throughout iff |V_s| >= 3 mu (1 + e) V_n; then
  //   v_x' = v_x - s mu (1 + e) V_n,  w' = w - s 2 mu (1 + e) V_n / r,  s = sign(V_s).
  // Without normal damping the friction cap is reached from the first contact step, so the
  // discrete tangential impulse is exactly mu times the discrete normal impulse.
  const double mu = 0.3, vn = 1.0;
  for (double vx : {3.0, -3.0}) {
    for (double w : {0.0, 50.0}) {
      CAPTURE(vx);
      CAPTURE(w);
      const Rebound r = impact(vx, vn, w, mu, 0.0, 50.0);
      const double e = r.vy / vn;  // measured normal restitution
      const double vs = vx + w * kR;
      REQUIRE(std::abs(vs) >= 3 * mu * (1 + e) * vn);
      const double s = vs > 0 ? 1.0 : -1.0;
      const double wh = std::sqrt(1e6 / test::disk_mass(kR, 2500)) * 1e-6;  // omega dt
      CHECK(std::abs(e - 1.0) <= 0.13 * wh * wh);  // undamped: the leapfrog map's bound
      // the normal turns by at most (sliding distance) / R_wall ~ 1e-8 rad
      CHECK(r.vx == doctest::Approx(vx - s * mu * (1 + e) * vn).epsilon(1e-6));
      CHECK(r.w == doctest::Approx(w - s * 2 * mu * (1 + e) * vn / kR).epsilon(1e-6));
    }
  }
}

TEST_CASE("oblique impact - stick regime: impulse below the Coulomb bound - angular momentum kept") {
  // Below the gross-sliding threshold the result depends on k_t / k_n and C_t (compliant stick),
  // so only what holds for any tangential law is asserted:
  //  - the tangential impulse is at most mu J_n;
  //  - angular momentum about the contact point is conserved: r dw = 2 dv_x for a disk;
  //  - the slip velocity is reduced in magnitude.
  const double mu = 0.3, vn = 1.0, zeta_e = 0.2155;  // e about 0.55
  const double m = test::disk_mass(kR, 2500);
  const double c_n = test::damping_for(zeta_e, 1e6, m);
  for (double vx : {0.2, -0.3}) {
    CAPTURE(vx);
    const Rebound r = impact(vx, vn, 0.0, mu, c_n, 10.0);
    const double jn = r.vy + vn;  // normal impulse per unit mass
    const double jt = r.vx - vx;  // tangential impulse per unit mass
    REQUIRE(std::abs(vx) < 3 * mu * jn);
    CHECK(std::abs(jt) < mu * jn);
    // exact for a flat wall; the wall's normal turns by ~1e-8 rad, worth < 1e-7 of jt here
    CHECK(kR * (r.w - r.w0) == doctest::Approx(2 * jt).epsilon(1e-6));
    CHECK(std::abs(r.vx + r.w * kR) < std::abs(vx));
  }
}
