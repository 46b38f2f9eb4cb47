#include "runner/matrix/matrix_plan.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <set>

#include "runner/json_writer.hpp"
#include "runner/matrix/job_summary.hpp"
#include "runner/scene_file.hpp"
#include "runner/yaml_reader.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner::matrix {
namespace fs = std::filesystem;
using YAML::Node;

fs::path job_dir(const fs::path& out, const std::string& id) { return out / "jobs" / id; }

namespace {

// Thrown by a lookup that meets a prerequisite's result before the prerequisite has run.
struct Waiting {};

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string emit(const Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

Value value_of(const Node& n) {
  if (n.IsScalar()) {
    if (auto v = parse_number(n.Scalar())) return *v;
    return n.Scalar();
  }
  YAML::Emitter e;
  e << YAML::Flow << n;
  return std::string(e.c_str());
}

// `scene.<key path>` in an expression: the scene's scalar there, if any.
std::optional<Value> scene_value(const Node& scene, const Path& p) {
  const Node n = find(scene, p);
  if (n.IsDefined() && n.IsScalar()) return value_of(n);
  return std::nullopt;
}

std::string text_of(const Value& v) {
  if (const double* d = std::get_if<double>(&v)) return shortest(*d);
  return std::get<std::string>(v);
}

Node node_of(const Value& v) { return Node(text_of(v)); }

// Applies `f` to every file a particle generator of the scene names (state.file, disks.file).
template <class F>
void for_each_generator_file(Node& scene, F&& f) {
  Node particles = scene["particles"];
  if (!particles.IsDefined() || !particles.IsSequence()) return;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    Node item = particles[k];
    if (!item.IsMap() || item.size() != 1 || !item.begin()->second.IsMap()) continue;
    Node st = item.begin()->second;  // state.file, disks.file: whichever generator names a file
    if (st["file"] && st["file"].IsScalar()) st["file"] = f(fs::path(st["file"].Scalar())).string();
  }
}

class Planner {
 public:
  explicit Planner(const MatrixSpec& spec) : spec_(spec), dir_(spec.source.parent_path()) {}

  Plan make() {
    Plan plan;
    plan.spec = &spec_;
    std::vector<std::size_t> index(spec_.blocks.size(), 0);
    std::vector<Job> mains;
    const std::size_t total = count();
    for (std::size_t combo = 0; combo < total; ++combo) {
      std::map<std::string, Value> vars;
      std::vector<std::pair<std::string, std::string>> params;
      std::vector<std::pair<const Axis*, const Node*>> chosen;
      // the last block varies fastest, as in nested loops written in file order
      std::size_t rest = combo;
      std::vector<std::size_t> pick(spec_.blocks.size());
      for (std::size_t b = spec_.blocks.size(); b-- > 0;) {
        const std::size_t n = spec_.axes[spec_.blocks[b][0]].values.size();
        pick[b] = rest % n;
        rest /= n;
      }
      for (std::size_t b = 0; b < spec_.blocks.size(); ++b)
        for (std::size_t a : spec_.blocks[b]) {
          const Axis& ax = spec_.axes[a];
          const Node& v = ax.values[pick[b]];
          vars[ax.name] = value_of(v);
          if (ax.path) chosen.emplace_back(&ax, &v);
        }
      for (const auto& ax : spec_.axes) params.emplace_back(ax.name, text_of(vars[ax.name]));

      std::map<std::string, std::string> need_ids;
      std::vector<std::string> depends;
      for (const Need& need : spec_.needs) {
        Job j = resolve(need.recipe, vars, need_ids, {}, need.name);
        for (const auto& u : need.needs) j.depends.push_back(need_ids.at(u));
        for (const auto& ax : spec_.axes)
          if (uses_name(need.recipe, ax.name)) j.params.emplace_back(ax.name, text_of(vars[ax.name]));
        need_ids[need.name] = j.id;
        depends.push_back(j.id);
        if (!seen_.count(j.id)) {
          seen_.insert(j.id);
          plan.jobs.push_back(std::move(j));
        }
      }
      Job j = resolve(spec_.main, vars, need_ids, chosen, "");
      j.params = params;
      j.depends = depends;
      if (seen_.count(j.id))
        throw InputError(fmt::format("{}: two jobs of the matrix resolve to the same scene ({}): an axis "
                                     "changes nothing, or two axes cancel", spec_.source.string(), describe(params)));
      seen_.insert(j.id);
      mains.push_back(std::move(j));
    }
    for (auto& j : mains) plan.jobs.push_back(std::move(j));
    return plan;
  }

