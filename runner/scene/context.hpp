#pragma once
// What the readers of a scene file's sections share: the YAML reader with its collected errors,
// the run spec being filled, and the names given so far. Each section's reader is a
// SectionReader over the one context, so that a section reads like one class of its own.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "runner/scene_file.hpp"
#include "runner/yaml_reader.hpp"

namespace dssi::runner {

struct SceneContext {
  explicit SceneContext(const std::string& path) : in(path) { spec.source = path; }
  YamlReader in;
  RunSpec spec;
  NameIds material_ids, group_ids;
  bool state_loaded = false;  // one state: entry per scene
};

class SectionReader {
 public:
  explicit SectionReader(SceneContext& cx)
      : in_(cx.in), spec_(cx.spec), material_ids_(cx.material_ids), group_ids_(cx.group_ids),
        state_loaded_(cx.state_loaded) {}

  [[nodiscard]] YamlReader& in() { return in_; }
  [[nodiscard]] const RunSpec& spec() const { return spec_; }
  std::string location(const YAML::Node& n) const { return in_.location(n); }

  // The id of the material or group that `key` names; an unknown name is an error.
  std::optional<std::uint16_t> named(const YAML::Node& map, const std::string& path, const char* key,
                                     const NameIds& ids, const char* what);
  std::optional<std::uint16_t> material_id(const YAML::Node& map, const std::string& path, const char* key);
  std::optional<std::uint16_t> named_group(const YAML::Node& map, const std::string& path, const char* key);
  // The id of group `name`, made when it is new.
  std::uint16_t group_id(const std::string& name);

  // Records quantity `name` (runner/quantity.hpp), reporting a bad one at `at`.
  void quantity(const std::string& name, const YAML::Node& at, const std::string& path);
  // Index of the recorded quantity `key` names, recording it if the record list lacks it.
  std::optional<std::size_t> column(const YAML::Node& map, const std::string& path, const char* key);
  // A function of time: a number, {constant: v}, {ramp: {t0, t1, from, to}},
  // {sine: {amplitude, frequency, phase, start, end}}, or a list of them (summed).
  TimeFunction time_function(const YAML::Node& n, const std::string& path);
  // A time within the run (after `duration` is read).
  double time_in_run(const YAML::Node& map, const std::string& path, const char* key);
  // The recorded quantity an analysis reads and its time window [from, to].
  std::optional<std::size_t> windowed(const YAML::Node& n, const std::string& p, double& from, double& to);

 protected:
  YamlReader& in_;
  RunSpec& spec_;
  NameIds& material_ids_;
  NameIds& group_ids_;
  bool& state_loaded_;
};

}  // namespace dssi::runner
