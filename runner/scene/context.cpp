#include "runner/scene/context.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "runner/quantity.hpp"

namespace dssi::runner {

using YAML::Node;

std::optional<std::uint16_t> SectionReader::named(const Node& map, const std::string& path, const char* key,
                                                  const NameIds& ids, const char* what) {
  auto name = in_.text(map, path, key, true);
  if (!name) return std::nullopt;
  auto it = ids.find(*name);
  if (it == ids.end()) {
    in_.error(map[key], join(path, key), std::string("no ") + what + " named '" + *name + "'");
    return std::nullopt;
  }
  return it->second;
}

std::optional<std::uint16_t> SectionReader::material_id(const Node& map, const std::string& path, const char* key) {
  return named(map, path, key, material_ids_, "material");
}

std::optional<std::uint16_t> SectionReader::named_group(const Node& map, const std::string& path, const char* key) {
  return named(map, path, key, group_ids_, "particle group");
}

std::uint16_t SectionReader::group_id(const std::string& name) {
  auto it = group_ids_.find(name);
  if (it != group_ids_.end()) return it->second;
  const auto id = static_cast<std::uint16_t>(spec_.scene.groups.size());
  spec_.scene.groups.push_back(name);
  group_ids_[name] = id;
  return id;
}

void SectionReader::quantity(const std::string& name, const Node& at, const std::string& path) {
  std::string why;
  if (auto q = parse_quantity(name, group_ids_, spec_.scene.particles.size(), why, spec_.scene.walls, spec_.scene.periodic)) {
    spec_.quantities.push_back(*q);
    if (q->kind == Quantity::Kind::energy) spec_.scene.energy = true;  // the ledger is kept only when read
  } else {
    in_.error(at, path, why);
  }
}

std::optional<std::size_t> SectionReader::column(const Node& map, const std::string& path, const char* key) {
  auto name = in_.text(map, path, key, true);
  if (!name) return std::nullopt;
  for (std::size_t k = 0; k < spec_.quantities.size(); ++k)
    if (spec_.quantities[k].column == *name) return k;
  const std::size_t before = spec_.quantities.size();
  quantity(*name, map[key], join(path, key));
  if (spec_.quantities.size() == before) return std::nullopt;
  return before;
}

double SectionReader::time_in_run(const Node& map, const std::string& path, const char* key) {
  const double t = in_.number(map, path, key, true).value_or(0);
  const double end = static_cast<double>(spec_.steps) * spec_.scene.dt;
  // a duration that is not a whole number of steps ends up to half a step short of itself
  if (t < 0 || t > end + 0.5 * spec_.scene.dt)
    in_.error(map[key], join(path, key), fmt::format("must lie within the run, 0 to {} s", end));
  return std::min(t, end);
}

std::optional<std::size_t> SectionReader::windowed(const Node& n, const std::string& p, double& from, double& to) {
  const auto c = column(n, p, "quantity");
  from = time_in_run(n, p, "from");
  to = time_in_run(n, p, "to");
  return c;
}

TimeFunction SectionReader::time_function(const Node& n, const std::string& path) {
  TimeFunction f;
  if (n.IsScalar()) {
    if (auto v = in_.as_number(n, path)) f.terms.push_back({TimeTerm::Kind::constant, *v});
    return f;
  }
  if (n.IsSequence()) {
    for (std::size_t k = 0; k < n.size(); ++k) {
      const TimeFunction part = time_function(n[k], path + "[" + std::to_string(k) + "]");
      f.terms.insert(f.terms.end(), part.terms.begin(), part.terms.end());
    }
    return f;
  }
  if (!n.IsMap() || n.size() != 1) {
    in_.error(n, path, "expected a number, {constant: v}, {ramp: {...}}, {sine: {...}} or a list of them");
    return f;
  }
  const std::string kind = n.begin()->first.as<std::string>();
  const Node a = n.begin()->second;
  const std::string p = path + "." + kind;
  if (kind == "constant") {
    if (auto v = in_.as_number(a, p)) f.terms.push_back({TimeTerm::Kind::constant, *v});
  } else if (kind == "ramp") {
    if (!in_.check_map(a, p, {"t0", "t1", "from", "to"})) return f;
    TimeTerm r{TimeTerm::Kind::ramp};
    r.t0 = in_.number(a, p, "t0", true).value_or(0);
    r.t1 = in_.number(a, p, "t1", true).value_or(1);
    if (r.t1 <= r.t0) in_.error(a["t1"], join(p, "t1"), "must be after t0");
    const double from = in_.number(a, p, "from").value_or(0);
    r.value = in_.number(a, p, "to", true).value_or(0) - from;
    if (from != 0) f.terms.push_back({TimeTerm::Kind::constant, from});
    f.terms.push_back(r);
  } else if (kind == "sine") {
    if (!in_.check_map(a, p, {"amplitude", "frequency", "phase", "start", "end"})) return f;
    TimeTerm s{TimeTerm::Kind::sine};
    s.amplitude = in_.number(a, p, "amplitude", true).value_or(0);
    s.frequency = in_.non_negative_number(a, p, "frequency");
    s.phase = in_.number(a, p, "phase").value_or(0);
    s.t0 = in_.number(a, p, "start").value_or(0);
    s.end = in_.number(a, p, "end").value_or(-1);
    f.terms.push_back(s);
  } else {
    in_.error(n.begin()->first, path, "unknown function '" + kind + "' (constant, ramp, sine)");
  }
  return f;
}

}  // namespace dssi::runner
