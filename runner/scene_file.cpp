#include "runner/scene_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "engine/world.hpp"
#include "runner/generators.hpp"
#include "runner/scene/read_materials.hpp"
#include "runner/state_file.hpp"
#include "runner/text_number.hpp"
#include "runner/yaml_reader.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

#define DSSI_TOP_KEYS                                                                       \
  "name", "description", "thickness", "gravity", "dt", "duration", "steps", "allow_unstable_dt", \
      "search", "bond_tolerance", "materials", "pairs", "particles", "loads", "motion", "record", \
      "analysis", "vtk", "save_state", "stop", "domain", "accuracy"

class SceneParser {
 public:
  explicit SceneParser(const std::string& path) : in_(path) { spec_.source = path; }

  RunSpec parse(const std::string* text = nullptr) {
    const Node root = text ? in_.load_text(*text) : in_.load();
    in_.throw_if_errors();
    if (!in_.check_map(root, "", {DSSI_TOP_KEYS})) in_.throw_if_errors();
    Scene& s = spec_.scene;
    spec_.name = in_.text(root, "", "name").value_or("scene");
    s.thickness = in_.positive(root, "", "thickness", in_.number(root, "", "thickness").value_or(1.0));
    if (auto g = in_.vec2(root, "", "gravity")) s.gravity = {(*g)[0], (*g)[1]};
    if (root["dt"] && root["accuracy"]) in_.error(root["accuracy"], "accuracy", "give dt or accuracy, not both");
    if (!root["accuracy"])
      if (auto dt = in_.number(root, "", "dt", true)) s.dt = in_.positive(root, "", "dt", *dt);
    if (root["dt"]) spec_.dt_location = location(root["dt"]);
    if (root["accuracy"]) spec_.dt_location = location(root["accuracy"]);
    s.allow_unstable_dt = in_.boolean(root, "", "allow_unstable_dt").value_or(false);
    s.bond_tolerance = in_.non_negative(root, "", "bond_tolerance",
                                        in_.number(root, "", "bond_tolerance").value_or(0.01));
    if (const Node search = root["search"]) {
      if (in_.check_map(search, "search", {"skin"}))
        s.skin = in_.non_negative(search, "search", "skin",
                                  in_.number(search, "search", "skin").value_or(0.0));
    }
    read_materials(in_, root["materials"], spec_.scene, material_ids_, spec_.warnings);
    if (root["pairs"]) read_pairs(in_, root["pairs"], spec_.scene, material_ids_, spec_.warnings);
    parse_particles(root["particles"]);
    if (root["loads"]) parse_loads(root["loads"]);
    if (root["motion"]) parse_motions(root["motion"]);
    if (root["accuracy"]) dt_from_accuracy(root);
    parse_duration(root);
    parse_record(root["record"]);
    if (root["analysis"]) parse_analysis(root["analysis"]);
    spec_.save_state = in_.boolean(root, "", "save_state").value_or(false);
    if (const Node d = root["domain"]; d && in_.check_map(d, "domain", {"lower", "upper"})) {
      const auto lo = in_.vec2(d, "domain", "lower", true), hi = in_.vec2(d, "domain", "upper", true);
      if (lo && hi) {
        if ((*hi)[0] <= (*lo)[0] || (*hi)[1] <= (*lo)[1]) in_.error(d["upper"], "domain.upper", "must lie above and right of lower");
        spec_.scene.has_domain = true;
        spec_.scene.domain_lower[0] = (*lo)[0];
        spec_.scene.domain_lower[1] = (*lo)[1];
        spec_.scene.domain_upper[0] = (*hi)[0];
        spec_.scene.domain_upper[1] = (*hi)[1];
      }
    }
    if (const Node st = root["stop"]; st && in_.check_map(st, "stop", {"kinetic_energy_ratio", "kinetic_energy_below", "after", "max_overlap"})) {
      if (auto m = in_.number(st, "stop", "max_overlap")) spec_.blow_up.max_overlap = in_.positive(st, "stop", "max_overlap", *m);
      spec_.stop_ratio = in_.non_negative(st, "stop", "kinetic_energy_ratio", in_.number(st, "stop", "kinetic_energy_ratio").value_or(0));
      spec_.stop_energy = in_.non_negative(st, "stop", "kinetic_energy_below", in_.number(st, "stop", "kinetic_energy_below").value_or(0));
      spec_.stop_after = in_.non_negative(st, "stop", "after", in_.number(st, "stop", "after").value_or(0));
      if (spec_.stop_ratio > 0 && spec_.scene.gravity.x == 0 && spec_.scene.gravity.y == 0)
        in_.error(st, "stop.kinetic_energy_ratio", "needs gravity (it compares with the potential energy); use kinetic_energy_below");
      if (spec_.stop_ratio == 0 && spec_.stop_energy == 0 && !st["max_overlap"])
        in_.error(st, "stop", "give kinetic_energy_ratio or kinetic_energy_below");
    }
    if (const Node v = root["vtk"]; v && in_.check_map(v, "vtk", {"every", "contacts"})) {
      const double every = in_.positive(v, "vtk", "every", in_.number(v, "vtk", "every", true).value_or(1));
      spec_.vtk_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(every / (spec_.scene.dt > 0 ? spec_.scene.dt : 1))));
      spec_.vtk_contacts = in_.boolean(v, "vtk", "contacts").value_or(false);
    }
    in_.throw_if_errors();
    spec_.key_locations = in_.locations();
    return std::move(spec_);
  }

 private:
  std::string location(const Node& n) const { return in_.location(n); }

  // The id of the material or group that `key` names; an unknown name is an error.
  std::optional<std::uint16_t> named(const Node& map, const std::string& path, const char* key,
                                     const std::map<std::string, std::uint16_t>& ids, const char* what) {
    auto name = in_.text(map, path, key, true);
    if (!name) return std::nullopt;
    auto it = ids.find(*name);
    if (it == ids.end()) {
      in_.error(map[key], join(path, key), std::string("no ") + what + " named '" + *name + "'");
      return std::nullopt;
    }
    return it->second;
  }
  std::optional<std::uint16_t> material_id(const Node& map, const std::string& path, const char* key) {
    return named(map, path, key, material_ids_, "material");
  }
  std::optional<std::uint16_t> named_group(const Node& map, const std::string& path, const char* key) {
    return named(map, path, key, group_ids_, "particle group");
  }

  // ---- particles ----
  std::uint16_t group_id(const std::string& name) {
    auto it = group_ids_.find(name);
    if (it != group_ids_.end()) return it->second;
    const auto id = static_cast<std::uint16_t>(spec_.scene.groups.size());
    spec_.scene.groups.push_back(name);
    group_ids_[name] = id;
    return id;
  }

  void parse_particles(const Node& list) {
    if (!list || !list.IsSequence() || list.size() == 0) {
      in_.error(list, "particles", "expected a list of particle generators (row, lattice, box, disk, disks)");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = "particles[" + std::to_string(k) + "]";
      const Node item = list[k];
      if (!item.IsMap() || item.size() != 1) {
        in_.error(item, path, "expected one of row:, lattice:, box:, disk:, disks:, random:, state:");
        continue;
      }
      const std::string kind = item.begin()->first.as<std::string>();
      const Node g = item.begin()->second;
      const std::string gp = path + "." + kind;
      if (kind == "row") row(g, gp);
      else if (kind == "lattice") lattice(g, gp);
      else if (kind == "box") box(g, gp);
      else if (kind == "disk") single(g, gp);
      else if (kind == "disks") many(g, gp);
      else if (kind == "random") random(g, gp);
      else if (kind == "state") state(g, gp);
      else in_.error(item.begin()->first, path, "unknown generator '" + kind + "' (row, lattice, box, disk, disks, random, state)");
    }
  }

  struct Common {
    std::uint16_t material = 0, group = 0;
    bool fixed = false, ok = false;
    double vx = 0, vy = 0, omega = 0;
  };

  Common common(const Node& g, const std::string& path, bool fixed_default) {
    Common c;
    auto mat = material_id(g, path, "material");
    c.group = group_id(in_.text(g, path, "group").value_or(mat ? spec_.scene.materials[*mat].name : "default"));
    c.fixed = in_.boolean(g, path, "fixed").value_or(fixed_default);
    c.vx = in_.number(g, path, "vx").value_or(0);
    c.vy = in_.number(g, path, "vy").value_or(0);
    c.omega = in_.number(g, path, "omega").value_or(0);
    c.ok = mat.has_value();
    if (mat) c.material = *mat;
    return c;
  }

  void add(const std::vector<DiskGeom>& geom, const Common& c) {
    if (!c.ok) return;
    // exact capacity: growing by doubling would leave up to half of every array unused
    spec_.scene.particles.reserve(spec_.scene.particles.size() + geom.size());
    const double density = spec_.scene.materials[c.material].density;
    for (const auto& d : geom) {
      ParticleSpec p;
      p.x = d.x;
      p.y = d.y;
      p.radius = d.r;
      p.vx = c.vx;
      p.vy = c.vy;
      p.omega = c.omega;
      p.material = c.material;
      p.group = c.group;
      p.fixed = c.fixed;
      p.mass = density * std::numbers::pi * d.r * d.r * spec_.scene.thickness;
      p.inertia = 0.5 * p.mass * d.r * d.r;  // solid disk
      spec_.scene.particles.add(p);
    }
  }

  double radius(const Node& g, const std::string& path) {
    return in_.positive(g, path, "radius", in_.number(g, path, "radius", true).value_or(1));
  }

  int count(const Node& g, const std::string& path, const char* key) {
    const auto v = in_.integer(g, path, key, true).value_or(1);
    if (v < 1) in_.error(g[key], join(path, key), "must be at least 1");
    return static_cast<int>(std::max<long long>(v, 1));
  }

