// Hertz-Mindlin (normal: hertz, tangential: mindlin) against the Hertz solution of a head-on
// impact, Tsuji's damping against a brute-force solution of its own equation, an oblique impact
// in the sliding regime against impulse theory, and the critical step.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "scene_builder.hpp"

using namespace dssi;

namespace {

constexpr double kR = 0.01, kDensity = 2500, kYoung = 1e10, kPoisson = 0.3;

double e_star_of(double young, double nu) { return 1.0 / (2 * (1 - nu * nu) / young); }  // two alike bodies

// Undamped Hertz impact, in units of delta0 = (m* v0^2 / k_H)^(2/5) and delta0 / v0: x'' = -x^(3/2)
// from x' = 1 peaks at x_max = (5/4)^(2/5) (energy) and lasts 2 x_max B(2/5, 1/2) / (5/2).
const double kXMax = std::pow(1.25, 0.4);
const double kTau = 2 * kXMax * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9) / 2.5;

struct Impact {
  double restitution = 0, duration = 0, peak_overlap = 0, peak_force = 0, dt = 0;
};

// Two free disks (or a disk on a fixed one) closing at v0; `steps` steps per Hertz contact time.
Impact impact(const Material& m, double v0, bool against_fixed, double steps) {
  const double mass = test::disk_mass(kR, kDensity);
  const double m_eff = against_fixed ? mass : mass / 2, r_eff = kR / 2;
  const double k_h = 4.0 / 3.0 * e_star_of(kYoung, kPoisson) * std::sqrt(r_eff);
  const double t_c = kTau * std::pow(m_eff * v0 * v0 / k_h, 0.4) / v0;
  Scene s = test::empty_scene(t_c / steps, {m});
  auto a = test::disk(s, 0, 0, kR), b = test::disk(s, 2 * kR + 1e-9, 0, kR, 0, against_fixed);
  a.vx = against_fixed ? v0 : v0 / 2;
  b.vx = against_fixed ? 0 : -v0 / 2;
  s.particles.add(a);
  s.particles.add(b);
  World w(std::move(s));
  Impact out;
  out.dt = w.dt();
  std::uint64_t touching = 0;
  for (int n = 0; n < 100 * static_cast<int>(steps); ++n) {
    w.step();
    const auto& p = w.particles();
    const double overlap = 2 * kR - (p.x[1] - p.x[0]);
    if (p.fx[0] != 0.0) ++touching;
    out.peak_overlap = std::max(out.peak_overlap, overlap);
    out.peak_force = std::max(out.peak_force, std::abs(p.fx[1]));
    if (touching > 0 && p.fx[0] == 0.0) break;
  }
  const auto& p = w.particles();
  out.restitution = (p.vx[1] - p.vx[0]) / v0;
  out.duration = static_cast<double>(touching) * w.dt();
  return out;
}

// Tsuji's equation of a head-on impact, x'' = -max(0, x^(3/2) + alpha x^(1/4) x'), solved here
// independently of the engine (midpoint-free classic RK4 at a quarter of the engine's step, the
// contact end found by bisection on the step): the rebound speed.
double reference_restitution(double alpha) {
  auto acc = [alpha](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -std::max(0.0, std::pow(xp, 1.5) + alpha * std::pow(xp, 0.25) * v);
  };
  double x = 0, v = 1, t = 0;
  while (true) {
    const double h = t < 1e-3 ? 2.5e-7 : 2.5e-5;
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double x1 = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), v1 = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (v1 < 0 && (x1 <= 0 || std::pow(x1, 1.5) + alpha * std::pow(x1, 0.25) * v1 <= 0)) return -v1;
    x = x1;
    v = v1;
    t += h;
  }
}

}  // namespace

TEST_CASE("hertz impact: contact time - peak overlap and peak force match the Hertz solution") {
  // t_c = 2.8683 (m*^2 / (R* E*^2 v0))^(1/5) = 2.9432 delta_max / v0,
  // delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^(2/5), F_max = (4/3) E* sqrt(R*) delta_max^(3/2).
  const double steps = 2000;
  for (bool fixed : {false, true}) {
    for (double v0 : {0.1, 1.0, 10.0}) {
      CAPTURE(fixed);
      CAPTURE(v0);
      const Impact r = impact(test::hertz_material(kYoung, kPoisson, 1.0), v0, fixed, steps);
      const double m_eff = test::disk_mass(kR, kDensity) / (fixed ? 1 : 2), r_eff = kR / 2;
      const double e_star = e_star_of(kYoung, kPoisson);
      const double t_c = 2.8683 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v0), 0.2);
      const double d_max = std::pow(15 * m_eff * v0 * v0 / (16 * e_star * std::sqrt(r_eff)), 0.4);
      const double f_max = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(d_max, 1.5);
      CHECK(t_c == doctest::Approx(2.9432 * d_max / v0).epsilon(1e-4));  // the two forms agree
      // the contact starts and ends inside a step: +- 1 step at each end, plus the leapfrog's
      // O((omega dt)^2) phase error, omega ~ pi / t_c
      const double phase = std::pow(std::numbers::pi / steps, 2);
      CHECK(std::abs(r.duration - t_c) <= 2 * r.dt + phase * t_c);
      // sampled at steps: the peak is missed by at most (pi dt / t_c)^2 / 2 of its value near
      // the top of a sine-like pulse, plus the same integration error
      CHECK(std::abs(r.peak_overlap - d_max) <= 2 * phase * d_max);
      CHECK(std::abs(r.peak_force - f_max) <= 3 * phase * f_max);  // F ~ delta^(3/2)
      // no damping: energy returns to the leapfrog's bounded oscillation, (omega dt)^2 / 4
      CHECK(std::abs(r.restitution - 1.0) <= phase);
    }
  }
}

