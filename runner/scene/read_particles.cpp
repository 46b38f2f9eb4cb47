#include "runner/scene/read_particles.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "runner/generators.hpp"
#include "runner/state_file.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

class ParticlesReader : public SectionReader {
 public:
  using SectionReader::SectionReader;

  void read(const Node& list) {
    if (!list || !list.IsSequence() || list.size() == 0) {
      in_.error(list, "particles", "expected a list of particle generators (" + generator_names() + ")");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = "particles[" + std::to_string(k) + "]";
      const Node item = list[k];
      if (!item.IsMap() || item.size() != 1) {
        in_.error(item, path, "expected one generator (" + generator_names() + ")");
        continue;
      }
      const std::string kind = item.begin()->first.as<std::string>();
      const Node g = item.begin()->second;
      spec_.particle_sources.emplace_back(spec_.scene.particles.size(), path + "." + kind);
      const std::string gp = path + "." + kind;
      const auto* generator = std::find_if(std::begin(kGenerators), std::end(kGenerators),
                                           [&](const Generator& gen) { return kind == gen.name; });
      if (generator == std::end(kGenerators))
        in_.error(item.begin()->first, path, "unknown generator '" + kind + "' (" + generator_names() + ")");
      else
        (this->*(generator->read))(g, gp);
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
    return in_.positive_number(g, path, "radius");
  }

  int count(const Node& g, const std::string& path, const char* key) {
    const auto v = in_.integer(g, path, key, true).value_or(1);
    if (v < 1) in_.error(g[key], join(path, key), "must be at least 1");
    if (v > std::numeric_limits<int>::max()) {
      in_.error(g[key], join(path, key), fmt::format("{} is more than the {} a generator makes", v, std::numeric_limits<int>::max()));
      return 1;
    }
    return static_cast<int>(std::max<long long>(v, 1));
  }

  // A generator asked for more disks than this machine could hold is refused before it
  // allocates them, with the estimate: a run keeps about 300 B per disk (docs/performance.md,
  // memory: 294 B at 1,000,000 disks), and the scene holds a copy of them as it is read.
  bool fits_in_memory(const Node& g, const std::string& path, double disks) {
    constexpr double kBytesPerDisk = 300 + sizeof(ParticleSpec);
    const double need = disks * kBytesPerDisk;
    const double have = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    if (have > 0 && need > have) {
      in_.error(g, path, fmt::format("{:.3g} disks would need about {:.3g} GB ({} B each), more than this machine's {:.3g} GB",
                                     disks, need / 1e9, kBytesPerDisk, have / 1e9));
      return false;
    }
    return true;
  }

#define DSSI_COMMON_KEYS "material", "group", "fixed", "vx", "vy", "omega"

  void row(const Node& g, const std::string& path) {
    if (!in_.check_map(g, path, {DSSI_COMMON_KEYS, "start", "count", "radius", "spacing", "direction"})) return;
    const Common c = common(g, path, false);
    const auto start = in_.vec2(g, path, "start", true).value_or(std::array<double, 2>{0, 0});
    const auto dir = in_.vec2(g, path, "direction").value_or(std::array<double, 2>{1, 0});
    const double r = radius(g, path);
    const double spacing = in_.number(g, path, "spacing").value_or(2 * r);
    const int n = count(g, path, "count");
    if (!fits_in_memory(g, path, n)) return;
    add(make_row(start[0], start[1], dir[0], dir[1], n, r, spacing), c);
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
    const int columns = count(g, path, "columns"), rows = count(g, path, "rows");
    if (!fits_in_memory(g, path, static_cast<double>(columns) * static_cast<double>(rows))) return;
    auto geom = make_lattice(kind == "hexagonal", origin[0], origin[1], columns, rows, r, spacing, jitter,
                             static_cast<std::uint64_t>(seed), shifted);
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
    if (!fits_in_memory(g, path, n)) return;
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
    for (const auto& w : st.warnings) spec_.warnings.push_back(join(path, "file") + ": " + w);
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
    spec_.scene.wall_history = st.walls;
    spec_.scene.saved_cell = st.cell;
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
    kept.cell = st.cell;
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
    for (auto c : st.walls)
      if (new_index[c.i] >= 0) {
        c.i = static_cast<std::uint32_t>(new_index[c.i]);
        kept.walls.push_back(c);
      }
    st = std::move(kept);
  }


 private:
  // The generators a `particles:` item may name, each with its reader.
  struct Generator {
    const char* name;
    void (ParticlesReader::*read)(const Node& g, const std::string& path);
  };
  static constexpr Generator kGenerators[] = {
      {"row", &ParticlesReader::row},       {"lattice", &ParticlesReader::lattice}, {"box", &ParticlesReader::box},
      {"disk", &ParticlesReader::single},   {"disks", &ParticlesReader::many},      {"random", &ParticlesReader::random},
      {"state", &ParticlesReader::state},
  };
  static std::string generator_names() {
    std::string out;
    for (const auto& g : kGenerators) out += (out.empty() ? "" : ", ") + std::string(g.name);
    return out;
  }
};

}  // namespace

void read_particles(SceneContext& cx, const Node& list) { ParticlesReader(cx).read(list); }

}  // namespace dssi::runner
