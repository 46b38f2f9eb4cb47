#pragma once
// Validated reading of YAML scene files. Every problem is collected with its file, line, column
// and key path ("scene.yaml:12:7: materials.soil.k_n: expected a number, got 'abc'"), so one run
// reports all of them, and nothing runs until the whole file is valid.
#include <yaml-cpp/yaml.h>

#include <array>
#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dssi::runner {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  // Loads a file; syntax errors are reported and an invalid node returned.
  YAML::Node load();
  // Parses `text` as if it were the file (for scenes made in memory, such as a matrix's jobs).
  YAML::Node load_text(const std::string& text);

  void error(const YAML::Node& at, const std::string& path, const std::string& message);
  [[nodiscard]] bool ok() const { return errors_.empty(); }
  [[nodiscard]] const std::vector<std::string>& errors() const { return errors_; }
  // Throws InputError listing every error, if any.
  void throw_if_errors() const;

  // Reports keys of map `n` that are not in `allowed`; returns false if `n` is not a map.
  bool check_map(const YAML::Node& n, const std::string& path,
                 std::initializer_list<std::string_view> allowed);
  bool check_map(const YAML::Node& n, const std::string& path, std::span<const std::string_view> allowed);

  // Scalars. A missing optional key gives std::nullopt; a missing required key is an error.
  std::optional<double> number(const YAML::Node& map, const std::string& path, const char* key,
                               bool required = false);
  std::optional<long long> integer(const YAML::Node& map, const std::string& path, const char* key,
                                   bool required = false);
  std::optional<bool> boolean(const YAML::Node& map, const std::string& path, const char* key);
  std::optional<std::string> text(const YAML::Node& map, const std::string& path, const char* key,
                                  bool required = false);
  std::optional<std::array<double, 2>> vec2(const YAML::Node& map, const std::string& path,
                                            const char* key, bool required = false);

  // Conversions of a node itself (for list items).
  std::optional<double> as_number(const YAML::Node& n, const std::string& path);

  // Constraints; return the value unchanged, reporting when it breaks the rule.
  double positive(const YAML::Node& map, const std::string& path, const char* key, double v);
  double non_negative(const YAML::Node& map, const std::string& path, const char* key, double v);
  // The number at `key`, checked: `fallback` when the key is absent, an error when there is none.
  double positive_number(const YAML::Node& map, const std::string& path, const char* key,
                         std::optional<double> fallback = std::nullopt);
  double non_negative_number(const YAML::Node& map, const std::string& path, const char* key,
                             std::optional<double> fallback = std::nullopt);

  [[nodiscard]] const std::string& file() const { return file_; }
  // "file:line:col" of every key of every map checked so far, by its path ("materials.soil.k_n")
  [[nodiscard]] const std::map<std::string, std::string>& locations() const { return locations_; }
  [[nodiscard]] std::string location(const YAML::Node& n) const;
  // Records the location of a key that no checked map holds (a material's free name).
  void remember(const std::string& path, const YAML::Node& at) { locations_[path] = location(at); }

 private:
  std::string file_;
  std::map<std::string, std::string> locations_;
  std::vector<std::string> errors_;
};

inline std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

}  // namespace dssi::runner
