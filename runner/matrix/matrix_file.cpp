#include "runner/matrix/matrix_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "runner/matrix/expression.hpp"
#include "runner/text_number.hpp"
#include "runner/yaml_reader.hpp"

namespace dssi::runner::matrix {
namespace fs = std::filesystem;
using YAML::Node;

bool is_number(const std::string& s) { return parse_number(s).has_value(); }

namespace {

std::string location(const YamlReader& in, const Node& n) {
  if (!n.IsDefined() || n.Mark().is_null()) return in.file();
  return fmt::format("{}:{}:{}", in.file(), n.Mark().line + 1, n.Mark().column + 1);
}

// Generator files (state.file, disks.file) named relative to the scene that names them; a matrix's jobs run elsewhere.
void absolutise_generator_files(Node& scene, const fs::path& dir) {
  const Node particles = scene["particles"];
  if (!particles || !particles.IsSequence()) return;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    Node item = particles[k];
    if (!item.IsMap() || item.size() != 1 || !item.begin()->second.IsMap()) continue;
    Node st = item.begin()->second;  // state.file, disks.file: whichever generator names a file
    if (!st["file"] || !st["file"].IsScalar()) continue;
    const fs::path f = st["file"].Scalar();
    if (f.is_relative()) st["file"] = (dir / f).lexically_normal().string();
  }
}

class MatrixParser {
 public:
  explicit MatrixParser(const std::string& path) : in_(path) {
    spec_.source = fs::absolute(path).lexically_normal();
  }

  MatrixSpec parse() {
    const Node root = in_.load();
    in_.throw_if_errors();
    if (!in_.check_map(root, "", {"name", "description", "scene", "set", "derive", "needs", "axes", "zip", "tables"}))
      in_.throw_if_errors();
    spec_.name = in_.text(root, "", "name").value_or(spec_.source.stem().string());
    parse_axes(root["axes"]);
    parse_zip(root["zip"]);
    if (const Node needs = root["needs"]) parse_needs(needs);
    if (!root["scene"]) in_.error(root, "scene", "missing (the base scene file, or an inline scene)");
    else spec_.main = recipe(root, "");
    order_needs();
    if (root["tables"]) parse_tables(root["tables"]);
    in_.throw_if_errors();
    return std::move(spec_);
  }

 private:
  SceneRecipe recipe(const Node& m, const std::string& path) {
    SceneRecipe r;
    const Node scene = m["scene"];
    const fs::path dir = spec_.source.parent_path();
    if (scene.IsScalar()) {
      r.base_file = (dir / scene.Scalar()).lexically_normal();
      YamlReader base_in(r.base_file.string());
      r.base = base_in.load();
      if (!base_in.ok()) {
        for (const auto& e : base_in.errors()) in_.error(scene, join(path, "scene"), e);
        r.base = Node(YAML::NodeType::Map);
      } else if (!r.base.IsMap()) {
        in_.error(scene, join(path, "scene"), "the base scene is not a map of keys");
        r.base = Node(YAML::NodeType::Map);
      }
      absolutise_generator_files(r.base, r.base_file.parent_path());
    } else if (scene.IsMap()) {
      r.base_file = spec_.source;
      r.base = YAML::Clone(scene);
      absolutise_generator_files(r.base, dir);
    } else {
      in_.error(scene, join(path, "scene"), "expected a scene file name or an inline scene");
      r.base = Node(YAML::NodeType::Map);
    }
    if (const Node set = m["set"]) {
      if (!set.IsMap()) in_.error(set, join(path, "set"), "expected a map of key paths to values");
      else
        for (const auto& kv : set) {
          const std::string key = kv.first.as<std::string>();
          Setting s;
          s.where = location(in_, kv.first);
          if (!path_of(kv.first, join(path, "set"), key, s.path)) continue;
          s.value = kv.second;
          check_fits(r.base, s.path, s.value, kv.first, join(join(path, "set"), key));
          r.set.push_back(std::move(s));
        }
    }
    if (const Node derive = m["derive"]) {
      if (!derive.IsMap()) in_.error(derive, join(path, "derive"), "expected a map of key paths to expressions");
      else
        for (const auto& kv : derive) {
          const std::string key = kv.first.as<std::string>();
          const std::string kp = join(join(path, "derive"), key);
          Setting s;
          s.where = location(in_, kv.first);
          if (!path_of(kv.first, join(path, "derive"), key, s.path)) continue;
          s.name = to_string(s.path);
          if (kv.second.IsScalar()) {
            s.expr = kv.second.Scalar();
          } else if (kv.second.IsMap() && in_.check_map(kv.second, kp, {"expr", "name"})) {
            s.expr = in_.text(kv.second, kp, "expr", true).value_or("0");
            s.name = in_.text(kv.second, kp, "name").value_or(s.name);
          } else {
            in_.error(kv.second, kp, "expected an expression, or {expr: ..., name: ...}");
            continue;
          }
          if (!find(with_set(r), Path(s.path.begin(), s.path.end() - 1)).IsDefined())
            in_.error(kv.first, kp, "'" + to_string(Path(s.path.begin(), s.path.end() - 1)) + "' does not exist in the scene");
          pending_exprs_.push_back({kv.second, kp, s.expr});
          r.derive.push_back(std::move(s));
        }
    }
    return r;
  }