 private:
  std::size_t count() const {
    std::size_t n = 1;
    for (const auto& b : spec_.blocks) n *= spec_.axes[b[0]].values.size();
    return n;
  }

  static bool uses_name(const SceneRecipe& r, const std::string& name) {
    for (const auto& d : r.derive)
      for (const auto& n : names_in(d.expr))
        if (n == name) return true;
    return false;
  }

  static std::string describe(const std::vector<std::pair<std::string, std::string>>& params) {
    std::string s;
    for (const auto& [k, v] : params) s += (s.empty() ? "" : ", ") + k + " = " + v;
    return s.empty() ? "no axes" : s;
  }

  Job resolve(const SceneRecipe& r, const std::map<std::string, Value>& vars,
              const std::map<std::string, std::string>& need_ids,
              const std::vector<std::pair<const Axis*, const Node*>>& chosen, const std::string& need) {
    Job j;
    j.need = need;
    j.vars = vars;
    j.need_ids = need_ids;
    j.scene = YAML::Clone(r.base);
    auto put = [&](const Path& p, const Node& v, const std::string& where, const std::string& what) {
      if (const std::string why = assign(j.scene, p, v); !why.empty())
        throw InputError(where + ": " + what + ": " + why);
    };
    for (const auto& s : r.set) put(s.path, s.value, s.where, "set " + to_string(s.path));
    for (const auto& [ax, v] : chosen) put(*ax->path, *v, ax->where, "axes." + ax->name);
    // a state file given by the matrix itself is named relative to the matrix file
    for_each_generator_file(j.scene, [&](const fs::path& f) { return f.is_relative() ? (dir_ / f).lexically_normal() : f; });
    std::string waiting_text;
    std::set<std::string> waiting_paths;  // keys whose value comes from a prerequisite
    for (const auto& d : r.derive) {
      try {
        const Value v = evaluate(d.expr, [&](const std::string& name) -> std::optional<Value> {
          if (auto it = vars.find(name); it != vars.end()) return it->second;
          if (name.rfind("scene.", 0) == 0) {
            const Path p = parse_path(name.substr(6));
            if (waiting_paths.count(to_string(p))) throw Waiting{};
            return scene_value(j.scene, p);
          }
          if (need_ids.count(name.substr(0, name.find('.')))) throw Waiting{};
          return std::nullopt;
        });
        put(d.path, node_of(v), d.where, "derive " + to_string(d.path));
        j.derived.emplace_back(d.name, text_of(v));
      } catch (const Waiting&) {
        j.waiting.push_back(&d);
        waiting_paths.insert(to_string(d.path));
        // the id sees the expression and the prerequisites it reads
        std::string refs;
        for (const auto& n : names_in(d.expr)) {
          if (auto it = need_ids.find(n.substr(0, n.find('.'))); it != need_ids.end()) refs += " " + n + "@" + it->second;
          if (auto it = vars.find(n); it != vars.end()) refs += " " + n + "=" + text_of(it->second);
        }
        waiting_text += to_string(d.path) + " = " + d.expr + " |" + refs + "\n";
      } catch (const ExpressionError& e) {
        throw InputError(d.where + ": derive " + to_string(d.path) + ": " + e.what());
      } catch (const std::invalid_argument& e) {
        throw InputError(d.where + ": derive " + to_string(d.path) + ": " + e.what());
      }
    }
    // the id: a hash of the resolved scene, with state files named relative to the matrix file
    // so that ids do not depend on where the project is checked out
    Node canon = YAML::Clone(j.scene);
    for_each_generator_file(canon, [&](const fs::path& f) { return f.lexically_relative(dir_); });
    const std::string hash = fmt::format("{:012x}", fnv1a(emit(canon) + "\n--\n" + waiting_text) >> 16);
    j.id = need.empty() ? hash : need + "-" + hash;
    return j;
  }

  const MatrixSpec& spec_;
  fs::path dir_;
  std::set<std::string> seen_;
};

}  // namespace

Plan make_plan(const MatrixSpec& spec) { return Planner(spec).make(); }

namespace {
std::string describe_job(const Job& j) {
  std::string s;
  for (const auto& [k, v] : j.params) s += (s.empty() ? "" : ", ") + k + " = " + v;
  return "job " + j.id + (s.empty() ? "" : " (" + s + ")");
}
}  // namespace

