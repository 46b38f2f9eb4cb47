#pragma once
// What a contact model says about its scene keys: name, default, admissible range, how two
// materials' values combine into a pair's, and a one-line doc. The scene reader, summary.json's
// resolved inputs and docs/physics.md's key table are all made from these descriptors
// (engine/contact/registry.hpp), so a parameter is written once, in its model's file.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

namespace dssi::contact {

// How a pair's value comes from its two materials' values a and b (docs/physics.md, "Mixing"),
// and what a pair entry's own value v becomes.
enum class Mix : std::uint8_t {
  harmonic,         // 2ab / (a + b): springs and dashpots in series, scaled so a = b is kept
  minimum,          // min(a, b): the weaker surface limits friction and rolling resistance
  strength,         // min over strengths, where 0 means unbreakable (infinity)
  material_only,    // a property of one body (Young's modulus): the model combines it itself,
                    // and a pair entry may not give it
};

inline double harmonic_mean(double a, double b) { return (a + b) > 0 ? 2.0 * a * b / (a + b) : 0.0; }
inline double as_strength(double s) { return s > 0 ? s : std::numeric_limits<double>::infinity(); }

inline double combine(Mix m, double a, double b) {
  switch (m) {
    case Mix::harmonic: return harmonic_mean(a, b);
    case Mix::minimum: return std::min(a, b);
    case Mix::strength: return std::min(as_strength(a), as_strength(b));
    case Mix::material_only: return a == b ? a : std::numeric_limits<double>::quiet_NaN();
  }
  return a;
}

// A pair entry's value, as the kernel uses it.
inline double pair_value(Mix m, double v) { return m == Mix::strength ? as_strength(v) : v; }

enum class Range : std::uint8_t {
  positive,      // > 0
  non_negative,  // >= 0
  restitution,   // (0, 1]
  poisson,       // (-1, 0.5): the range of an isotropic elastic solid
};

inline bool in_range(Range r, double v) {
  switch (r) {
    case Range::positive: return v > 0;
    case Range::non_negative: return v >= 0;
    case Range::restitution: return v > 0 && v <= 1;
    case Range::poisson: return v > -1 && v < 0.5;
  }
  return false;
}

inline const char* range_text(Range r) {
  switch (r) {
    case Range::positive: return "must be positive";
    case Range::non_negative: return "must be zero or positive";
    case Range::restitution: return "must lie in (0, 1]";
    case Range::poisson: return "must lie in (-1, 0.5)";
  }
  return "";
}

struct Key {
  std::string_view name;
  double fallback = 0;                // value when the scene does not give it
  bool required = false;              // the scene must give it (no fallback)
  std::string_view fallback_key = {};  // when set: unset means "the value of this key"
  Mix mix = Mix::harmonic;
  Range range = Range::non_negative;
  std::string_view doc;
};

// One material's or one pair's values of every registered key, read by name while the pair
// table is resolved (never in the kernel).
class KeyValues {
 public:
  using Lookup = double (*)(const double* values, std::string_view key);
  KeyValues(const double* values, Lookup lookup) : values_(values), lookup_(lookup) {}
  double operator()(std::string_view key) const { return lookup_(values_, key); }

 private:
  const double* values_;
  Lookup lookup_;
};

}  // namespace dssi::contact
