#pragma once
// Normal slot, `normal: linear` (the paper's): eqs 3-5 of the seed paper, a linear spring and
// dashpot along e_n, F_n = k_n du - C_n v_n, positive when it pushes the disks apart.
//
// In a contact du is the overlap and the force is clipped at zero, so the dashpot never pulls the
// disks together while they separate (convention (b) of the verification note: the contact ends
// when the force, not the overlap, returns to zero). A bond uses the unclipped force, with du the
// change of the surface gap since the bond was made (fig. 1b).
#include <algorithm>
#include <cmath>

#include "engine/contact/parameters.hpp"
#include "engine/contact/state.hpp"

namespace dssi::contact {

struct LinearNormal {
  static constexpr std::string_view name = "linear";
  static constexpr std::string_view summary = "linear spring-dashpot, compression-only (seed eqs 3-5)";
  static constexpr Key keys[] = {
      {.name = "k_n", .required = true, .mix = Mix::harmonic, .range = Range::positive,
       .doc = "normal stiffness, N/m"},
      {.name = "c_n", .mix = Mix::harmonic, .doc = "normal dashpot, N s/m"},
  };
  struct Params {
    double k_n = 0, c_n = 0;
  };
  static Params make(const KeyValues& pair, const KeyValues&, const KeyValues&) {
    return {pair("k_n"), pair("c_n")};
  }
  static constexpr bool needs_mass = false;
  static bool active(const Params&) { return true; }
  static bool damped(const Params& p) { return p.c_n > 0; }

  // v_n < 0 while the disks approach, so -c_n v_n adds to the repulsion.
  template <bool kDamping>
  static double elastic_force(const Params& p, double du, double v_n) {
    double f = p.k_n * du;
    if constexpr (kDamping) f -= p.c_n * v_n;
    return f;
  }
  template <bool kDamping>
  static double force(const Params& p, const ContactState& s) {
    return std::max(0.0, elastic_force<kDamping>(p, s.overlap, s.k.v_n));
  }

  static Tangent tangent(const Params& p, const ContactState&) { return {p.k_n, p.c_n}; }
  static Elastic elastic(const Params& p, double du) { return {p.k_n * du, 0.5 * p.k_n * du * du}; }
  static Elastic elastic(const Params& p, const ContactState& s) { return elastic(p, s.overlap); }

  static StiffnessBound bound(const Params& p, double /*radius*/, double m_eff) {
    return {p.k_n, p.k_n > 0 ? p.c_n / (2 * std::sqrt(p.k_n * m_eff)) : 0.0};
  }
};

}  // namespace dssi::contact
