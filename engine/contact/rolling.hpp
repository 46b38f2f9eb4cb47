#pragma once
// Rolling resistance, eq. 8 of the seed paper: M_r = mu_r R_r |F_n|, with R_r = R* (the
// effective radius of the pair) and F_n the total normal force, dashpot included.
// The returned moment acts on i; j receives its opposite.
#include <cmath>

namespace dssi::contact {

// Type A (Zhou et al. 1999): a constant moment opposing the relative rolling rate. It cannot
// hold a static moment and chatters at rest with amplitude about M_r dt / I.
inline double rolling_moment_constant(double mu_r, double r_eff, double f_n, double omega_rel) {
  if (omega_rel == 0.0) return 0.0;
  return -std::copysign(mu_r * r_eff * std::abs(f_n), omega_rel);
}

// Type C (Ai et al. 2011, EPSD): angular spring k_r = k_roll R*^2 on the accumulated relative
// rotation, dashpot c_r = 2 zeta_r sqrt(k_r I_r) while below the cap, and a plastic cap at
// mu_r R* |F_n| that scales the spring back (no dashpot at full mobilisation).
inline double rolling_moment_epsd(double mu_r, double k_roll, double damping_ratio,
                                  double inertia_eff, double r_eff, double f_n,
                                  double omega_rel, double dt, double& rotation) {
  const double k_r = k_roll * r_eff * r_eff;
  rotation += omega_rel * dt;
  const double limit = mu_r * r_eff * std::abs(f_n);
  const double spring = -k_r * rotation;
  if (std::abs(spring) > limit) {
    rotation = k_r > 0 ? std::copysign(limit / k_r, rotation) : 0.0;
    return std::copysign(limit, spring);
  }
  return spring - 2.0 * damping_ratio * std::sqrt(k_r * inertia_eff) * omega_rel;
}

}  // namespace dssi::contact
