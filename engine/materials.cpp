#include "engine/materials.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dssi {

using contact::all_keys;
using contact::KeyValues;

void KeySettings::set(std::string_view key, double value) {
  const std::size_t k = contact::key_index(key);
  if (k == all_keys().size()) throw std::invalid_argument("no contact model has a key '" + std::string(key) + "'");
  values_.resize(all_keys().size());
  values_[k] = value;
}

std::optional<double> KeySettings::get(std::string_view key) const {
  const std::size_t k = contact::key_index(key);
  return k < values_.size() ? values_[k] : std::nullopt;
}

std::vector<double> resolved_keys(const Material& m) {
  const auto& keys = all_keys();
  std::vector<double> out(keys.size());
  const auto& given = m.keys.values();
  auto value = [&](std::size_t k) { return k < given.size() ? given[k] : std::nullopt; };
  for (std::size_t k = 0; k < keys.size(); ++k) out[k] = value(k).value_or(keys[k].fallback);
  // a default that is another key's value (k_roll = k_t) reads that key once it is resolved
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (!value(k) && !keys[k].fallback_key.empty()) out[k] = out[contact::key_index(keys[k].fallback_key)];
  return out;
}

namespace {

double lookup(const double* values, std::string_view key) {
  const std::size_t k = contact::key_index(key);
  if (k == all_keys().size()) throw std::logic_error("a model reads an unregistered key '" + std::string(key) + "'");
  return values[k];
}

std::string model_name(contact::Slot slot, std::uint8_t m) {
  return std::string(contact::slots()[slot].models[m].name);
}

// The pair's model in each slot, from its two materials.
contact::ModelChoice mix_models(const Material& a, const Material& b) {
  using namespace contact;
  ModelChoice m{};
  for (Slot s : {kNormal, kTangential}) {
    if (a.model[s] != b.model[s])
      throw SceneError("materials " + a.name + " (" + model_name(s, a.model[s]) + ") and " + b.name + " (" +
                           model_name(s, b.model[s]) + ") have different " + std::string(kSlotKeys[s]) +
                           " models: give a pairs: entry for them that chooses one",
                       "materials." + b.name + "." + std::string(kSlotKeys[s]));
    m[s] = a.model[s];
  }
  // Rolling: none when either has none; EPSD only when both ask for it; else the constant torque.
  constexpr auto none = IndexOf<RollingModels, NoRolling>::value;
  constexpr auto epsd = IndexOf<RollingModels, EpsdRolling>::value;
  constexpr auto constant = IndexOf<RollingModels, ConstantRolling>::value;
  m[kRolling] = a.model[kRolling] == none || b.model[kRolling] == none ? none
                : a.model[kRolling] == epsd && b.model[kRolling] == epsd ? epsd
                                                                         : constant;
  // bonds form only between two bonded materials
  m[kBond] = a.model[kBond] != 0 && b.model[kBond] != 0 ? a.model[kBond] : 0;
  return m;
}

void check_requirements(const contact::ModelChoice& m, const std::string& pair, const std::string& where) {
  using namespace contact;
  for (Slot s : {kTangential, kBond}) {
    const auto& info = slots()[s].models[m[s]];
    if (!info.requires_normal.empty() && slots()[kNormal].models[m[kNormal]].name != info.requires_normal)
      throw SceneError(pair + ": " + std::string(kSlotKeys[s]) + " " + std::string(info.name) + " needs normal: " +
                           std::string(info.requires_normal) + ", not " + model_name(kNormal, m[kNormal]),
                       where + "." + std::string(kSlotKeys[s]));
  }
  if (m[kBond] != 0 && m[kTangential] == IndexOf<TangentialModels, MindlinTangential>::value)
    throw SceneError(pair + ": a bond runs the linear tangential spring, not mindlin", where + ".tangential");
}

// Makes the parameters of every model the pair uses; `runs` drops to a slot's `none` (index 0)
// where the model would transmit nothing.
template <class List, class... Ms>
void make_slot(contact::ModelList<Ms...>, contact::Slot slot, ContactParams& p, const KeyValues& pair,
               const KeyValues& a, const KeyValues& b) {
  std::uint8_t k = 0;
  auto one = [&]<class M>() {
    if (p.model[slot] == k) {
      auto& params = std::get<typename M::Params>(p.params);
      params = M::make(pair, a, b);
      bool active = true;
      if constexpr (requires { M::active(params); }) active = M::active(params);
      p.runs[slot] = active ? k : 0;
    }
    ++k;
  };
  (one.template operator()<Ms>(), ...);
}

}  // namespace

