#include "engine/contact/registry.hpp"

#include <stdexcept>
#include <string>

namespace dssi::contact {
namespace {

template <class M>
ModelInfo info_of() {
  ModelInfo m{M::name, M::summary, std::span<const Key>(M::keys), {}};
  if constexpr (requires { M::requires_normal; }) m.requires_normal = M::requires_normal;
  return m;
}

template <class... Ms>
SlotInfo slot_of(std::string_view key, ModelList<Ms...>) {
  return {key, {info_of<Ms>()...}};
}

bool same_key(const Key& a, const Key& b) {
  return a.fallback == b.fallback && a.required == b.required && a.fallback_key == b.fallback_key &&
         a.mix == b.mix && a.range == b.range;
}

}  // namespace

const std::array<SlotInfo, kSlotCount>& slots() {
  static const std::array<SlotInfo, kSlotCount> s = {
      slot_of(kSlotKeys[kNormal], NormalModels{}), slot_of(kSlotKeys[kTangential], TangentialModels{}),
      slot_of(kSlotKeys[kRolling], RollingModels{}), slot_of(kSlotKeys[kBond], BondModels{})};
  return s;
}

const std::vector<Key>& all_keys() {
  static const std::vector<Key> keys = [] {
    std::vector<Key> out;
    for (const auto& slot : slots())
      for (const auto& model : slot.models)
        for (const Key& k : model.keys) {
          bool seen = false;
          for (const Key& o : out)
            if (o.name == k.name) {
              // one name, one meaning: two models that share a key must describe it alike
              if (!same_key(o, k)) throw std::logic_error("contact key '" + std::string(k.name) + "' is described twice, differently");
              seen = true;
            }
          if (!seen) out.push_back(k);
        }
    return out;
  }();
  return keys;
}

std::size_t key_index(std::string_view name) {
  const auto& keys = all_keys();
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k].name == name) return k;
  return keys.size();
}

std::optional<std::uint8_t> model_index(Slot slot, std::string_view name) {
  const auto& models = slots()[slot].models;
  for (std::size_t m = 0; m < models.size(); ++m)
    if (models[m].name == name) return static_cast<std::uint8_t>(m);
  return std::nullopt;
}

}  // namespace dssi::contact