  // The base scene with the recipe's fixed settings: what axes and derived keys change.
  static Node with_set(const SceneRecipe& r) {
    Node n = YAML::Clone(r.base);
    for (const auto& s : r.set) (void)assign(n, s.path, s.value);
    return n;
  }

  bool path_of(const Node& at, const std::string& parent, const std::string& key, Path& out) {
    try {
      out = parse_path(key);
      return true;
    } catch (const std::invalid_argument& e) {
      in_.error(at, join(parent, key), e.what());
      return false;
    }
  }

  // A value must go where the scene has room for it, and be of the kind already there.
  void check_fits(const Node& base, const Path& p, const Node& value, const Node& at,
                  const std::string& key) {
    Node probe = YAML::Clone(base);
    if (const std::string why = assign(probe, p, value); !why.empty()) {
      in_.error(at, key, "unknown key path: " + why);
      return;
    }
    const Node old = find(base, p);
    if (!old.IsDefined() || value.IsNull()) return;  // a new optional key: the scene reader checks it per job
    auto kind = [](const Node& n) {
      if (n.IsMap()) return std::string("a map");
      if (n.IsSequence()) return std::string("a list");
      return is_number(n.Scalar()) ? std::string("a number") : std::string("text");
    };
    const std::string was = kind(old), now = kind(value);
    // a map may become a list (one load becoming a sum of loads); a scalar must stay its kind
    const bool collections = (old.IsMap() || old.IsSequence()) && (value.IsMap() || value.IsSequence());
    if (was != now && !collections)
      in_.error(at, key, fmt::format("type mismatch: the scene has {} at '{}', this gives {}{}", was,
                                     to_string(p), now, value.IsScalar() ? " ('" + value.Scalar() + "')" : ""));
  }

  void parse_axes(const Node& axes) {
    if (!axes) return;  // a matrix of one job (plus its needs) is allowed
    if (!axes.IsMap()) {
      in_.error(axes, "axes", "expected a map of axis names to {path, values | range}");
      return;
    }
    for (const auto& kv : axes) {
      const std::string name = kv.first.as<std::string>();
      const std::string ap = join("axes", name);
      Axis a;
      a.name = name;
      a.where = location(in_, kv.first);
      const Node& d = kv.second;
      if (!in_.check_map(d, ap, {"path", "values", "range"})) continue;
      if (const Node p = d["path"]) {
        Path parsed;
        if (p.IsScalar() && path_of(p, ap, p.Scalar(), parsed)) a.path = parsed;
      }
      if (d["values"] && d["range"]) in_.error(d, ap, "give either values or range, not both");
      const std::size_t errors_before = in_.errors().size();
      if (const Node v = d["values"]) {
        if (!v.IsSequence()) in_.error(v, join(ap, "values"), "expected a list");
        else
          for (const auto& x : v) a.values.push_back(x);
      } else if (const Node r = d["range"]) {
        a.values = range(r, join(ap, "range"));
      } else {
        in_.error(d, ap, "missing values or range");
      }
      // (a range already refused says why it is empty)
      if (a.values.empty() && (d["values"] || d["range"]) && in_.errors().size() == errors_before)
        in_.error(d, ap, "empty axis: no values");
      axis_nodes_.push_back(kv.first);
      spec_.axes.push_back(std::move(a));
    }
  }

