#include "runner/yaml_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "runner/text_number.hpp"

namespace dssi::runner {

YAML::Node YamlReader::load() {
  std::ifstream in(file_);
  if (!in) {
    errors_.push_back(file_ + ": cannot open the file");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  std::stringstream text;
  text << in.rdbuf();
  return load_text(text.str());
}

namespace {

// yaml-cpp keeps both entries of a key given twice, and a lookup finds the first: the second
// value would be silently ignored. Every map of the document, at any depth, is checked.
void find_duplicate_keys(const YAML::Node& n, const std::string& path, YamlReader& in) {
  if (n.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) continue;
      const std::string key = kv.first.Scalar();
      const auto [it, fresh] = seen.emplace(key, kv.first.Mark());
      if (!fresh)
        in.error(kv.first, join(path, key), fmt::format("duplicate key: it is already given at line {}", it->second.line + 1));
      find_duplicate_keys(kv.second, join(path, key), in);
    }
  } else if (n.IsSequence()) {
    for (std::size_t k = 0; k < n.size(); ++k) find_duplicate_keys(n[k], fmt::format("{}[{}]", path, k), in);
  }
}

}  // namespace

YAML::Node YamlReader::load_text(const std::string& text) {
  try {
    YAML::Node root = YAML::Load(text);
    find_duplicate_keys(root, "", *this);
    return root;
  } catch (const YAML::ParserException& e) {
    errors_.push_back(file_ + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
    return YAML::Node(YAML::NodeType::Undefined);
  }
}

void YamlReader::error(const YAML::Node& at, const std::string& path, const std::string& message) {
  std::string where = file_;
  if (at.IsDefined() && !at.Mark().is_null())
    where = fmt::format("{}:{}:{}", file_, at.Mark().line + 1, at.Mark().column + 1);
  errors_.push_back(fmt::format("{}: {}: {}", where, path.empty() ? "(top level)" : path, message));
}

void YamlReader::throw_if_errors() const {
  if (errors_.empty()) return;
  std::ostringstream s;
  s << errors_.size() << (errors_.size() == 1 ? " error" : " errors") << " in " << file_ << ":";
  for (const auto& e : errors_) s << "\n  " << e;
  throw InputError(s.str());
}

bool YamlReader::check_map(const YAML::Node& n, const std::string& path,
                           std::initializer_list<std::string_view> allowed) {
  return check_map(n, path, std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

bool YamlReader::check_map(const YAML::Node& n, const std::string& path,
                           std::span<const std::string_view> allowed) {
  if (!n.IsMap()) {
    error(n, path, "expected a map of keys");
    return false;
  }
  for (const auto& kv : n) {
    const auto key = kv.first.as<std::string>();
    locations_[join(path, key)] = location(kv.first);
    bool known = false;
    for (auto a : allowed) known |= (a == key);
    if (!known) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      error(kv.first, join(path, key), "unknown key (allowed here: " + list + ")");
    }
  }
  return true;
}

std::string YamlReader::location(const YAML::Node& n) const {
  return file_ + ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
}

std::optional<double> YamlReader::as_number(const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) {
    error(n, path, "expected a number");
    return std::nullopt;
  }
  const std::string s = n.Scalar();
  if (auto v = parse_number(s)) return v;
  error(n, path, "expected a number, got '" + s + "'");
  return std::nullopt;
}

std::optional<double> YamlReader::number(const YAML::Node& map, const std::string& path,
                                         const char* key, bool required) {
  const YAML::Node n = map[key];
  if (!n) {
    if (required) error(map, join(path, key), "missing (a number is required)");
    return std::nullopt;
  }
  return as_number(n, join(path, key));
}

std::optional<long long> YamlReader::integer(const YAML::Node& map, const std::string& path,
                                             const char* key, bool required) {
  const auto v = number(map, path, key, required);
  if (!v) return std::nullopt;
  if (std::floor(*v) != *v) {
    error(map[key], join(path, key), "expected a whole number");
    return std::nullopt;
  }
  return static_cast<long long>(*v);
}

std::optional<bool> YamlReader::boolean(const YAML::Node& map, const std::string& path,
                                        const char* key) {
  const YAML::Node n = map[key];
  if (!n) return std::nullopt;
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  error(n, join(path, key), "expected true or false");
  return std::nullopt;
}

std::optional<std::string> YamlReader::text(const YAML::Node& map, const std::string& path,
                                            const char* key, bool required) {
  const YAML::Node n = map[key];
  if (!n) {
    if (required) error(map, join(path, key), "missing (a name is required)");
    return std::nullopt;
  }
  if (!n.IsScalar()) {
    error(n, join(path, key), "expected a name");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::array<double, 2>> YamlReader::vec2(const YAML::Node& map,
                                                      const std::string& path, const char* key,
                                                      bool required) {
  const YAML::Node n = map[key];
  if (!n) {
    if (required) error(map, join(path, key), "missing (expected [x, y])");
    return std::nullopt;
  }
  if (!n.IsSequence() || n.size() != 2) {
    error(n, join(path, key), "expected two numbers [x, y]");
    return std::nullopt;
  }
  const auto x = as_number(n[0], join(path, key) + "[0]");
  const auto y = as_number(n[1], join(path, key) + "[1]");
  if (!x || !y) return std::nullopt;
  return std::array<double, 2>{*x, *y};
}

double YamlReader::positive(const YAML::Node& map, const std::string& path, const char* key,
                            double v) {
  if (!(v > 0)) error(map[key] ? map[key] : map, join(path, key), "must be positive");
  return v;
}

double YamlReader::non_negative(const YAML::Node& map, const std::string& path, const char* key,
                                double v) {
  if (v < 0) error(map[key] ? map[key] : map, join(path, key), "must not be negative");
  return v;
}

double YamlReader::positive_number(const YAML::Node& map, const std::string& path, const char* key,
                                   std::optional<double> fallback) {
  // a missing required key is reported by number(); the 1 only keeps the check quiet
  return positive(map, path, key, number(map, path, key, !fallback).value_or(fallback.value_or(1)));
}

double YamlReader::non_negative_number(const YAML::Node& map, const std::string& path, const char* key,
                                       std::optional<double> fallback) {
  return non_negative(map, path, key, number(map, path, key, !fallback).value_or(fallback.value_or(0)));
}

}  // namespace dssi::runner
