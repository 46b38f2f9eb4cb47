#pragma once
// Rolling slot, `rolling: none`, and what a pair with mu_r = 0 runs: no moment, no history.
#include <array>
#include <cmath>

#include "engine/contact/parameters.hpp"
#include "engine/contact/state.hpp"

namespace dssi::contact {

struct NoRolling {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view summary = "no rolling resistance";
  static constexpr std::array<Key, 0> keys{};
  struct Params {};
  static Params make(const KeyValues&, const KeyValues&, const KeyValues&) { return {}; }
  static constexpr bool history = false, needs_inertia = false;
  static bool active(const Params&) { return true; }
  static double moment(const Params&, const ContactState&, double, double*) { return 0.0; }
  static double spring(const Params&) { return 0.0; }
  static double angular_stiffness(const Params&, const ContactState&) { return 0.0; }
};

}  // namespace dssi::contact
