#pragma once
// Normal slot, `normal: hertz`: Hertz's elastic contact with Tsuji's non-linear dashpot.
//
//   F_n = (4/3) E* sqrt(R*) du^(3/2) - alpha sqrt(m* k_H) du^(1/4) v_n,   k_H = (4/3) E* sqrt(R*)
//   1/E* = (1 - nu_i^2) / E_i + (1 - nu_j^2) / E_j,   R* = r_i r_j / (r_i + r_j)
//
// clipped at zero like the linear law (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71, eq. 11;
// Johnson 1985, eq. 4.23). The dashpot scales as du^(1/4), so in units of the impact's own
// overlap and time the equation of a head-on impact, x'' = -x^(3/2) - alpha x^(1/4) x', holds for
// every impact speed: the restitution depends on alpha alone. The scene gives the restitution e;
// alpha is found from it by solving that dimensionless equation (hertz_damping_for_restitution),
// so e is what an impact returns rather than the approximation of a logarithmic fit.
//
// A 2D disk here is the 3D point-contact law applied to disks, as LAMMPS, LIGGGHTS and YADE do in
// 2D: a line contact (two cylinders) has no closed-form force-overlap law and is nearly linear in
// du, which the linear model already is (docs/physics.md, "Hertz-Mindlin on disks").
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "engine/contact/parameters.hpp"
#include "engine/contact/state.hpp"

namespace dssi::contact {

// Rebound speed / impact speed of x'' = -max(0, x^(3/2) + alpha x^(1/4) x') from x = 0, x' = 1,
// the contact ending when the force returns to zero. Fourth-order Runge-Kutta; its first steps
// are tiny, because x^(1/4) has an infinite slope at x = 0.
inline double hertz_restitution(double alpha) {
  auto acc = [alpha](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -std::max(0.0, xp * std::sqrt(xp) + alpha * std::sqrt(std::sqrt(xp)) * v);
  };
  double x = 0, v = 1, t = 0;
  for (int n = 0; n < 4000000; ++n) {
    const double h = t < 1e-3 ? 1e-6 : 1e-4;
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double x1 = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v1 = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // contact over: the (unclipped) force has turned to tension, or the overlap is gone
    const double f1 = x1 > 0 ? x1 * std::sqrt(x1) + alpha * std::sqrt(std::sqrt(x1)) * v1 : -1.0;
    if (v1 < 0 && f1 <= 0) {
      const double f0 = x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v;
      const double w = f0 / (f0 - f1);  // linear interpolation to the zero of the force
      return -(v + w * (v1 - v));
    }
    x = x1;
    v = v1;
    t += h;
  }
  return 0.0;
}

// The alpha whose impact returns restitution e in (0, 1]; bisection on the monotone e(alpha).
// Remembered per e: the normal and the Mindlin slot of every Hertz pair ask for it.
inline double hertz_damping_for_restitution(double e) {
  if (e >= 1) return 0.0;
  static std::mutex lock;
  static std::map<double, double> solved;
  const std::lock_guard<std::mutex> guard(lock);
  if (const auto it = solved.find(e); it != solved.end()) return it->second;
  double lo = 0, hi = 1;
  while (hertz_restitution(hi) > e && hi < 1e6) hi *= 2;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > e ? lo : hi) = mid;
  }
  return solved[e] = 0.5 * (lo + hi);
}

struct HertzNormal {
  static constexpr std::string_view name = "hertz";
  static constexpr std::string_view summary = "Hertz, with Tsuji's du^(1/4) dashpot set from a restitution";
  static constexpr Key keys[] = {
      {.name = "young", .required = true, .mix = Mix::material_only, .range = Range::positive,
       .doc = "Young's modulus of the material, Pa (N/m^2)"},
      {.name = "poisson", .fallback = 0.25, .mix = Mix::material_only, .range = Range::poisson,
       .doc = "Poisson's ratio of the material"},
      {.name = "restitution", .fallback = 1.0, .mix = Mix::minimum, .range = Range::restitution,
       .doc = "coefficient of restitution of a head-on impact (any speed)"},
      {.name = "stable_overlap", .fallback = 0.05, .mix = Mix::minimum, .range = Range::positive,
       .doc = "overlap / R* at which the critical step takes the stiffness"},
  };
  struct Params {
    double e_star = 0;         // effective modulus E*, Pa
    double alpha = 0;          // Tsuji's dashpot constant, from the restitution
    double stable_overlap = 0;
  };
  static Params make(const KeyValues& pair, const KeyValues& a, const KeyValues& b) {
    const double na = a("poisson"), nb = b("poisson");
    return {1.0 / ((1 - na * na) / a("young") + (1 - nb * nb) / b("young")),
            hertz_damping_for_restitution(pair("restitution")), pair("stable_overlap")};
  }
  static constexpr bool needs_mass = true;
  static bool active(const Params&) { return true; }
  static bool damped(const Params& p) { return p.alpha > 0; }

  template <bool kDamping>
  static double force(const Params& p, const ContactState& s) {
    const double root = std::sqrt(s.k.r_eff * s.overlap);  // sqrt(R* du)
    double f = (4.0 / 3.0) * p.e_star * root * s.overlap;
    if constexpr (kDamping) f -= p.alpha * std::sqrt(s.m_eff * (4.0 / 3.0) * p.e_star * root) * s.k.v_n;
    return std::max(0.0, f);
  }

  // dF/du = 2 E* sqrt(R* du), and the dashpot's coefficient of v_n in force()
  static Tangent tangent(const Params& p, const ContactState& s) {
    const double root = std::sqrt(s.k.r_eff * s.overlap);
    return {2 * p.e_star * root, p.alpha * std::sqrt(s.m_eff * (4.0 / 3.0) * p.e_star * root)};
  }

  // the spring (4/3) E* sqrt(R*) du^(3/2) and its energy, the integral (8/15) E* sqrt(R*) du^(5/2)
  static Elastic elastic(const Params& p, const ContactState& s) {
    const double spring = (4.0 / 3.0) * p.e_star * std::sqrt(s.k.r_eff * s.overlap) * s.overlap;
    return {spring, 0.4 * spring * s.overlap};
  }

  // Tangent stiffness dF/du = 2 E* sqrt(R* du) at du = stable_overlap R*, with R* at most the
  // moving disk's radius. The dashpot's damping ratio against that stiffness is alpha / sqrt(6)
  // at any overlap (c = alpha sqrt(m k_H) du^(1/4) against k = 1.5 k_H du^(1/2)).
  static StiffnessBound bound(const Params& p, double radius, double /*m_eff*/) {
    return {2 * p.e_star * radius * std::sqrt(p.stable_overlap), p.alpha / std::sqrt(6.0)};
  }
};

}  // namespace dssi::contact
