#include "runner/matrix/yaml_path.hpp"
#include "runner/text_number.hpp"

#include <fmt/format.h>

#include <cctype>
#include <stdexcept>

namespace dssi::runner::matrix {

Path parse_path(const std::string& text) {
  Path p;
  std::size_t i = 0;
  auto bad = [&](const std::string& why) {
    throw std::invalid_argument("malformed key path '" + text + "': " + why);
  };
  auto index = [&](const std::string& digits) {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
      bad("'" + digits + "' is not a list index");
    p.emplace_back(static_cast<std::size_t>(std::stoull(digits)));
  };
  if (text.empty()) bad("empty");
  while (i < text.size()) {
    if (text[i] == '[') {
      const auto close = text.find(']', i);
      if (close == std::string::npos) bad("'[' without ']'");
      index(text.substr(i + 1, close - i - 1));
      i = close + 1;
      if (i < text.size() && text[i] == '.') ++i;
      continue;
    }
    const auto end = text.find_first_of(".[", i);
    const std::string part = text.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (part.empty()) bad("empty component");
    if (std::isdigit(static_cast<unsigned char>(part[0]))) index(part);
    else p.emplace_back(part);
    if (end == std::string::npos) break;
    i = text[end] == '.' ? end + 1 : end;
    if (text[end] == '.' && i == text.size()) bad("ends with '.'");
  }
  return p;
}

std::string to_string(const Path& p) {
  std::string s;
  for (const auto& part : p) {
    if (const auto* k = std::get_if<std::string>(&part)) s += (s.empty() ? "" : ".") + *k;
    else s += "[" + std::to_string(std::get<std::size_t>(part)) + "]";
  }
  return s;
}

YAML::Node find(const YAML::Node& root, const Path& p) {
  YAML::Node cur;
  cur.reset(root);
  for (const auto& part : p) {
    const YAML::Node& c = cur;  // const access creates nothing
    YAML::Node next;
    if (const auto* k = std::get_if<std::string>(&part)) {
      if (!c.IsMap() || !c[*k]) return YAML::Node(YAML::NodeType::Undefined);
      next = c[*k];
    } else {
      const auto i = std::get<std::size_t>(part);
      if (!c.IsSequence() || i >= c.size()) return YAML::Node(YAML::NodeType::Undefined);
      next = c[i];
    }
    cur.reset(next);
  }
  return cur;
}

std::string assign(YAML::Node& root, const Path& p, const YAML::Node& value) {
  if (p.empty()) return "empty path";
  const Path parent_path(p.begin(), p.end() - 1);
  YAML::Node parent = find(root, parent_path);
  if (!parent.IsDefined())
    return "'" + to_string(parent_path) + "' does not exist in the scene";
  const auto& last = p.back();
  if (const auto* k = std::get_if<std::string>(&last)) {
    if (!parent.IsMap()) return "'" + to_string(parent_path) + "' is not a map of keys";
    if (value.IsNull()) parent.remove(*k);  // null removes a key (vtk: ~ turns output off)
    else parent[*k] = YAML::Clone(value);
  } else {
    const auto i = std::get<std::size_t>(last);
    if (!parent.IsSequence()) return "'" + to_string(parent_path) + "' is not a list";
    if (i >= parent.size())
      return fmt::format("'{}' has {} entries, no index {}", to_string(parent_path), parent.size(), i);
    parent[i] = YAML::Clone(value);
  }
  return {};
}

std::string shortest(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::string s = fmt::format("{:.{}g}", v, digits);
    if (parse_number(s) == v) return s;
  }
  return fmt::format("{}", v);
}

}  // namespace dssi::runner::matrix