  // far beyond any study, and below what the plan's memory (a scene text per job) can hold
  static constexpr double kMaxAxisValues = 1e6;

  std::vector<Node> range(const Node& r, const std::string& rp) {
    std::vector<Node> out;
    if (!in_.check_map(r, rp, {"from", "to", "count", "step", "scale"})) return out;
    const auto from = in_.number(r, rp, "from", true), to = in_.number(r, rp, "to", true);
    const auto count = in_.integer(r, rp, "count");
    const auto step = in_.number(r, rp, "step");
    const std::string scale = in_.text(r, rp, "scale").value_or("linear");
    if (scale != "linear" && scale != "log")
      in_.error(r["scale"], join(rp, "scale"), "expected linear or log, got '" + scale + "'");
    if (!from || !to) return out;
    if (count && step) in_.error(r, rp, "give count or step, not both");
    std::vector<double> v;
    if (step) {
      if (!(*step > 0) || scale == "log") {
        in_.error(r["step"], join(rp, "step"), "must be positive, with a linear scale");
        return out;
      }
      const double n = std::floor((*to - *from) / *step * (1 + 1e-12) + 1e-9);
      if (n + 1 > kMaxAxisValues) {
        in_.error(r["step"], join(rp, "step"), fmt::format("this range has {:.3g} values; an axis takes at most {}", n + 1, kMaxAxisValues));
        return out;
      }
      for (long long i = 0; i <= static_cast<long long>(n); ++i) v.push_back(*from + static_cast<double>(i) * *step);
    } else if (count) {
      if (*count < 1) {
        in_.error(r["count"], join(rp, "count"), "must be at least 1");
        return out;
      }
      if (static_cast<double>(*count) > kMaxAxisValues) {
        in_.error(r["count"], join(rp, "count"), fmt::format("{} values; an axis takes at most {}", *count, kMaxAxisValues));
        return out;
      }
      if (scale == "log" && !(*from > 0 && *to > 0)) {
        in_.error(r, rp, "a log range needs positive from and to");
        return out;
      }
      for (long long i = 0; i < *count; ++i) {
        const double f = *count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(*count - 1);
        v.push_back(scale == "log" ? *from * std::pow(*to / *from, f) : *from + (*to - *from) * f);
      }
      if (*count > 1) v.back() = *to;  // exact end point
    } else {
      in_.error(r, rp, "missing count or step");
    }
    for (double x : v) out.emplace_back(shortest(x));
    return out;
  }

  void parse_zip(const Node& zip) {
    std::vector<int> block_of(spec_.axes.size(), -1);
    if (zip) {
      if (!zip.IsSequence()) in_.error(zip, "zip", "expected a list of lists of axis names");
      else
        for (std::size_t g = 0; g < zip.size(); ++g) {
          const std::string zp = fmt::format("zip[{}]", g);
          const Node group = zip[g];
          if (!group.IsSequence() || group.size() < 2) {
            in_.error(group, zp, "expected a list of two or more axis names");
            continue;
          }
          std::vector<std::size_t> members;
          for (const auto& n : group) {
            const std::string name = n.IsScalar() ? n.Scalar() : "";
            const auto a = axis_index(name);
            if (!a) {
              in_.error(n, zp, "no axis named '" + name + "'");
              continue;
            }
            if (block_of[*a] >= 0) {
              in_.error(n, zp, "axis '" + name + "' is already in a zip group");
              continue;
            }
            if (!members.empty() && spec_.axes[*a].values.size() != spec_.axes[members[0]].values.size())
              in_.error(n, zp, fmt::format("axis '{}' has {} values, '{}' has {}: zipped axes need equal lengths",
                                           name, spec_.axes[*a].values.size(), spec_.axes[members[0]].name,
                                           spec_.axes[members[0]].values.size()));
            block_of[*a] = static_cast<int>(g);
            members.push_back(*a);
          }
          zip_groups_.push_back(members);
        }
    }
    // blocks in the order of their first axis
    std::set<int> emitted;
    for (std::size_t a = 0; a < spec_.axes.size(); ++a) {
      if (block_of[a] < 0) spec_.blocks.push_back({a});
      else if (emitted.insert(block_of[a]).second) spec_.blocks.push_back(zip_groups_[static_cast<std::size_t>(block_of[a])]);
    }
  }

