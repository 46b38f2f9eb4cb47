#include "engine/materials.hpp"

#include <algorithm>
#include <limits>

namespace dssi {
namespace {

// Harmonic mean: two equal materials give back their own value, and the softer partner
// dominates, as two springs in series do (scaled so that equal springs are unchanged).
double harmonic(double a, double b) { return (a + b) > 0 ? 2.0 * a * b / (a + b) : 0.0; }

double strength(double s) { return s > 0 ? s : std::numeric_limits<double>::infinity(); }

}  // namespace

ContactParams mix(const Material& a, const Material& b) {
  ContactParams p;
  p.k_n = harmonic(a.k_n, b.k_n);
  p.c_n = harmonic(a.c_n, b.c_n);
  p.k_t = harmonic(a.k_t, b.k_t);
  p.c_t = harmonic(a.c_t, b.c_t);
  p.mu_t = std::min(a.mu_t, b.mu_t);
  p.mu_r = std::min(a.mu_r, b.mu_r);
  // The rolling model is the more dissipative-at-rest one: EPSD wins over constant torque only
  // when both materials ask for it; none wins when either has mu_r = 0.
  if (p.mu_r <= 0 || a.rolling == RollingModel::none || b.rolling == RollingModel::none)
    p.rolling = RollingModel::none;
  else if (a.rolling == RollingModel::epsd && b.rolling == RollingModel::epsd)
    p.rolling = RollingModel::epsd;
  else
    p.rolling = RollingModel::constant;
  p.k_roll = harmonic(a.k_roll.value_or(a.k_t), b.k_roll.value_or(b.k_t));
  p.rolling_damping_ratio = std::min(a.rolling_damping_ratio, b.rolling_damping_ratio);
  p.bonded = a.bonded && b.bonded;
  p.bond_tensile_strength =
      std::min(strength(a.bond_tensile_strength), strength(b.bond_tensile_strength));
  p.bond_shear_strength =
      std::min(strength(a.bond_shear_strength), strength(b.bond_shear_strength));
  return p;
}

PairTable resolve_pairs(const std::vector<Material>& materials,
                        const std::vector<PairOverride>& overrides) {
  PairTable t;
  t.n = materials.size();
  t.params.resize(t.n * t.n);
  for (std::size_t a = 0; a < t.n; ++a)
    for (std::size_t b = 0; b < t.n; ++b) t.params[a * t.n + b] = mix(materials[a], materials[b]);
  for (const auto& o : overrides) {
    ContactParams p = t(o.a, o.b);
    auto set = [](double& dst, const std::optional<double>& v) {
      if (v) dst = *v;
    };
    set(p.k_n, o.k_n);
    set(p.c_n, o.c_n);
    set(p.k_t, o.k_t);
    set(p.c_t, o.c_t);
    set(p.mu_t, o.mu_t);
    set(p.mu_r, o.mu_r);
    set(p.k_roll, o.k_roll);
    set(p.rolling_damping_ratio, o.rolling_damping_ratio);
    if (o.rolling) p.rolling = *o.rolling;
    if (p.mu_r <= 0) p.rolling = RollingModel::none;
    if (o.bonded) p.bonded = *o.bonded;
    if (o.bond_tensile_strength) p.bond_tensile_strength = strength(*o.bond_tensile_strength);
    if (o.bond_shear_strength) p.bond_shear_strength = strength(*o.bond_shear_strength);
    t.params[o.a * t.n + o.b] = p;
    t.params[o.b * t.n + o.a] = p;
  }
  return t;
}

}  // namespace dssi
