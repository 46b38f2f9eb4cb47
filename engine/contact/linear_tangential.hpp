#pragma once
// Tangential slot, `tangential: linear` (the paper's): eqs 6-7 of the seed paper, an incremental
// spring F_kt = -k_t xi on the accumulated tangential displacement xi, plus a dashpot
// F_ct = -C_t v_t, with Coulomb slip.
//
// In 2D the tangent is one direction, so the history xi is a scalar measured along the current t:
// it turns with the contact frame by construction and needs no rotation step.
//
// Slip (eq. 7): when |F_t| would exceed mu_t |F_n| the force is capped at mu_t |F_n| and the
// spring is scaled back so that it alone carries the capped force (k_t |xi| = mu_t |F_n|). The
// cap applies to the total tangential force, spring plus dashpot, so that gross sliding transmits
// exactly mu_t times the normal impulse (docs/physics.md, "Friction").
#include <array>
#include <cmath>

#include "engine/contact/parameters.hpp"
#include "engine/contact/state.hpp"

namespace dssi::contact {

// The capped spring-dashpot shared by the linear and the Mindlin law; returns the force on j
// along t and updates xi.
template <bool kDamping>
inline double coulomb_spring(double k_t, double c_t, double mu_t, double f_n, double v_t, double dt,
                             double& xi) {
  xi += v_t * dt;
  double f = -k_t * xi;
  if constexpr (kDamping) f -= c_t * v_t;
  const double limit = mu_t * std::abs(f_n);
  if (std::abs(f) > limit) {
    f = std::copysign(limit, f);
    xi = k_t > 0 ? -f / k_t : 0.0;
  }
  return f;
}

struct LinearTangential {
  static constexpr std::string_view name = "linear";
  static constexpr std::string_view summary = "linear incremental spring-dashpot, Coulomb slip (seed eqs 6-7)";
  static constexpr Key keys[] = {
      {.name = "k_t", .mix = Mix::harmonic, .doc = "tangential stiffness, N/m"},
      {.name = "c_t", .mix = Mix::harmonic, .doc = "tangential dashpot, N s/m"},
      {.name = "mu_t", .mix = Mix::minimum, .doc = "friction coefficient (Coulomb limit mu_t |F_n|)"},
  };
  struct Params {
    double k_t = 0, c_t = 0, mu_t = 0;
  };
  static Params make(const KeyValues& pair, const KeyValues&, const KeyValues&) {
    return {pair("k_t"), pair("c_t"), pair("mu_t")};
  }
  static constexpr bool history = true, needs_mass = false;
  // without a spring or dashpot, or without friction, the slot transmits nothing
  static bool active(const Params& p) { return (p.k_t > 0 || p.c_t > 0) && p.mu_t > 0; }
  static bool damped(const Params& p) { return p.c_t > 0; }
  template <bool kDamping>
  static double force(const Params& p, const ContactState& s, double f_n, double* xi) {
    return coulomb_spring<kDamping>(p.k_t, p.c_t, p.mu_t, f_n, s.k.v_t, s.dt, *xi);
  }
  // A bond's tangential spring: elastic until the bond breaks, no slip.
  template <bool kDamping>
  static double bonded_force(const Params& p, double v_t, double dt, double& xi) {
    xi += v_t * dt;
    double f = -p.k_t * xi;
    if constexpr (kDamping) f -= p.c_t * v_t;
    return f;
  }
  // the spring's stiffness, for the energy it stores (k_t xi^2 / 2)
  static double stiffness(const Params& p, const ContactState&) { return p.k_t; }
  static StiffnessBound bound(const Params& p, double /*radius*/, double m_eff) {
    return {p.k_t, p.k_t > 0 ? p.c_t / (2 * std::sqrt(p.k_t * m_eff)) : 0.0};
  }
};

}  // namespace dssi::contact