PairTable resolve_pairs(const std::vector<Material>& materials,
                        const std::vector<PairOverride>& overrides, const std::vector<bool>& present) {
  using namespace contact;
  const auto& keys = all_keys();
  PairTable t;
  t.n = materials.size();
  t.params.resize(t.n * t.n);
  t.keys.resize(t.n * t.n * keys.size());
  std::vector<std::vector<double>> values(t.n);
  for (std::size_t a = 0; a < t.n; ++a) values[a] = resolved_keys(materials[a]);
  auto resolve = [&](std::size_t a, std::size_t b, const PairOverride* o) {
    const Material &ma = materials[a], &mb = materials[b];
    const std::string pair = "pair " + ma.name + "-" + mb.name;
    ContactParams p;
    std::vector<double> mixed(keys.size());
    if (o) {
      for (std::size_t s = 0; s < kSlotCount; ++s)
        p.model[s] = o->model[s] ? *o->model[s] : 0;
      // models the entry leaves open come from the materials (and must then agree)
      if (std::any_of(o->model.begin(), o->model.end(), [](const auto& m) { return !m; })) {
        Material a2 = ma, b2 = mb;
        for (std::size_t s = 0; s < kSlotCount; ++s)
          if (o->model[s]) a2.model[s] = b2.model[s] = *o->model[s];
        const ModelChoice mixed_models = mix_models(a2, b2);
        for (std::size_t s = 0; s < kSlotCount; ++s)
          if (!o->model[s]) p.model[s] = mixed_models[s];
      }
    } else {
      p.model = mix_models(ma, mb);
    }
    // the key a message about this pair points at: its entry, or the second material
    const std::string where = o ? "pairs" : "materials." + mb.name;
    check_requirements(p.model, pair, where);
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const auto& given = o ? o->keys.values() : std::vector<std::optional<double>>{};
      if (k < given.size() && given[k]) {
        if (keys[k].mix == Mix::material_only)
          throw SceneError(pair + ": " + std::string(keys[k].name) + " is a property of a material, not of a pair", "pairs");
        mixed[k] = pair_value(keys[k].mix, *given[k]);
      } else {
        mixed[k] = combine(keys[k].mix, values[a][k], values[b][k]);
      }
    }
    // a material's own property (Young's modulus) must come from both materials
    for (std::size_t s = 0; s < kSlotCount; ++s)
      for (const Key& k : slots()[s].models[p.model[s]].keys)
        for (const Material* m : {&ma, &mb})
          if (k.required && k.mix == Mix::material_only && !m->keys.get(k.name))
            throw SceneError(pair + ": " + std::string(kSlotKeys[s]) + " " + model_name(static_cast<Slot>(s), p.model[s]) +
                                 " needs " + std::string(k.name) + " of " + m->name,
                             "materials." + m->name);
    const KeyValues pv(mixed.data(), lookup), av(values[a].data(), lookup), bv(values[b].data(), lookup);
    make_slot<NormalModels>(NormalModels{}, kNormal, p, pv, av, bv);
    make_slot<TangentialModels>(TangentialModels{}, kTangential, p, pv, av, bv);
    make_slot<RollingModels>(RollingModels{}, kRolling, p, pv, av, bv);
    make_slot<BondModels>(BondModels{}, kBond, p, pv, av, bv);
    t.params[a * t.n + b] = p;
    t.params[b * t.n + a] = p;
    std::copy(mixed.begin(), mixed.end(), t.keys.begin() + static_cast<std::ptrdiff_t>((a * t.n + b) * keys.size()));
    std::copy(mixed.begin(), mixed.end(), t.keys.begin() + static_cast<std::ptrdiff_t>((b * t.n + a) * keys.size()));
  };
  for (std::size_t a = 0; a < t.n; ++a)
    for (std::size_t b = a; b < t.n; ++b) {
      // entries for the same pair apply in order, a later one overriding what it gives again
      PairOverride merged;
      bool any = false;
      for (const auto& e : overrides) {
        if (!((e.a == a && e.b == b) || (e.a == b && e.b == a))) continue;
        any = true;
        for (std::size_t s = 0; s < kSlotCount; ++s)
          if (e.model[s]) merged.model[s] = e.model[s];
        for (std::size_t k = 0; k < e.keys.values().size(); ++k)
          if (e.keys.values()[k]) merged.keys.set(keys[k].name, *e.keys.values()[k]);
      }
      try {
        resolve(a, b, any ? &merged : nullptr);
      } catch (const SceneError&) {
        // a pair whose models cannot meet matters only if both materials are in the scene
        if (present.empty() || (present[a] && present[b])) throw;
      }
    }
  return t;
}

}  // namespace dssi
