#pragma once
// Normal force, eqs 3-5 of the seed paper: F_n = k_n du + C_n du_dot along e_n, positive when it
// pushes the disks apart. du is the overlap (compression-only contact) or the change of the
// surface gap from its value when the bond was made (tension-compression bond, fig. 1b).
#include <algorithm>

namespace dssi::contact {

// Linear spring-dashpot. v_n < 0 while the disks approach, so -c_n v_n adds to the repulsion.
template <bool kDamping>
inline double normal_force(double k_n, double c_n, double du, double v_n) {
  double f = k_n * du;
  if constexpr (kDamping) f -= c_n * v_n;
  return f;
}

// Compression-only contact: the force is clipped at zero, so the dashpot never pulls the disks
// together while they separate (convention (b) of the verification note: the contact ends when
// the force, not the overlap, returns to zero).
template <bool kDamping>
inline double compressive_normal_force(double k_n, double c_n, double overlap, double v_n) {
  return std::max(0.0, normal_force<kDamping>(k_n, c_n, overlap, v_n));
}

}  // namespace dssi::contact
