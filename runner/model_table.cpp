#include "runner/model_table.hpp"

#include <fmt/format.h>

#include "engine/contact/registry.hpp"

namespace dssi::runner {

std::string contact_model_table() {
  using namespace contact;
  auto mixing = [](Mix m) {
    switch (m) {
      case Mix::harmonic: return "harmonic mean";
      case Mix::minimum: return "smaller";
      case Mix::strength: return "smaller (0 = unbreakable)";
      case Mix::material_only: return "per material";
    }
    return "";
  };
  // a | inside a cell would end it
  auto cell = [](std::string_view text) {
    std::string out;
    for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string out = "| choice | key | default | a pair gets | meaning |\n|---|---|---|---|---|\n";
  for (std::size_t s = 0; s < kSlotCount; ++s) {
    const auto& models = slots()[s].models;
    for (std::size_t m = 0; m < models.size(); ++m) {
      const std::string value = s == kBond ? (m ? "true" : "false") : std::string(models[m].name);
      std::string choice = fmt::format("`{}: {}`{}", kSlotKeys[s], value, m == kDefaultModels[s] ? " (default)" : "");
      if (!models[m].requires_normal.empty()) choice += fmt::format(", with `normal: {}`", models[m].requires_normal);
      if (models[m].keys.empty()) {
        out += fmt::format("| {} | | | | {} |\n", choice, cell(models[m].summary));
        continue;
      }
      bool first = true;
      for (const Key& k : models[m].keys) {
        const std::string def = k.required ? "required" : !k.fallback_key.empty() ? fmt::format("`{}`", k.fallback_key)
                                                                                  : fmt::format("{}", k.fallback);
        out += fmt::format("| {} | `{}` | {} | {} | {} |\n", first ? choice + ": " + cell(models[m].summary) : "",
                           k.name, def, mixing(k.mix), cell(k.doc));
        first = false;
      }
    }
  }
  return out;
}

}  // namespace dssi::runner