#define DSSI_COMMON_KEYS "material", "group", "fixed", "vx", "vy", "omega"

  void row(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {DSSI_COMMON_KEYS, "start", "count", "radius", "spacing", "direction"})) return;
    const Common c = common(g, path, false);
    const auto start = in_.vec2(g, path, "start", true).value_or(std::array<double, 2>{0, 0});
    const auto dir = in_.vec2(g, path, "direction").value_or(std::array<double, 2>{1, 0});
    const double r = radius(g, path);
    const double spacing = in_.number(g, path, "spacing").value_or(2 * r);
    add(make_row(start[0], start[1], dir[0], dir[1], count(g, path, "count"), r, spacing), c);
  }

  void lattice(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {DSSI_COMMON_KEYS, "kind", "origin", "columns", "rows", "radius",
                                 "spacing", "radius_jitter", "seed", "shift_first_row", "place_on"}))
      return;
    const Common c = common(g, path, false);
    const std::string kind = in_.text(g, path, "kind").value_or("hexagonal");
    if (kind != "hexagonal" && kind != "rectangular")
      in_.error(g["kind"], join(path, "kind"), "expected hexagonal or rectangular, got '" + kind + "'");
    const auto origin = in_.vec2(g, path, "origin", true).value_or(std::array<double, 2>{0, 0});
    const double r = radius(g, path);
    const double spacing = in_.number(g, path, "spacing").value_or(2 * r);
    if (spacing < 2 * r) in_.error(g["spacing"], join(path, "spacing"), "must be at least the diameter");
    const double jitter = in_.number(g, path, "radius_jitter").value_or(0);
    if (jitter < 0 || jitter >= 1) in_.error(g["radius_jitter"], join(path, "radius_jitter"), "must be in [0, 1)");
    const auto seed = in_.integer(g, path, "seed").value_or(1);
    const bool shifted = in_.boolean(g, path, "shift_first_row").value_or(false);
    auto geom = make_lattice(kind == "hexagonal", origin[0], origin[1], count(g, path, "columns"),
                             count(g, path, "rows"), r, spacing, jitter, static_cast<std::uint64_t>(seed),
                             shifted);
    if (const Node on = g["place_on"]) place_on(on, join(path, "place_on"), geom);
    add(geom, c);
  }

  void box(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {DSSI_COMMON_KEYS, "lower", "upper", "radius", "open_top"})) return;
    const Common c = common(g, path, true);
    const auto lo = in_.vec2(g, path, "lower", true).value_or(std::array<double, 2>{0, 0});
    const auto hi = in_.vec2(g, path, "upper", true).value_or(std::array<double, 2>{1, 1});
    if (hi[0] <= lo[0] || hi[1] <= lo[1]) in_.error(g["upper"], join(path, "upper"), "must lie above and right of lower");
    add(make_box(lo[0], lo[1], hi[0], hi[1], radius(g, path), in_.boolean(g, path, "open_top").value_or(true)), c);
  }

  void single(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {DSSI_COMMON_KEYS, "x", "y", "radius", "mass", "inertia"})) return;
    const Common c = common(g, path, false);
    const double x = in_.number(g, path, "x", true).value_or(0);
    const double y = in_.number(g, path, "y", true).value_or(0);
    const double r = radius(g, path);
    const std::size_t before = spec_.scene.particles.size();
    add({{x, y, r}}, c);
    if (spec_.scene.particles.size() == before) return;
    // "each particle may be given specific inertia properties" (seed paper, abstract)
    Particles& p = spec_.scene.particles;
    double mass = p.mass[before], inertia = p.inertia[before];
    if (auto m = in_.number(g, path, "mass")) {
      mass = in_.positive(g, path, "mass", *m);
      inertia = 0.5 * *m * r * r;
    }
    if (auto i = in_.number(g, path, "inertia")) inertia = in_.positive(g, path, "inertia", *i);
    p.set_inertia(before, mass, inertia);
  }

  // Disks from a CSV file (relative to the scene file) with a header naming x, y and radius
  // (or diameter) columns, in any order among others.
  std::vector<DiskGeom> disks_from_csv(const Node& g, const std::string& path) {
    std::vector<DiskGeom> out;
    const auto name = in_.text(g, path, "file", true);
    if (!name) return out;
    const std::filesystem::path f = std::filesystem::path(in_.file()).parent_path() / *name;
    std::ifstream in(f);
    if (!in) {
      in_.error(g["file"], join(path, "file"), "cannot open " + f.string());
      return out;
    }
    std::string line;
    auto next_line = [&] {
      if (!std::getline(in, line)) return false;
      if (!line.empty() && line.back() == '\r') line.pop_back();  // a file saved on Windows
      return true;
    };
    next_line();
    std::vector<std::string> head;
    for (auto cell : split_cells(line)) head.emplace_back(cell);
    auto col = [&](const char* n) -> int {
      for (std::size_t i = 0; i < head.size(); ++i)
        if (head[i] == n) return static_cast<int>(i);
      return -1;
    };
    const int cx = col("x"), cy = col("y"), cr = col("radius"), cd = col("diameter");
    if (cx < 0 || cy < 0 || (cr < 0 && cd < 0)) {
      in_.error(g["file"], join(path, "file"), f.string() + ": the header must name x, y and radius (or diameter)");
      return out;
    }
    std::vector<double> v(head.size());
    for (std::size_t row = 2; next_line(); ++row) {
      if (line.empty()) continue;
      const auto cells = split_cells(line);
      if (cells.size() != head.size()) {
        in_.error(g["file"], join(path, "file"),
                  fmt::format("{}:{}: {} fields, the header has {}", f.string(), row, cells.size(), head.size()));
        return out;
      }
      for (std::size_t i = 0; i < head.size(); ++i) {
        // only the columns read must be numbers: others may hold names
        if (static_cast<int>(i) != cx && static_cast<int>(i) != cy && static_cast<int>(i) != cr && static_cast<int>(i) != cd) continue;
        const auto number = parse_number(cells[i]);
        if (!number) {
          in_.error(g["file"], join(path, "file"),
                    fmt::format("{}:{}: {}: expected a number, got '{}'", f.string(), row, head[i], cells[i]));
          return out;
        }
        v[i] = *number;
      }
      const double r = cr >= 0 ? v[static_cast<std::size_t>(cr)] : 0.5 * v[static_cast<std::size_t>(cd)];
      if (!(r > 0)) {
        in_.error(g["file"], join(path, "file"), fmt::format("{}:{}: radius must be positive", f.string(), row));
        return out;
      }
      out.push_back({v[static_cast<std::size_t>(cx)], v[static_cast<std::size_t>(cy)], r});
    }
    return out;
  }

  void many(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {DSSI_COMMON_KEYS, "xyr", "file", "tile_x"})) return;
    const Common c = common(g, path, false);
    std::vector<DiskGeom> geom;
    if (g["file"]) {
      if (g["xyr"]) in_.error(g, path, "give xyr or file, not both");
      geom = disks_from_csv(g, path);
    } else {
      const Node list = g["xyr"];
      if (!list || !list.IsSequence()) {
        in_.error(list ? list : g, join(path, "xyr"), "expected a list of [x, y, radius] (or file: a CSV)");
        return;
      }
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string ip = join(path, "xyr") + "[" + std::to_string(k) + "]";
        if (!list[k].IsSequence() || list[k].size() != 3) {
          in_.error(list[k], ip, "expected [x, y, radius]");
          continue;
        }
        auto x = in_.as_number(list[k][0], ip), y = in_.as_number(list[k][1], ip), r = in_.as_number(list[k][2], ip);
        if (x && y && r) {
          if (*r <= 0) in_.error(list[k][2], ip, "radius must be positive");
          geom.push_back({*x, *y, *r});
        }
      }
    }
    // copies side by side along x (benchmark beds of 100,000 and 1,000,000 disks from one file)
    if (const Node t = g["tile_x"]) {
      const std::string tp = join(path, "tile_x");
      if (!t.IsSequence() || t.size() != 2) {
        in_.error(t, tp, "expected [copies, period in m]");
      } else {
        const auto copies = in_.as_number(t[0], tp), period = in_.as_number(t[1], tp);
        if (copies && period && *copies >= 1 && *period > 0) {
          const std::size_t n = geom.size();
          for (int k = 1; k < static_cast<int>(*copies); ++k)
            for (std::size_t i = 0; i < n; ++i) geom.push_back({geom[i].x + k * *period, geom[i].y, geom[i].r});
        } else {
          in_.error(t, tp, "copies must be at least 1 and the period positive");
        }
      }
    }
    add(geom, c);
  }

  // Random sequential addition of non-overlapping disks with diameters uniform in [d_min, d_max],
  // largest first, in the box [lower, upper]; the loose packing is then deposited by gravity.
  void random(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {DSSI_COMMON_KEYS, "lower", "upper", "count", "diameter", "seed"})) return;
    const Common c = common(g, path, false);
    const auto lo = in_.vec2(g, path, "lower", true).value_or(std::array<double, 2>{0, 0});
    const auto hi = in_.vec2(g, path, "upper", true).value_or(std::array<double, 2>{1, 1});
    const auto d = in_.vec2(g, path, "diameter", true).value_or(std::array<double, 2>{1, 1});
    if (!(d[0] > 0) || d[1] < d[0]) {
      in_.error(g["diameter"], join(path, "diameter"), "expected [d_min, d_max] with 0 < d_min <= d_max");
      return;
    }
    const int n = count(g, path, "count");
    const auto seed = static_cast<std::uint64_t>(in_.integer(g, path, "seed").value_or(1));
    std::string why;
    auto geom = make_random_packing(lo[0], lo[1], hi[0], hi[1], n, d[0], d[1], seed, why);
    if (!why.empty()) {
      in_.error(g, path, why);
      return;
    }
    add(geom, c);
  }

  // Lifts (or lowers) a generated block so that it rests on the particles of a group already in
  // the scene, `gap` above their surface.
  void place_on(const Node& on, const std::string& path, std::vector<DiskGeom>& geom) {
    if (!in_.check_map(on, path, {"group", "gap"})) return;
    const auto gid = named_group(on, path, "group");
    const double gap = in_.number(on, path, "gap").value_or(0);
    if (!gid) return;
    const Particles& p = spec_.scene.particles;
    std::optional<double> lift;  // none while no particle of the group lies under the block
    for (const auto& d : geom)
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.group[i] != *gid) continue;
        const double reach = d.r + p.radius[i] + gap, dx = d.x - p.x[i];
        if (std::abs(dx) >= reach) continue;
        const double needed = p.y[i] + std::sqrt(reach * reach - dx * dx) - d.y;
        lift = lift ? std::max(*lift, needed) : needed;
      }
    if (!lift) {
      in_.error(on, path, "no particle of that group lies under the block");
      return;
    }
    for (auto& d : geom) d.y += *lift;
  }

  // Particles, contact history and bonds of a saved run (runner/state_file.hpp).
  void state(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {"file", "drop_groups"})) return;
    const auto file = in_.text(g, path, "file", true);
    std::vector<std::string> drop;
    if (const Node d = g["drop_groups"]) {
      if (!d.IsSequence()) in_.error(d, join(path, "drop_groups"), "expected a list of group names");
      else for (const auto& n : d) drop.push_back(n.as<std::string>());
    }
    if (!file) return;
    if (state_loaded_) {
      in_.error(g, path, "only one state: entry per scene");
      return;
    }
    if (spec_.scene.particles.size() > 0) {
      in_.error(g, path, "a state: entry must come first in the particle list (its indices start at 0)");
      return;
    }
    const std::filesystem::path f = std::filesystem::path(in_.file()).parent_path() / *file;
    LoadedState st;
    try {
      st = read_state(f);
    } catch (const std::exception& e) {
      in_.error(g["file"], join(path, "file"), e.what());
      return;
    }
    state_loaded_ = true;
    if (!drop.empty()) drop_state_groups(st, drop);
    for (std::size_t k = 0; k < st.particles.size(); ++k) {
      auto it = material_ids_.find(st.materials[k]);
      if (it == material_ids_.end()) {
        in_.error(g["file"], join(path, "file"), "the state uses material '" + st.materials[k] + "', which this scene does not define");
        return;
      }
      ParticleSpec ps = st.particles[k];
      ps.material = it->second;
      ps.group = group_id(st.groups[k]);
      spec_.scene.particles.add(ps);
    }
    spec_.scene.contact_history = st.contacts;
    spec_.scene.saved_bonds = st.bonds;
    spec_.scene.restored_particles = st.particles.size();
    if (st.thickness != spec_.scene.thickness)
      in_.error(g["file"], join(path, "file"), fmt::format("the state was made with thickness {} m, this scene has {} m", st.thickness, spec_.scene.thickness));
  }

  // Removes the particles of the named groups from a loaded state (a wall to be replaced, say),
  // renumbering the contacts and bonds of the particles that stay.
  static void drop_state_groups(LoadedState& st, const std::vector<std::string>& drop) {
    std::vector<std::int64_t> new_index(st.particles.size(), -1);
    LoadedState kept;
    kept.thickness = st.thickness;
    for (std::size_t k = 0; k < st.particles.size(); ++k) {
      if (std::find(drop.begin(), drop.end(), st.groups[k]) != drop.end()) continue;
      new_index[k] = static_cast<std::int64_t>(kept.particles.size());
      kept.particles.push_back(st.particles[k]);
      kept.materials.push_back(st.materials[k]);
      kept.groups.push_back(st.groups[k]);
    }
    for (auto c : st.contacts)
      if (new_index[c.i] >= 0 && new_index[c.j] >= 0) {
        c.i = static_cast<std::uint32_t>(new_index[c.i]);
        c.j = static_cast<std::uint32_t>(new_index[c.j]);
        kept.contacts.push_back(c);
      }
    for (auto b : st.bonds)
      if (new_index[b.i] >= 0 && new_index[b.j] >= 0) {
        b.i = static_cast<std::uint32_t>(new_index[b.i]);
        b.j = static_cast<std::uint32_t>(new_index[b.j]);
        kept.bonds.push_back(b);
      }
    st = std::move(kept);
  }

  // ---- loads and motion ----
  std::optional<std::uint16_t> movable_group(const Node& e, const std::string& path) {
    const auto g = named_group(e, path, "group");
    if (!g) return std::nullopt;
    const Particles& p = spec_.scene.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.group[i] == *g && p.fixed[i]) {
        in_.error(e["group"], join(path, "group"),
                  "group '" + spec_.scene.groups[*g] + "' holds fixed boundary particles, which take no loads or motion");
        return std::nullopt;
      }
    return g;
  }

  TimeFunction time_function(const Node& n, const std::string& path) {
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
      s.frequency = in_.non_negative(a, p, "frequency", in_.number(a, p, "frequency", true).value_or(0));
      s.phase = in_.number(a, p, "phase").value_or(0);
      s.t0 = in_.number(a, p, "start").value_or(0);
      s.end = in_.number(a, p, "end").value_or(-1);
      f.terms.push_back(s);
    } else {
      in_.error(n.begin()->first, path, "unknown function '" + kind + "' (constant, ramp, sine)");
    }
    return f;
  }

  void parse_loads(const Node& list) {
    if (!list.IsSequence()) {
      in_.error(list, "loads", "expected a list of loads");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = "loads[" + std::to_string(k) + "]";
      const Node e = list[k];
      if (!in_.check_map(e, path, {"group", "fx", "fy", "torque", "per_particle"})) continue;
      GroupLoad l;
      auto g = movable_group(e, path);
      if (e["fx"]) l.fx = time_function(e["fx"], join(path, "fx"));
      if (e["fy"]) l.fy = time_function(e["fy"], join(path, "fy"));
      if (e["torque"]) l.torque = time_function(e["torque"], join(path, "torque"));
      l.per_particle = in_.boolean(e, path, "per_particle").value_or(false);
      if (g) {
        l.group = *g;
        spec_.scene.loads.push_back(l);
      }
    }
  }

  void parse_motions(const Node& list) {
    if (!list.IsSequence()) {
      in_.error(list, "motion", "expected a list of prescribed motions");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = "motion[" + std::to_string(k) + "]";
      const Node e = list[k];
      if (!in_.check_map(e, path, {"group", "vx", "vy", "ux", "uy", "omega"})) continue;
      GroupMotion m;
      auto g = movable_group(e, path);
      auto axis = [&](const char* v, const char* u, MotionKind& kind, TimeFunction& fn) {
        if (e[v] && e[u]) in_.error(e[u], join(path, u), std::string("give either ") + v + " or " + u + ", not both");
        if (e[v]) { kind = MotionKind::velocity; fn = time_function(e[v], join(path, v)); }
        else if (e[u]) { kind = MotionKind::displacement; fn = time_function(e[u], join(path, u)); }
      };
      axis("vx", "ux", m.x, m.fx);
      axis("vy", "uy", m.y, m.fy);
      if (e["omega"]) { m.rotation = MotionKind::velocity; m.frot = time_function(e["omega"], join(path, "omega")); }
      if (g) {
        m.group = *g;
        spec_.scene.motions.push_back(m);
      }
    }
  }

  // ---- duration and recording ----
  // `accuracy: fast | balanced | accurate` (or a number): dt as that fraction of the scene's
  // critical step (scene_critical_step: the engine's, without building a world). The presets and the errors they carry are
  // measured in docs/performance.md ("Speed against accuracy").
  void dt_from_accuracy(const Node& root) {
    const Node a = root["accuracy"];
    double fraction = 0;
    if (a.IsScalar() && a.Scalar() == "fast") fraction = kAccuracyFast;
    else if (a.IsScalar() && a.Scalar() == "balanced") fraction = kAccuracyBalanced;
    else if (a.IsScalar() && a.Scalar() == "accurate") fraction = kAccuracyAccurate;
    else if (auto f = in_.as_number(a, "accuracy")) fraction = *f;
    // above the critical step only on request: the extreme-dt sweeps run there to show the
    // blow-up watch stopping the run
    const bool unstable_ok = spec_.scene.allow_unstable_dt;
    if (!(fraction > 0 && (fraction < 1 || (unstable_ok && fraction <= 10)))) {
      in_.error(a, "accuracy",
                unstable_ok ? "expected fast, balanced, accurate or a fraction of the critical step in (0, 10]"
                            : "expected fast, balanced, accurate or a fraction of the critical step in (0, 1) "
                              "(above 1 only with allow_unstable_dt: true)");
      return;
    }
    if (!in_.ok()) return;  // the scene must be whole to find its critical step
    double critical = 0;
    try {
      critical = scene_critical_step(spec_.scene).dt;
    } catch (const SceneError& e) {
      in_.error(a, "accuracy", std::string("cannot find the critical step: ") + e.what());
      return;
    }
    if (!std::isfinite(critical)) {
      in_.error(a, "accuracy", "nothing in the scene limits the time step (no free particle touches anything): give dt");
      return;
    }
    spec_.scene.dt = fraction * critical;
  }

  void parse_duration(const Node& root) {
    const double dt = spec_.scene.dt > 0 ? spec_.scene.dt : 1;
    if (root["duration"] && root["steps"]) in_.error(root["steps"], "steps", "give either duration or steps, not both");
    if (auto d = in_.number(root, "", "duration")) {
      in_.positive(root, "", "duration", *d);
      spec_.steps = static_cast<std::uint64_t>(std::llround(std::max(*d, 0.0) / dt));
    } else if (auto s = in_.integer(root, "", "steps")) {
      if (*s < 1) in_.error(root["steps"], "steps", "must be at least 1");
      spec_.steps = static_cast<std::uint64_t>(std::max<long long>(*s, 1));
    } else {
      in_.error(root, "duration", "missing (give duration in s, or steps)");
    }
  }

  void parse_record(const Node& rec) {
    const double dt = spec_.scene.dt > 0 ? spec_.scene.dt : 1;
    spec_.record_every = std::max<std::uint64_t>(1, spec_.steps / 1000);
    std::vector<std::string> names = {"kinetic_energy", "contacts"};
    if (rec) {
      if (!in_.check_map(rec, "record", {"every", "quantities"})) return;
      if (auto e = in_.number(rec, "record", "every")) {
        in_.positive(rec, "record", "every", *e);
        spec_.record_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(*e / dt)));
      }
      if (const Node q = rec["quantities"]) {
        if (!q.IsSequence()) {
          in_.error(q, "record.quantities", "expected a list of quantity names");
        } else {
          names.clear();
          for (std::size_t k = 0; k < q.size(); ++k) names.push_back(q[k].as<std::string>());
        }
      }
    }
    for (std::size_t k = 0; k < names.size(); ++k)
      quantity(names[k], rec && rec["quantities"] ? rec["quantities"][k] : rec, "record.quantities[" + std::to_string(k) + "]");
  }

  // ---- analysis ----
  // Index of the recorded quantity `key` names, recording it if the record list lacks it.
  std::optional<std::size_t> column(const Node& map, const std::string& path, const char* key) {
    auto name = in_.text(map, path, key, true);
    if (!name) return std::nullopt;
    for (std::size_t k = 0; k < spec_.quantities.size(); ++k)
      if (spec_.quantities[k].column == *name) return k;
    const std::size_t before = spec_.quantities.size();
    quantity(*name, map[key], join(path, key));
    if (spec_.quantities.size() == before) return std::nullopt;
    return before;
  }

  double time_in_run(const Node& map, const std::string& path, const char* key) {
    const double t = in_.number(map, path, key, true).value_or(0);
    const double end = static_cast<double>(spec_.steps) * spec_.scene.dt;
    // a duration that is not a whole number of steps ends up to half a step short of itself
    if (t < 0 || t > end + 0.5 * spec_.scene.dt)
      in_.error(map[key], join(path, key), fmt::format("must lie within the run, 0 to {} s", end));
    return std::min(t, end);
  }

  // The recorded quantity an analysis reads and its time window [from, to].
  std::optional<std::size_t> windowed(const Node& n, const std::string& p, double& from, double& to) {
    const auto c = column(n, p, "quantity");
    from = time_in_run(n, p, "from");
    to = time_in_run(n, p, "to");
    return c;
  }

  void parse_analysis(const Node& a) {
    const std::string path = "analysis";
    if (!in_.check_map(a, path, {"natural_frequency", "steady_response", "uplift", "elastic", "settlement", "repose", "mean"}))
      return;
    AnalysisSpec& out = spec_.analysis;
    if (const Node n = a["natural_frequency"]; n && in_.check_map(n, join(path, "natural_frequency"), {"quantity", "from", "to", "min_frequency", "paper", "analytic"})) {
      const std::string p = join(path, "natural_frequency");
      NaturalFrequencySpec f;
      const auto c = windowed(n, p, f.from, f.to);
      f.min_frequency = in_.non_negative(n, p, "min_frequency", in_.number(n, p, "min_frequency").value_or(0));
      f.paper = in_.number(n, p, "paper");
      f.analytic = in_.number(n, p, "analytic");
      if (c) { f.column = *c; out.natural_frequency = f; }
    }
    if (const Node n = a["steady_response"]; n && in_.check_map(n, join(path, "steady_response"), {"quantity", "frequency", "from", "to", "phase_origin", "analytic"})) {
      const std::string p = join(path, "steady_response");
      SteadyResponseSpec f;
      const auto c = windowed(n, p, f.from, f.to);
      f.frequency = in_.positive(n, p, "frequency", in_.number(n, p, "frequency", true).value_or(1));
      f.phase_origin = in_.number(n, p, "phase_origin").value_or(0);
      f.analytic = in_.number(n, p, "analytic");
      if (c) { f.column = *c; out.steady_response = f; }
    }
    if (const Node n = a["mean"]; n && in_.check_map(n, join(path, "mean"), {"quantity", "from", "to", "name", "analytic"})) {
      const std::string p = join(path, "mean");
      MeanSpec m;
      const auto c = windowed(n, p, m.from, m.to);
      m.name = in_.text(n, p, "name").value_or("mean");
      m.analytic = in_.number(n, p, "analytic");
      if (c) { m.column = *c; out.mean = m; }
    }
    if (const Node n = a["uplift"]; n && in_.check_map(n, join(path, "uplift"), {"quantity", "reference_time"})) {
      const std::string p = join(path, "uplift");
      UpliftSpec u;
      const auto c = column(n, p, "quantity");
      u.reference_time = time_in_run(n, p, "reference_time");
      if (c) { u.column = *c; out.uplift = u; }
    }
    if (const Node n = a["elastic"]; n && in_.check_map(n, join(path, "elastic"), {"sample", "initial_time", "force", "compare", "paper_young", "paper_poisson", "top", "left", "right"})) {
      const std::string p = join(path, "elastic");
      ElasticSpec e;
      const auto g = named_group(n, p, "sample");
      e.initial_time = time_in_run(n, p, "initial_time");
      e.force = in_.positive(n, p, "force", in_.number(n, p, "force", true).value_or(1));
      if (auto cmp = in_.text(n, p, "compare")) {
        if (*cmp == "hexagonal") e.hexagonal = true;
        else in_.error(n["compare"], join(p, "compare"), "expected hexagonal (the lattice formulas)");
      }
      if (n["top"]) e.top = named_group(n, p, "top");
      if (n["left"] || n["right"]) {
        e.left = named_group(n, p, "left");
        e.right = named_group(n, p, "right");
      }
      e.paper_young = in_.number(n, p, "paper_young");
      e.paper_poisson = in_.number(n, p, "paper_poisson");
      if (g) { e.sample = *g; out.elastic = e; }
    }
    if (const Node n = a["settlement"]; n && in_.check_map(n, join(path, "settlement"), {"group", "initial_time", "center", "half_width", "force", "young_2d", "reference"})) {
      const std::string p = join(path, "settlement");
      SettlementSpec st;
      const auto g = named_group(n, p, "group");
      st.initial_time = time_in_run(n, p, "initial_time");
      st.center = in_.number(n, p, "center", true).value_or(0);
      st.half_width = in_.positive(n, p, "half_width", in_.number(n, p, "half_width", true).value_or(1));
      st.force = in_.number(n, p, "force", true).value_or(0);
      st.young_2d = in_.positive(n, p, "young_2d", in_.number(n, p, "young_2d", true).value_or(1));
      st.reference = in_.positive(n, p, "reference", in_.number(n, p, "reference", true).value_or(1));
      if (g) { st.group = *g; out.settlement = st; }
    }
    if (const Node n = a["repose"]; n && in_.check_map(n, join(path, "repose"), {"group", "bin_width", "base", "paper", "x_range"})) {
      const std::string p = join(path, "repose");
      ReposeSpec r;
      const auto g = named_group(n, p, "group");
      r.bin_width = in_.positive(n, p, "bin_width", in_.number(n, p, "bin_width", true).value_or(1));
      r.base = in_.number(n, p, "base").value_or(0);
      r.paper = in_.number(n, p, "paper");
      if (auto xr = in_.vec2(n, p, "x_range")) {
        r.x_range = *xr;
      }
      if (g) { r.group = *g; out.repose = r; }
    }
  }

  void quantity(const std::string& name, const Node& at, const std::string& path) {
    static const std::map<std::string, Field> fields = {
        {"x", Field::x}, {"y", Field::y}, {"vx", Field::vx}, {"vy", Field::vy},
        {"omega", Field::omega}, {"theta", Field::theta}, {"ux", Field::ux}, {"uy", Field::uy},
        {"fx", Field::fx}, {"fy", Field::fy}, {"torque", Field::torque},
        {"height", Field::height}, {"width", Field::width}};
    Quantity q;
    q.column = name;
    if (name == "kinetic_energy") q.kind = Quantity::Kind::kinetic_energy;
    else if (name == "potential_energy") q.kind = Quantity::Kind::potential_energy;
    else if (name == "contacts") q.kind = Quantity::Kind::contacts;
    else if (name == "bonds") q.kind = Quantity::Kind::bonds;
    else if (name == "max_overlap") q.kind = Quantity::Kind::max_overlap;
    else if (name.rfind("contacts.", 0) == 0) {
      // contacts.<group a>.<group b>: closed contacts between the two groups
      const std::string rest = name.substr(9);
      const auto dot = rest.find('.');
      const auto a = group_ids_.find(rest.substr(0, dot));
      const auto b = dot == std::string::npos ? group_ids_.end() : group_ids_.find(rest.substr(dot + 1));
      if (a == group_ids_.end() || b == group_ids_.end()) {
        in_.error(at, path, "contacts.<group>.<group> names two particle groups; '" + name + "' does not");
        return;
      }
      q.kind = Quantity::Kind::contacts_between;
      q.index = a->second;
      q.index2 = b->second;
    } else {
      // group.<name>.<field> or particle.<index>.<field>
      const auto a = name.find('.'), b = name.rfind('.');
      const std::string head = name.substr(0, a);
      const std::string mid = a != std::string::npos && b > a ? name.substr(a + 1, b - a - 1) : "";
      const std::string tail = b != std::string::npos ? name.substr(b + 1) : "";
      const auto f = fields.find(tail);
      if ((head != "group" && head != "particle") || mid.empty() || f == fields.end()) {
        in_.error(at, path, "unknown quantity '" + name + "' (kinetic_energy, potential_energy, contacts, bonds, max_overlap, "
                            "contacts.<group>.<group>, group.<name>.<field>, particle.<index>.<field>; fields: x y vx vy omega theta ux uy fx fy torque, "
                            "and for groups height width)");
        return;
      }
      q.field = f->second;
      if (head == "particle" && (q.field == Field::height || q.field == Field::width)) {
        in_.error(at, path, "height and width are fields of a group, not of a particle");
        return;
      }
      if (head == "group") {
        q.kind = Quantity::Kind::group;
        auto it = group_ids_.find(mid);
        if (it == group_ids_.end()) {
          in_.error(at, path, "no particle group named '" + mid + "'");
          return;
        }
        q.index = it->second;
      } else {
        q.kind = Quantity::Kind::particle;
        char* end = nullptr;
        const unsigned long long idx = std::strtoull(mid.c_str(), &end, 10);
        if (*end != '\0' || idx >= spec_.scene.particles.size()) {
          in_.error(at, path, "particle index '" + mid + "' is not between 0 and " +
                                  std::to_string(spec_.scene.particles.size() - 1));
          return;
        }
        q.index = static_cast<std::size_t>(idx);
      }
    }
    spec_.quantities.push_back(q);
  }

  YamlReader in_;
  RunSpec spec_;
  NameIds material_ids_, group_ids_;
  bool state_loaded_ = false;
};

}  // namespace

RunSpec load_scene_file(const std::string& path) { return SceneParser(path).parse(); }

RunSpec load_scene_text(const std::string& text, const std::string& path) {
  return SceneParser(path).parse(&text);
}

}  // namespace dssi::runner
