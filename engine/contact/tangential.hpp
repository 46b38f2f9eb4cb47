#pragma once
// Tangential force, eqs 6-7 of the seed paper: incremental spring F_kt = -k_t xi with history
// xi (the accumulated tangential displacement) plus dashpot F_ct = -C_t v_t.
//
// In 2D the tangent is one direction, so the history is a scalar measured along the current t:
// it turns with the contact frame by construction and needs no rotation step.
//
// Slip (eq. 7): when |F_t| would exceed mu_t |F_n| the force is capped at mu_t |F_n| and the
// spring is scaled back so that it alone carries the capped force (k_t |xi| = mu_t |F_n|). The
// cap applies to the total tangential force, spring plus dashpot, so that gross sliding transmits
// exactly mu_t times the normal impulse (docs/physics.md, "Friction").
#include <cmath>

namespace dssi::contact {

// Returns the tangential force on j along t; updates xi.
template <bool kDamping>
inline double tangential_force(double k_t, double c_t, double mu_t, double f_n, double v_t,
                               double dt, double& xi) {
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

// Bonded contacts do not slip: the spring is elastic until the bond breaks.
template <bool kDamping>
inline double bonded_tangential_force(double k_t, double c_t, double v_t, double dt,
                                      double& xi) {
  xi += v_t * dt;
  double f = -k_t * xi;
  if constexpr (kDamping) f -= c_t * v_t;
  return f;
}

}  // namespace dssi::contact
