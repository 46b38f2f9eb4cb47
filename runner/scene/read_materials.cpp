#include "runner/scene/read_materials.hpp"

#include <fmt/format.h>

#include <vector>

#include "engine/contact/registry.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;
using namespace dssi::contact;

// Keys a material (or a pair entry) map may hold: its own, the slots' model choices, and every
// model's parameters (whether they suit the chosen models is checked after).
std::vector<std::string_view> allowed_keys(std::string_view own) {
  std::vector<std::string_view> out = {own};
  for (auto k : kSlotKeys) out.push_back(k);
  for (const Key& k : all_keys()) out.push_back(k.name);
  return out;
}

// "tangential: linear, mindlin" style list of the models that declare a key.
std::string owners_of(std::string_view key) {
  std::string out;
  for (std::size_t s = 0; s < kSlotCount; ++s)
    for (const auto& m : slots()[s].models)
      for (const Key& k : m.keys)
        if (k.name == key) out += (out.empty() ? "" : " or ") + fmt::format("{}: {}", kSlotKeys[s], m.name);
  return out;
}

bool model_has_key(const ModelChoice& models, std::string_view key) {
  for (std::size_t s = 0; s < kSlotCount; ++s)
    for (const Key& k : slots()[s].models[models[s]].keys)
      if (k.name == key) return true;
  return false;
}

struct Entry {
  std::array<std::optional<std::uint8_t>, kSlotCount> model{};
  KeySettings keys;
};

// The model choices and key values of a material or pair-entry map.
Entry read_entry(YamlReader& in, const Node& m, const std::string& path) {
  Entry e;
  for (std::size_t s = 0; s < kSlotCount; ++s) {
    const Slot slot = static_cast<Slot>(s);
    if (slot == kBond) {  // `bonded: true` chooses the bond model
      if (auto b = in.boolean(m, path, "bonded")) e.model[s] = *b ? std::uint8_t{1} : std::uint8_t{0};
      continue;
    }
    const std::string key(kSlotKeys[s]);
    if (auto name = in.text(m, path, key.c_str())) {
      if (auto id = model_index(slot, *name)) {
        e.model[s] = *id;
      } else {
        const auto& models = slots()[s].models;
        std::string names;
        for (std::size_t k = 0; k < models.size(); ++k)
          names += (k == 0 ? "" : k + 1 == models.size() ? " or " : ", ") + std::string(models[k].name);
        in.error(m[key], join(path, key), "expected " + names + ", got '" + *name + "'");
      }
    }
  }
  for (const Key& k : all_keys()) {
    const std::string key(k.name);
    auto v = in.number(m, path, key.c_str());
    if (!v) continue;
    if (!in_range(k.range, *v)) in.error(m[key], join(path, key), range_text(k.range));
    e.keys.set(k.name, *v);
  }
  return e;
}

// A key of a model that is not chosen is kept but unused: a matrix may switch the model by an
// axis and leave the other model's keys in the base scene. Each one is reported as a warning
// (run.log, summary.json), so that what ran is plain.
void warn_unused_keys(const Node& m, const std::string& path, const ModelChoice& models,
                      std::vector<std::string>& warnings, const ModelChoice* other = nullptr) {
  for (const Key& k : all_keys()) {
    const std::string key(k.name);
    if (!m[key] || model_has_key(models, k.name) || (other && model_has_key(*other, k.name))) continue;
    warnings.push_back(fmt::format("{}: is a key of {}, which this {} does not use: ignored", join(path, key),
                                   owners_of(k.name), other ? "pair" : "material"));
  }
}

}  // namespace

void read_materials(YamlReader& in, const Node& mats, Scene& scene, NameIds& ids, std::vector<std::string>& warnings) {
  if (!mats) {
    in.error(mats, "materials", "missing (at least one material is required)");
    return;
  }
  if (!mats.IsMap()) {  // keys are material names, free to choose
    in.error(mats, "materials", "expected a map from material names to their parameters");
    return;
  }
  const auto allowed = allowed_keys("density");
  for (const auto& kv : mats) {
    const std::string name = kv.first.as<std::string>();
    const std::string path = "materials." + name;
    const Node m = kv.second;
    in.remember(path, kv.first);
    if (!in.check_map(m, path, allowed)) continue;
    Material mat;
    mat.name = name;
    mat.density = in.positive_number(m, path, "density");
    Entry e = read_entry(in, m, path);
    for (std::size_t s = 0; s < kSlotCount; ++s)
      if (e.model[s]) mat.model[s] = *e.model[s];
    mat.keys = std::move(e.keys);
    warn_unused_keys(m, path, mat.model, warnings);
    for (std::size_t s = 0; s < kSlotCount; ++s)
      for (const Key& k : slots()[s].models[mat.model[s]].keys)
        if (k.required && !m[std::string(k.name)])
          in.error(m, join(path, std::string(k.name)),
                   fmt::format("missing ({}: {} needs it: {})", kSlotKeys[s], slots()[s].models[mat.model[s]].name, k.doc));
    ids[name] = static_cast<std::uint16_t>(scene.materials.size());
    scene.materials.push_back(std::move(mat));
  }
}

void read_pairs(YamlReader& in, const Node& pairs, Scene& scene, const NameIds& ids, std::vector<std::string>& warnings) {
  if (!pairs.IsSequence()) {
    in.error(pairs, "pairs", "expected a list of pair entries");
    return;
  }
  const auto allowed = allowed_keys("materials");
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Node e = pairs[k];
    const std::string path = "pairs[" + std::to_string(k) + "]";
    in.remember(path, e);
    if (!in.check_map(e, path, allowed)) continue;
    const Node names = e["materials"];
    if (!names || !names.IsSequence() || names.size() != 2) {
      in.error(names ? names : e, join(path, "materials"), "expected two material names [a, b]");
      continue;
    }
    PairOverride o;
    bool ok = true;
    for (int side = 0; side < 2; ++side) {
      const std::string nm = names[side].as<std::string>();
      auto it = ids.find(nm);
      if (it == ids.end()) {
        in.error(names[side], join(path, "materials"), "no material named '" + nm + "'");
        ok = false;
      } else {
        (side == 0 ? o.a : o.b) = it->second;
      }
    }
    Entry entry = read_entry(in, e, path);
    o.model = entry.model;
    o.keys = std::move(entry.keys);
    if (!ok) continue;
    // a key is used if the entry's models or either material's use it
    ModelChoice a = scene.materials[o.a].model, b = scene.materials[o.b].model;
    for (std::size_t s = 0; s < kSlotCount; ++s)
      if (o.model[s]) a[s] = b[s] = *o.model[s];
    warn_unused_keys(e, path, a, warnings, &b);
    scene.pairs.push_back(std::move(o));
  }
}

}  // namespace dssi::runner