  std::optional<std::size_t> axis_index(const std::string& name) const {
    for (std::size_t a = 0; a < spec_.axes.size(); ++a)
      if (spec_.axes[a].name == name) return a;
    return std::nullopt;
  }

  void parse_needs(const Node& needs) {
    if (!needs.IsMap()) {
      in_.error(needs, "needs", "expected a map of prerequisite names to {scene, set, derive}");
      return;
    }
    for (const auto& kv : needs) {
      const std::string name = kv.first.as<std::string>();
      const std::string np = join("needs", name);
      if (axis_index(name)) in_.error(kv.first, np, "a prerequisite may not share its name with an axis");
      if (!in_.check_map(kv.second, np, {"scene", "set", "derive"})) continue;
      if (!kv.second["scene"]) {
        in_.error(kv.second, join(np, "scene"), "missing (the prerequisite's scene file)");
        continue;
      }
      Need n;
      n.name = name;
      need_nodes_.push_back(kv.first);
      spec_.needs.push_back(std::move(n));
      spec_.needs.back().recipe = recipe(kv.second, np);
    }
  }

  // Expressions may name axes, prerequisites' results (need.result, need.state) and the base
  // scene's own numbers (scene.<key path>). Needs are ordered after the needs they use.
  void order_needs() {
    std::set<std::string> need_names;
    for (const auto& n : spec_.needs) need_names.insert(n.name);
    for (const auto& e : pending_exprs_) {
      try {
        (void)evaluate(e.expr, [&](const std::string& name) -> std::optional<Value> {
          if (axis_index(name)) return 1.0;
          const auto dot = name.find('.');
          if (dot != std::string::npos && need_names.count(name.substr(0, dot))) return 1.0;
          if (name.rfind("scene.", 0) == 0) return 1.0;
          return std::nullopt;
        });
      } catch (const ExpressionError& err) {
        std::string hint;
        if (std::string(err.what()).find("unknown name") != std::string::npos)
          hint = " (names are axes, <prerequisite>.<result>, <prerequisite>.state or scene.<key path>)";
        in_.error(e.at, e.key, std::string(err.what()) + hint);
      }
    }
    // dependencies between needs, from their derive expressions
    for (std::size_t i = 0; i < spec_.needs.size(); ++i) {
      std::set<std::string> uses;
      for (const auto& d : spec_.needs[i].recipe.derive)
        for (const auto& name : names_in(d.expr)) {
          const auto dot = name.find('.');
          if (dot != std::string::npos && need_names.count(name.substr(0, dot))) uses.insert(name.substr(0, dot));
        }
      spec_.needs[i].needs.assign(uses.begin(), uses.end());
    }
    // topological order; a cycle is an error at the first need on it
    std::vector<Need> ordered;
    std::vector<int> state(spec_.needs.size(), 0);  // 0 new, 1 on the stack, 2 done
    std::function<bool(std::size_t, std::vector<std::string>&)> visit = [&](std::size_t i, std::vector<std::string>& chain) {
      if (state[i] == 2) return true;
      chain.push_back(spec_.needs[i].name);
      if (state[i] == 1) {
        std::string c;
        for (const auto& s : chain) c += (c.empty() ? "" : " -> ") + s;
        in_.error(need_nodes_[i], join("needs", spec_.needs[i].name), "prerequisites form a cycle: " + c);
        return false;
      }
      state[i] = 1;
      for (const auto& u : spec_.needs[i].needs)
        for (std::size_t j = 0; j < spec_.needs.size(); ++j)
          if (spec_.needs[j].name == u && !visit(j, chain)) return false;
      state[i] = 2;
      chain.pop_back();
      ordered.push_back(spec_.needs[i]);
      return true;
    };
    for (std::size_t i = 0; i < spec_.needs.size(); ++i) {
      std::vector<std::string> chain;
      if (!visit(i, chain)) return;
    }
    spec_.needs = std::move(ordered);
    // every axis with a path must fit the main scene
    const Node main_scene = with_set(spec_.main);
    for (std::size_t a = 0; a < spec_.axes.size(); ++a) {
      const Axis& ax = spec_.axes[a];
      if (!ax.path) continue;
      for (const auto& v : ax.values) {
        const std::size_t before = in_.errors().size();
        check_fits(main_scene, *ax.path, v, axis_nodes_[a], join(join("axes", ax.name), "path"));
        if (in_.errors().size() > before) break;  // one message per axis
      }
    }
  }

