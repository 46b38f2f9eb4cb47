#pragma once
// Tangential slot, `tangential: none`, and what a pair without friction runs (mu_t = 0, or no
// spring and no dashpot): no force, no history.
#include <array>

#include "engine/contact/parameters.hpp"
#include "engine/contact/state.hpp"

namespace dssi::contact {

struct NoTangential {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view summary = "frictionless";
  static constexpr std::array<Key, 0> keys{};
  struct Params {};
  static Params make(const KeyValues&, const KeyValues&, const KeyValues&) { return {}; }
  static constexpr bool history = false, needs_mass = false;
  static bool active(const Params&) { return true; }
  static bool damped(const Params&) { return false; }
  template <bool kDamping>
  static double force(const Params&, const ContactState&, double, double*) { return 0.0; }
  static double stiffness(const Params&, const ContactState&) { return 0.0; }
  static StiffnessBound bound(const Params&, double, double) { return {}; }
};

}  // namespace dssi::contact
