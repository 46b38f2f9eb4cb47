#pragma once
// The contact law composed from its slots (normal, tangential, rolling), specialised at compile
// time on the physics a scene uses. A scene whose materials have no friction, no rolling
// resistance or no damping runs a kernel in which that code does not exist.
//
// This is the one table of model choices: add a slot or a variant here and in
// `with_features` (engine/forces.cpp), nowhere else.
#include <cstdint>

#include "engine/contact/geometry.hpp"
#include "engine/contact/normal.hpp"
#include "engine/contact/rolling.hpp"
#include "engine/contact/tangential.hpp"
#include "engine/materials.hpp"

namespace dssi::contact {

// Which rolling models occur in a scene: `mixed` keeps a run-time switch per pair.
enum class RollingSet : std::uint8_t { none, constant, epsd, mixed };

struct Features {
  bool tangential = false;  // some pair has k_t or C_t > 0 and mu_t > 0
  bool damping = false;     // some pair has C_n or C_t > 0
  RollingSet rolling = RollingSet::none;
  bool bonds = false;       // some pair of bonded materials is present
};

Features features_of(const PairTable& table, const std::vector<bool>& material_present);

template <bool kTangential, bool kDamping, RollingSet kRolling>
struct Law {
  static constexpr bool tangential = kTangential;
  static constexpr bool damping = kDamping;
  static constexpr RollingSet rolling = kRolling;
  static constexpr bool rolling_history = kRolling == RollingSet::epsd || kRolling == RollingSet::mixed;
};

// What one contact transmits: force on j along n and t, and the rolling moment on i
// (i gets -f, j gets +f; the tangential force also turns each disk by -r f_t).
struct PairForce {
  double f_n = 0, f_t = 0, m_roll = 0;
};

template <class L>
inline double rolling_moment(const ContactParams& p, const Kinematics& k, double f_n,
                             double inertia_eff, double dt, double* rotation) {
  if constexpr (L::rolling == RollingSet::none) {
    return 0.0;
  } else if constexpr (L::rolling == RollingSet::constant) {
    return rolling_moment_constant(p.mu_r, k.r_eff, f_n, k.omega_rel);
  } else if constexpr (L::rolling == RollingSet::epsd) {
    return rolling_moment_epsd(p.mu_r, p.k_roll, p.rolling_damping_ratio, inertia_eff, k.r_eff,
                               f_n, k.omega_rel, dt, *rotation);
  } else {
    switch (p.rolling) {
      case RollingModel::none: return 0.0;
      case RollingModel::constant:
        return rolling_moment_constant(p.mu_r, k.r_eff, f_n, k.omega_rel);
      case RollingModel::epsd:
        return rolling_moment_epsd(p.mu_r, p.k_roll, p.rolling_damping_ratio, inertia_eff,
                                   k.r_eff, f_n, k.omega_rel, dt, *rotation);
    }
    return 0.0;
  }
}

// A compression-only contact with overlap > 0. `xi` and `rotation` are this pair's history.
template <class L>
inline PairForce touching_contact(const ContactParams& p, const Kinematics& k, double overlap,
                                  double inertia_eff, double dt, double* xi, double* rotation) {
  PairForce out;
  out.f_n = compressive_normal_force<L::damping>(p.k_n, p.c_n, overlap, k.v_n);
  if constexpr (L::tangential)
    out.f_t = tangential_force<L::damping>(p.k_t, p.c_t, p.mu_t, out.f_n, k.v_t, dt, *xi);
  out.m_roll = rolling_moment<L>(p, k, out.f_n, inertia_eff, dt, rotation);
  return out;
}

}  // namespace dssi::contact
