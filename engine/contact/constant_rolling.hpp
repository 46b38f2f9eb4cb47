#pragma once
// Rolling slot, `rolling: constant`: eq. 8 of the seed paper, M_r = mu_r R_r |F_n|, with
// R_r = R* (the effective radius of the pair) and F_n the total normal force, dashpot included.
// The moment acts on i; j receives its opposite.
#include <array>
#include <cmath>

#include "engine/contact/parameters.hpp"
#include "engine/contact/state.hpp"

namespace dssi::contact {

inline constexpr Key kRollingFriction = {.name = "mu_r", .mix = Mix::minimum,
                                         .doc = "rolling friction coefficient (M_r = mu_r R* |F_n|)"};

// Type A (Zhou et al. 1999): a constant moment opposing the relative rolling rate. It cannot
// hold a static moment and chatters at rest with amplitude about M_r dt / I.
struct ConstantRolling {
  static constexpr std::string_view name = "constant";
  static constexpr std::string_view summary = "constant moment against the rolling rate (Zhou 1999, type A)";
  static constexpr Key keys[] = {kRollingFriction};
  struct Params {
    double mu_r = 0;
  };
  static Params make(const KeyValues& pair, const KeyValues&, const KeyValues&) { return {pair("mu_r")}; }
  static constexpr bool history = false, needs_inertia = false;
  static bool active(const Params& p) { return p.mu_r > 0; }
  static double moment(const Params& p, const ContactState& s, double f_n, double*) {
    if (s.k.omega_rel == 0.0) return 0.0;
    return -std::copysign(p.mu_r * s.k.r_eff * std::abs(f_n), s.k.omega_rel);
  }
  static double spring(const Params&) { return 0.0; }
  // no spring: the whole moment is dissipative
  static double angular_stiffness(const Params&, const ContactState&) { return 0.0; }
};

}  // namespace dssi::contact