namespace {

// Where a key of a job's scene comes from: the matrix entry that sets it for the job (an axis,
// set or derive), else the base scene file.
struct KeyOrigin {
  std::string path, where;
};

std::vector<KeyOrigin> matrix_origins(const MatrixSpec& spec, const Job& j) {
  std::vector<KeyOrigin> out;
  const SceneRecipe* recipe = &spec.main;
  for (const Need& n : spec.needs)
    if (n.name == j.need) recipe = &n.recipe;
  if (j.need.empty())
    for (const Axis& a : spec.axes)
      if (a.path) out.push_back({to_string(*a.path), a.where});
  for (const Setting& st : recipe->set) out.push_back({to_string(st.path), st.where});
  for (const Setting& st : recipe->derive) out.push_back({to_string(st.path), st.where});
  return out;
}

bool within(const std::string& key, const std::string& prefix) {
  return key == prefix || (key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 &&
                           (key[prefix.size()] == '.' || key[prefix.size()] == '['));
}

// The scene reader located the job's errors in the scene text the plan emitted, which is no
// file: each is put back where its key is written, in the matrix file or in the base scene.
std::string relocate(const std::string& message, const std::string& label, const std::vector<KeyOrigin>& origins,
                     const std::map<std::string, std::string>& base_locations, const std::string& base_file) {
  std::string out;
  std::size_t at = 0;
  while (at < message.size()) {
    std::size_t end = message.find('\n', at);
    if (end == std::string::npos) end = message.size();
    std::string line = message.substr(at, end - at);
    at = end + 1;
    const std::string lead = "  " + label + ":";
    if (line.rfind(lead, 0) != 0) {
      if (line.find(label) != std::string::npos) continue;  // the "N errors in <label>:" line
      out += "\n" + line;
      continue;
    }
    // "  <label>:L:C: key: what" -> "key: what"
    std::size_t rest = line.find(": ", lead.size());
    if (rest == std::string::npos) {
      out += "\n" + line;
      continue;
    }
    const std::string tail = line.substr(rest + 2);
    const std::string key = tail.substr(0, tail.find(": "));
    std::string where;
    for (const auto& o : origins)
      if (within(key, o.path)) where = o.where + " (the matrix sets " + o.path + ")";
    if (where.empty()) {
      for (std::string k = key; !k.empty() && where.empty();) {
        if (const auto it = base_locations.find(k); it != base_locations.end()) where = it->second;
        const auto cut = k.find_last_of(".[");
        k = cut == std::string::npos ? "" : k.substr(0, cut);
      }
      if (where.empty()) where = base_file;
    }
    out += "\n  " + where + ": " + tail;
  }
  return out;
}

}  // namespace

void check_job_scenes(const Plan& plan) {
  std::string errors;
  int bad = 0;
  std::map<std::string, std::map<std::string, std::string>> locations;  // base file -> key -> file:line:col
  auto base_locations = [&](const std::string& file) -> const std::map<std::string, std::string>& {
    auto it = locations.find(file);
    if (it != locations.end()) return it->second;
    std::map<std::string, std::string> keys;
    try {
      keys = load_scene_file(file).key_locations;
    } catch (const InputError& e) {
      // an invalid base scene keeps no locations, but its errors name theirs: "  file:L:C: key: what"
      const std::string text = e.what();
      for (std::size_t at = 0; at < text.size();) {
        std::size_t end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(at, end - at);
        at = end + 1;
        if (line.rfind("  " + file + ":", 0) != 0) continue;
        const std::size_t loc_end = line.find(": ", file.size() + 3);
        if (loc_end == std::string::npos) continue;
        const std::string rest = line.substr(loc_end + 2);
        keys.emplace(rest.substr(0, rest.find(": ")), line.substr(2, loc_end - 2));
      }
    } catch (const std::exception&) {
      // unreadable: its keys are cited by file only
    }
    return locations.emplace(file, std::move(keys)).first->second;
  };
  for (const Job& j : plan.jobs) {
    if (!j.waiting.empty()) continue;  // checked when its prerequisites have run
    // named in the matrix's directory, which anchors the scene's relative paths as before
    const std::string label = (plan.spec->source.parent_path() / ("job " + j.id)).string();
    try {
      (void)load_scene_text(emit(j.scene), label);
    } catch (const InputError& e) {
      if (++bad > 5) continue;
      const SceneRecipe* recipe = &plan.spec->main;
      for (const Need& n : plan.spec->needs)
        if (n.name == j.need) recipe = &n.recipe;
      const std::string base = recipe->base_file.string();
      errors += fmt::format("\n{}, on {}:{}", describe_job(j), base,
                            relocate(e.what(), label, matrix_origins(*plan.spec, j), base_locations(base), base));
    }
  }
  if (bad > 0)
    throw InputError(fmt::format("{}: {} of the matrix's job scenes are invalid{}:{}", plan.spec->source.string(), bad,
                                 bad > 5 ? " (the first 5 follow)" : "", errors));
}

