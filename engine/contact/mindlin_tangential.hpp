#pragma once
// Tangential slot, `tangential: mindlin` (with `normal: hertz`): Mindlin's no-slip stiffness,
// which grows with the contact's radius a = sqrt(R* du),
//
//   k_t = 8 G* sqrt(R* du),   1/G* = (2 - nu_i) / G_i + (2 - nu_j) / G_j,   G = E / (2 (1 + nu))
//
// (Mindlin 1949; Johnson 1985, eq. 7.34 with the two bodies' compliances added), on the same
// history and Coulomb cap as the linear law: F_t = -k_t(du) xi - c_t v_t, |F_t| <= mu_t |F_n|.
// The dashpot is Tsuji's with the normal slot's alpha, c_t = alpha sqrt(m* k_t), as Tsuji et al.
// (1992) used it. The elastic parameters are the Hertz slot's keys; this slot adds mu_t only.
#include <cmath>

#include "engine/contact/hertz_normal.hpp"
#include "engine/contact/linear_tangential.hpp"

namespace dssi::contact {

struct MindlinTangential {
  static constexpr std::string_view name = "mindlin";
  static constexpr std::string_view summary = "Mindlin no-slip stiffness 8 G* sqrt(R* du), Coulomb slip";
  static constexpr std::string_view requires_normal = HertzNormal::name;
  static constexpr Key keys[] = {
      {.name = "mu_t", .mix = Mix::minimum, .doc = "friction coefficient (Coulomb limit mu_t |F_n|)"},
  };
  struct Params {
    double g_star = 0;  // effective shear modulus G*, Pa
    double alpha = 0;   // the normal slot's dashpot constant
    double mu_t = 0;
    double stable_overlap = 0;
  };
  static Params make(const KeyValues& pair, const KeyValues& a, const KeyValues& b) {
    auto compliance = [](const KeyValues& m) {
      const double nu = m("poisson"), g = m("young") / (2 * (1 + nu));
      return (2 - nu) / g;
    };
    return {1.0 / (compliance(a) + compliance(b)), hertz_damping_for_restitution(pair("restitution")),
            pair("mu_t"), pair("stable_overlap")};
  }
  static constexpr bool history = true, needs_mass = true;
  static bool active(const Params& p) { return p.mu_t > 0; }
  static bool damped(const Params& p) { return p.alpha > 0; }
  template <bool kDamping>
  static double force(const Params& p, const ContactState& s, double f_n, double* xi) {
    const double k_t = 8 * p.g_star * std::sqrt(s.k.r_eff * s.overlap);
    const double c_t = kDamping ? p.alpha * std::sqrt(s.m_eff * k_t) : 0.0;
    return coulomb_spring<kDamping>(k_t, c_t, p.mu_t, f_n, s.k.v_t, s.dt, *xi);
  }
  static double stiffness(const Params& p, const ContactState& s) { return 8 * p.g_star * std::sqrt(s.k.r_eff * s.overlap); }
  // k_t at du = stable_overlap R*, R* at most the moving disk's radius; damping ratio alpha / 2.
  static StiffnessBound bound(const Params& p, double radius, double /*m_eff*/) {
    return {8 * p.g_star * radius * std::sqrt(p.stable_overlap), 0.5 * p.alpha};
  }
};

}  // namespace dssi::contact
