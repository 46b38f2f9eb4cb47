#pragma once
// Bond slot, `bonded: true` on both materials: the paper's tension-compression contact (fig.
// 1b) between foundation disks. It runs the linear normal and tangential springs and dashpots of
// the pair without the compression-only clip and without slip, du being the change of the
// surface gap since the bond was made, and the pair's rolling model. A bond breaks when the
// tension exceeds its tensile strength or the tangential force its shear strength.
#include <array>

#include "engine/contact/parameters.hpp"

namespace dssi::contact {

struct NoBond {
  static constexpr std::string_view name = "none";
  static constexpr std::string_view summary = "contacts only";
  static constexpr std::array<Key, 0> keys{};
  struct Params {};
  static Params make(const KeyValues&, const KeyValues&, const KeyValues&) { return {}; }
};

struct LinearBond {
  static constexpr std::string_view name = "linear";
  static constexpr std::string_view summary = "tension-compression bond (seed fig. 1b)";
  static constexpr std::string_view requires_normal = "linear";
  static constexpr Key keys[] = {
      {.name = "bond_tensile_strength", .mix = Mix::strength, .doc = "tension that breaks a bond, N; 0 = unbreakable"},
      {.name = "bond_shear_strength", .mix = Mix::strength, .doc = "tangential force that breaks a bond, N; 0 = unbreakable"},
  };
  struct Params {
    double tensile_strength = 0, shear_strength = 0;  // infinity when unbreakable
  };
  static Params make(const KeyValues& pair, const KeyValues&, const KeyValues&) {
    return {pair("bond_tensile_strength"), pair("bond_shear_strength")};
  }
};

}  // namespace dssi::contact
