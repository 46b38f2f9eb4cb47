#pragma once
// The scene file's `materials:` and `pairs:` sections. The keys a material may give are those of
// the contact models it chooses (engine/contact/registry.hpp): nothing here names a model's
// parameter, so a new model's keys are read, checked and documented without a line here.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/scene.hpp"
#include "runner/quantity.hpp"
#include "runner/yaml_reader.hpp"

namespace dssi::runner {

// Appends the materials to scene.materials and their ids to `ids`; keys that the chosen models
// do not use go to `warnings`.
void read_materials(YamlReader& in, const YAML::Node& materials, Scene& scene, NameIds& ids,
                    std::vector<std::string>& warnings);
void read_pairs(YamlReader& in, const YAML::Node& pairs, Scene& scene, const NameIds& ids,
                std::vector<std::string>& warnings);

}  // namespace dssi::runner