TEST_CASE("hertz restitution: the requested e at every impact speed - alpha from the dimensionless equation") {
  for (double e : {0.3, 0.6, 0.9}) {
    const double alpha = contact::hertz_damping_for_restitution(e);
    CAPTURE(e);
    CAPTURE(alpha);
    // the engine's alpha solves Tsuji's equation for e: checked by an independent, finer solution
    CHECK(std::abs(reference_restitution(alpha) - e) <= 1e-5);
    for (double v0 : {0.1, 1.0, 10.0}) {
      CAPTURE(v0);
      // The leapfrog's lagged dashpot velocity makes the error O(dt) (the du^(1/4) start adds
      // O(dt^1.25)): the error at dt / 2 is estimated from the change from dt to dt / 2 as
      // |coarse - fine| / (2^1 - 1), with Roache's safety factor 3 for a two-grid estimate (the
      // grid convergence index); the map's own accuracy (1e-5, above) comes on top.
      const double coarse = impact(test::hertz_material(kYoung, kPoisson, e), v0, true, 1000).restitution;
      const double fine = impact(test::hertz_material(kYoung, kPoisson, e), v0, true, 2000).restitution;
      CHECK(std::abs(fine - e) <= 3 * std::abs(coarse - fine) + 1e-5);
    }
  }
}

TEST_CASE("mindlin oblique impact - gross sliding: tangential and spin rebound match impulse theory") {
  // As for the linear law (verification note 2): sliding throughout iff |V_s| >= 3 mu (1 + e) V_n,
  // then v_x' = v_x - s mu (1 + e) V_n and w' = w - s 2 mu (1 + e) V_n / r. With Mindlin's
  // stiffness F_t / F_n ~ 6 (G* / E*) (V_s / V_n) > mu from the first step, so every step slides.
  const double mu = 0.3, vn = 1.0, wall = 1e5;
  for (double vx : {3.0, -3.0}) {
    for (double w0 : {0.0, 50.0}) {
      CAPTURE(vx);
      CAPTURE(w0);
      Scene s = test::empty_scene(1e-7, {test::hertz_material(kYoung, kPoisson, 1.0, mu)});
      s.particles.add(test::disk(s, 0, -wall, wall, 0, true));
      auto d = test::disk(s, 0, kR + 1e-9, kR);
      d.vx = vx;
      d.vy = -vn;
      d.omega = w0;
      s.particles.add(d);
      World world(std::move(s));
      REQUIRE(world.features().only(contact::kTangential) == *contact::model_index(contact::kTangential, "mindlin"));
      test::step_through_impact(world, 1, 2000000);
      const auto& p = world.particles();
      const double e = p.vy[1] / vn;
      const double vs = vx + w0 * kR;
      REQUIRE(std::abs(vs) >= 3 * mu * (1 + e) * vn);
      const double sgn = vs > 0 ? 1.0 : -1.0;
      CHECK(std::abs(e - 1.0) <= 1e-4);
      CHECK(p.vx[1] == doctest::Approx(vx - sgn * mu * (1 + e) * vn).epsilon(1e-6));
      CHECK(p.omega[1] == doctest::Approx(w0 - sgn * 2 * mu * (1 + e) * vn / kR).epsilon(1e-6));
    }
  }
}

TEST_CASE("hertz critical step: the bound at stable_overlap - an unstable dt is refused") {
  // One material: the lightest disk against its own kind, 6 neighbours at du = 0.05 R*, R* <= r:
  // k = 2 E* r sqrt(0.05); omega^2 = 6 k / m (+ 12 k_t r^2 / I with Mindlin's k_t = 8 G* r sqrt(0.05)),
  // damped by zeta = alpha / sqrt(6) (normal) or alpha / 2 (Mindlin): dt = 2 (sqrt(1 + z^2) - z) / omega.
  for (double mu : {0.0, 0.4}) {
    CAPTURE(mu);
    const double e = 0.5, alpha = contact::hertz_damping_for_restitution(e);
    auto scene = [&](double dt) {
      Scene s = test::empty_scene(dt, {test::hertz_material(kYoung, kPoisson, e, mu)});
      s.particles.add(test::disk(s, 0, 0, kR));
      s.particles.add(test::disk(s, 0.03, 0, kR));
      return s;
    };
    const double m = test::disk_mass(kR, kDensity);
    const double e_star = e_star_of(kYoung, kPoisson);
    const double g = kYoung / (2 * (1 + kPoisson)), g_star = 1.0 / (2 * (2 - kPoisson) / g);
    double w2 = 6 * 2 * e_star * kR * std::sqrt(0.05) / m;
    double zeta = alpha / std::sqrt(6.0);
    if (mu > 0) {
      w2 += 12 * 8 * g_star * kR * std::sqrt(0.05) * (2 / m);  // r^2 / I = 2 / m for a solid disk
      zeta = std::max(zeta, alpha / 2);
    }
    const double expected = 2 * (std::sqrt(1 + zeta * zeta) - zeta) / std::sqrt(w2);
    Scene probe = scene(1e-9);
    const double critical = World(std::move(probe)).critical_step().dt;
    CHECK(critical == doctest::Approx(expected).epsilon(1e-12));
    CHECK_THROWS_AS(World(scene(1.01 * critical)), SceneError);
    CHECK_NOTHROW(World(scene(0.99 * critical)));
  }
}