  void parse_tables(const Node& tables) {
    if (!tables.IsSequence()) {
      in_.error(tables, "tables", "expected a list of tables");
      return;
    }
    for (std::size_t k = 0; k < tables.size(); ++k) {
      const Node t = tables[k];
      const std::string tp = fmt::format("tables[{}]", k);
      if (!in_.check_map(t, tp, {"name", "x", "y", "by", "stabilise", "peak"})) continue;
      TableSpec s;
      s.name = in_.text(t, tp, "name", true).value_or("table");
      s.x = in_.text(t, tp, "x", true).value_or("");
      if (!s.x.empty() && !column_known(s.x)) in_.error(t["x"], join(tp, "x"), "no axis, derived value or run figure (particles, steps) named '" + s.x + "'");
      s.y = names(t["y"], join(tp, "y"));
      if (s.y.empty()) in_.error(t, join(tp, "y"), "missing (the result columns to tabulate)");
      s.by = names(t["by"], join(tp, "by"));
      for (const auto& b : s.by)
        if (!column_known(b)) in_.error(t["by"], join(tp, "by"), "no axis or derived value named '" + b + "'");
      if (const Node st = t["stabilise"]) {
        const std::string sp = join(tp, "stabilise");
        if (in_.check_map(st, sp, {"y", "tolerance"})) {
          s.stabilise = in_.text(st, sp, "y", true).value_or("");
          s.tolerance = in_.positive_number(st, sp, "tolerance", 0.02);
        }
      }
      s.peak = in_.text(t, tp, "peak").value_or("");
      spec_.tables.push_back(std::move(s));
    }
  }

  bool column_known(const std::string& c) const {
    if (axis_index(c)) return true;
    if (c == "particles" || c == "steps" || c == "simulated_time") return true;  // a job's run figures
    for (const auto& d : spec_.main.derive)
      if (d.name == c) return true;
    return false;
  }

  std::vector<std::string> names(const Node& n, const std::string& p) {
    std::vector<std::string> out;
    if (!n) return out;
    if (n.IsScalar()) out.push_back(n.Scalar());
    else if (n.IsSequence())
      for (const auto& x : n) {
        if (x.IsScalar()) out.push_back(x.Scalar());
        else in_.error(x, p, "expected a name");
      }
    else in_.error(n, p, "expected a name or a list of names");
    return out;
  }

  struct PendingExpr {
    Node at;
    std::string key, expr;
  };

  YamlReader in_;
  MatrixSpec spec_;
  std::vector<Node> axis_nodes_, need_nodes_;
  std::vector<std::vector<std::size_t>> zip_groups_;
  std::vector<PendingExpr> pending_exprs_;
};

}  // namespace

MatrixSpec load_matrix_file(const std::string& path) { return MatrixParser(path).parse(); }

}  // namespace dssi::runner::matrix
