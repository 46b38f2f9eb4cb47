#pragma once
// Materials carry the paper's six constitutive parameters (section 2.2: k_n, C_n, k_t, C_t, mu_t,
// mu_r) plus density and the bond and rolling options. A contact between materials a and b uses
// the explicit pair entry when the scene gives one, otherwise the mixing rule of docs/physics.md.
// Everything is resolved once into a dense nmat x nmat table of ContactParams that the kernel
// indexes by the two particles' material ids.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dssi {

enum class RollingModel : std::uint8_t {
  none,      // no rolling resistance
  constant,  // Zhou et al. 1999, Ai et al. 2011 type A: M_r = -mu_r R_r |F_n| sign(omega_rel)
  epsd,      // Ai et al. 2011 type C: rolling spring + dashpot capped at mu_r R_r |F_n|
};

struct Material {
  std::string name;
  double density = 0;  // kg/m^3
  double k_n = 0, c_n = 0, k_t = 0, c_t = 0;
  double mu_t = 0, mu_r = 0;
  RollingModel rolling = RollingModel::constant;
  // EPSD only: rolling stiffness as a linear stiffness (N/m); the angular spring is
  // k_roll * R_r^2. Default (unset) = k_t. Rolling dashpot as a damping ratio of that spring.
  std::optional<double> k_roll;
  double rolling_damping_ratio = 0.3;
  bool bonded = false;  // pairs of two bonded materials form tension-compression bonds
  // Bond strengths in N; infinity = unbreakable.
  double bond_tensile_strength = 0, bond_shear_strength = 0;  // 0 = unset -> unbreakable
};

// Per-pair parameters used by the contact kernel. Plain data, resolved once.
struct ContactParams {
  double k_n = 0, c_n = 0, k_t = 0, c_t = 0;
  double mu_t = 0, mu_r = 0;
  double k_roll = 0, rolling_damping_ratio = 0;
  RollingModel rolling = RollingModel::none;
  bool bonded = false;
  double bond_tensile_strength = 0, bond_shear_strength = 0;  // infinity when unbreakable
};

// An explicit pair entry: any field left unset falls back to the mixing rule.
struct PairOverride {
  std::uint16_t a = 0, b = 0;
  std::optional<double> k_n, c_n, k_t, c_t, mu_t, mu_r, k_roll, rolling_damping_ratio;
  std::optional<RollingModel> rolling;
  std::optional<bool> bonded;
  std::optional<double> bond_tensile_strength, bond_shear_strength;
};

// Mixing rule for two materials without an explicit pair entry (docs/physics.md, "Mixing").
ContactParams mix(const Material& a, const Material& b);

struct PairTable {
  std::size_t n = 0;
  std::vector<ContactParams> params;  // row-major n x n, symmetric
  [[nodiscard]] const ContactParams& operator()(std::size_t a, std::size_t b) const {
    return params[a * n + b];
  }
};

PairTable resolve_pairs(const std::vector<Material>& materials,
                        const std::vector<PairOverride>& overrides);

}  // namespace dssi