std::string resolve_scene_text(Job& job, const fs::path& out) {
  const fs::path here = fs::absolute(job_dir(out, job.id));
  Node scene = YAML::Clone(job.scene);
  for (const Setting* d : job.waiting) {
    const Value v = evaluate(d->expr, [&](const std::string& name) -> std::optional<Value> {
      if (auto it = job.vars.find(name); it != job.vars.end()) return it->second;
      if (name.rfind("scene.", 0) == 0) return scene_value(scene, parse_path(name.substr(6)));
      const auto dot = name.find('.');
      const auto it = job.need_ids.find(name.substr(0, dot));
      if (it == job.need_ids.end()) return std::nullopt;
      const fs::path ndir = fs::absolute(job_dir(out, it->second));
      const std::string field = name.substr(dot + 1);
      if (field == "state") {
        if (!fs::exists(ndir / "state.csv"))
          throw std::runtime_error("prerequisite " + it->second + " left no state.csv (its scene needs save_state: true)");
        return (ndir / "state.csv").string();
      }
      const auto s = read_job_summary(ndir);
      if (!s) throw std::runtime_error("prerequisite " + it->second + " has not finished");
      if (auto r = s->results.find(field); r != s->results.end()) {
        if (!std::isfinite(r->second))
          throw std::runtime_error("prerequisite " + it->second + " gave no value for '" + field + "'");
        return r->second;
      }
      if (auto r = s->numbers.find(field); r != s->numbers.end()) return r->second;
      throw std::runtime_error("prerequisite " + it->second + " has no result named '" + field + "'");
    });
    if (const std::string why = assign(scene, d->path, node_of(v)); !why.empty())
      throw std::runtime_error("derive " + to_string(d->path) + ": " + why);
    bool known = false;
    for (auto& [name, text] : job.derived)
      if (name == d->name) text = text_of(v), known = true;
    if (!known) job.derived.emplace_back(d->name, text_of(v));
  }
  for_each_generator_file(scene, [&](const fs::path& f) { return f.is_absolute() ? f.lexically_relative(here) : f; });
  return "# resolved by dssi matrix; rerun alone with: dssi run scene.yaml -o <dir>\n" + emit(scene) + "\n";
}

void write_job(JsonWriter& j, const Job& job) {
  j.begin_object().field("id", job.id).field("need", job.need);
  j.key("params").begin_object();
  for (const auto& [k, v] : job.params) j.field(k, v);
  j.end_object().key("derived").begin_object();
  for (const auto& [k, v] : job.derived) j.field(k, v);
  j.end_object().key("depends").begin_array();
  for (const auto& d : job.depends) j.value(d);
  j.end_array().end_object();
}

std::string plan_json(const Plan& plan) {
  const MatrixSpec& s = *plan.spec;
  JsonWriter j;
  j.begin_object();
  j.field("matrix", s.name);
  j.field("source", s.source.string());
  j.key("axes").begin_array();
  for (const auto& a : s.axes) j.value(a.name);
  j.end_array();
  j.key("derived").begin_array();
  for (const auto& d : s.main.derive) j.value(d.name);
  j.end_array();
  j.key("tables").begin_array();
  for (const auto& t : s.tables) {
    j.begin_object().field("name", t.name).field("x", t.x);
    j.key("y").begin_array();
    for (const auto& y : t.y) j.value(y);
    j.end_array().key("by").begin_array();
    for (const auto& b : t.by) j.value(b);
    j.end_array();
    j.field("stabilise", t.stabilise).field("tolerance", t.tolerance).field("peak", t.peak);
    j.end_object();
  }
  j.end_array();
  j.key("jobs").begin_array();
  for (const auto& job : plan.jobs) write_job(j, job);
  j.end_array();
  j.end_object();
  return j.str();
}

}  // namespace dssi::runner::matrix
