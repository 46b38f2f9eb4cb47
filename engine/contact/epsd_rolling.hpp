#pragma once
// Rolling slot, `rolling: epsd`: the rolling resistance of eq. 8 of the seed paper as an
// elastic-plastic spring-dashpot. The moment acts on i; j receives its opposite.
#include <array>
#include <cmath>

#include "engine/contact/constant_rolling.hpp"
#include "engine/contact/state.hpp"

namespace dssi::contact {

// Type C (Ai et al. 2011, EPSD): angular spring k_r = k_roll R*^2 on the accumulated relative
// rotation, dashpot c_r = 2 zeta_r sqrt(k_r I_r) while below the cap, and a plastic cap at
// mu_r R* |F_n| that scales the spring back (no dashpot at full mobilisation).
struct EpsdRolling {
  static constexpr std::string_view name = "epsd";
  static constexpr std::string_view summary = "elastic-plastic spring-dashpot (Ai et al. 2011, type C)";
  static constexpr Key keys[] = {
      kRollingFriction,
      {.name = "k_roll", .fallback_key = "k_t", .mix = Mix::harmonic,
       .doc = "rolling stiffness as a linear one, N/m (the angular spring is k_roll R*^2); default k_t"},
      {.name = "rolling_damping_ratio", .fallback = 0.3, .mix = Mix::minimum,
       .doc = "damping ratio of the rolling dashpot"},
  };
  struct Params {
    double mu_r = 0, k_roll = 0, damping_ratio = 0;
  };
  static Params make(const KeyValues& pair, const KeyValues&, const KeyValues&) {
    return {pair("mu_r"), pair("k_roll"), pair("rolling_damping_ratio")};
  }
  static constexpr bool history = true, needs_inertia = true;
  static bool active(const Params& p) { return p.mu_r > 0; }
  static double moment(const Params& p, const ContactState& s, double f_n, double* rotation) {
    const double r_eff = s.k.r_eff;
    const double k_r = p.k_roll * r_eff * r_eff;
    *rotation += s.k.omega_rel * s.dt;
    const double limit = p.mu_r * r_eff * std::abs(f_n);
    const double spring = -k_r * *rotation;
    if (std::abs(spring) > limit) {
      *rotation = k_r > 0 ? std::copysign(limit / k_r, *rotation) : 0.0;
      return std::copysign(limit, spring);
    }
    return spring - 2.0 * p.damping_ratio * std::sqrt(k_r * s.inertia_eff) * s.k.omega_rel;
  }
  // the linear stiffness of the rolling spring, for the critical step
  static double spring(const Params& p) { return p.k_roll; }
  // the angular spring k_roll R*^2, for the energy it stores (k_r theta^2 / 2)
  static double angular_stiffness(const Params& p, const ContactState& s) { return p.k_roll * s.k.r_eff * s.k.r_eff; }
};

}  // namespace dssi::contact
