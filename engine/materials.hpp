#pragma once
// Materials choose a model for each contact slot (engine/contact/registry.hpp) and give the keys
// those models declare; a contact between materials a and b uses the explicit pair entry where
// the scene gives one, otherwise each key's mixing rule (docs/physics.md, "Mixing"). Everything
// is resolved once into a dense nmat x nmat table of ContactParams that the kernel indexes by the
// two particles' material ids.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/contact/registry.hpp"
#include "engine/scene_error.hpp"

namespace dssi {

// Values of the registry's keys by index (contact::all_keys()); unset ones take the key's default.
class KeySettings {
 public:
  void set(std::string_view key, double value);  // throws std::invalid_argument for a key no model has
  [[nodiscard]] std::optional<double> get(std::string_view key) const;
  [[nodiscard]] const std::vector<std::optional<double>>& values() const { return values_; }

 private:
  std::vector<std::optional<double>> values_;
};

struct Material {
  std::string name;
  double density = 0;  // kg/m^3
  contact::ModelChoice model = contact::kDefaultModels;
  KeySettings keys;
};

// An explicit pair entry: any model or key left unset falls back to the mixing rule.
struct PairOverride {
  std::uint16_t a = 0, b = 0;
  std::array<std::optional<std::uint8_t>, contact::kSlotCount> model{};
  KeySettings keys;
};

// One pair of materials as the kernel uses it.
struct ContactParams {
  contact::ModelChoice model{};  // the pair's models
  contact::ModelChoice runs{};   // what the contact kernel runs: the model, or the slot's `none`
                                 // where it would transmit nothing (mu_t = 0, mu_r = 0)
  contact::AllParams params;
  template <class M>
  [[nodiscard]] const typename M::Params& get() const { return std::get<typename M::Params>(params); }
  [[nodiscard]] bool bonded() const { return model[contact::kBond] != 0; }
};

struct PairTable {
  std::size_t n = 0;
  std::vector<ContactParams> params;  // row-major n x n, symmetric
  [[nodiscard]] const ContactParams& operator()(std::size_t a, std::size_t b) const {
    return params[a * n + b];
  }
  // every key's value for pair (a, b) after mixing and pair entries, in all_keys() order (for
  // output: the kernel reads the models' parameters)
  std::vector<double> keys;
  [[nodiscard]] double key(std::size_t a, std::size_t b, std::size_t k) const {
    return keys[(a * n + b) * contact::all_keys().size() + k];
  }
};

// Throws SceneError for a pair of materials present in the scene (`present`, by material id;
// empty: all) whose models cannot meet: two materials of different normal or tangential models
// without a pair entry choosing one, Mindlin without Hertz, a bond that is not linear. Such a
// pair with an absent material is left at zero parameters: no particle can use it.
PairTable resolve_pairs(const std::vector<Material>& materials,
                        const std::vector<PairOverride>& overrides, const std::vector<bool>& present = {});

// Every key's value for a material as the models read it (defaults applied), in all_keys() order.
std::vector<double> resolved_keys(const Material& m);

}  // namespace dssi
