#include "runner/checkpoint_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "runner/atomic_file.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner {
namespace {

double number(const StateRow& r, std::size_t k) {
  if (k < r.cells.size())
    if (auto v = parse_number(r.cells[k])) return *v;
  throw std::runtime_error(r.where + ": expected a finite number in column " + std::to_string(k + 1));
}

void need_cells(const StateRow& r, std::size_t n) {
  if (r.cells.size() != n) throw std::runtime_error(fmt::format("{}: expected {} fields, got {}", r.where, n, r.cells.size()));
}

const StateRows& section(const std::map<std::string, StateRows>& extra, const std::string& name, const std::filesystem::path& path) {
  static const StateRows none;
  const auto it = extra.find(name);
  if (it == extra.end()) {
    if (name == "run" || name == "reference") throw std::runtime_error(path.string() + ": not a checkpoint (no '" + name + "' section)");
    return none;
  }
  return it->second;
}

}  // namespace

std::string scene_text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

void write_checkpoint(const std::filesystem::path& path, const World& w, const RunProgress& progress) {
  const Particles& p = w.particles();
  const CellState& cell = w.cell();
  const WallSet& walls = w.walls();
  std::vector<StateSection> extra;
  StateSection run{"run", "key,value", {}};
  run.rows = {"scene_file," + progress.scene_file, "scene_hash," + progress.scene_hash,
              fmt::format("step,{}", w.step_count()), fmt::format("escaped,{}", w.escaped()),
              fmt::format("series_rows,{}", progress.series_rows), fmt::format("watch_last_ke,{}", progress.watch_last_ke),
              fmt::format("watch_growing,{}", progress.watch_growing), fmt::format("checkpoint_every,{}", progress.checkpoint_every),
              fmt::format("cell_length0_x,{}", cell.length0[0]),
              fmt::format("cell_length0_y,{}", cell.length0[1])};
  extra.push_back(std::move(run));
  // by the scene's numbers, as the particles are; `place`: where the engine keeps the particle,
  // which the resumed run must keep too, to sum in the same order (World::ids)
  StateSection ref{"reference", "i,x0,y0,image_x,image_y,place", {}};
  ref.rows.reserve(p.size());
  for (std::size_t id = 0; id < p.size(); ++id) {
    const std::size_t i = w.index_of(id);
    ref.rows.push_back(fmt::format("{},{},{},{},{},{}", id, p.x0[i], p.y0[i], cell.image_x.empty() ? 0 : cell.image_x[i],
                                   cell.image_y.empty() ? 0 : cell.image_y[i], i));
  }
  extra.push_back(std::move(ref));
  StateSection wm{"wall_motion", "wall,ax,ay,bx,by,vx,vy,ux,uy,servo_stiffness", {}};
  for (std::size_t k = 0; k < walls.walls.size(); ++k) {
    const Wall& wl = walls.walls[k];
    wm.rows.push_back(fmt::format("{},{},{},{},{},{},{},{},{},{}", wl.name, wl.ax, wl.ay, wl.bx, wl.by, wl.vx, wl.vy,
                                  walls.ux[k], walls.uy[k], walls.servo_stiffness[k]));
  }
  extra.push_back(std::move(wm));
  StateSection snaps{"snapshots", "key,time,cell_length_x,cell_length_y,cell_stress_xx,cell_stress_yy", {}};
  // by the scene's ids (a checkpoint of an older build, in the engine's order under another
  // section's name, is refused: its snapshots then hold no particles)
  StateSection snap_p{"snapshot_particles_by_id", "key,id,x,y", {}};
  StateSection snap_w{"snapshot_walls", "key,k,ux,uy", {}};
  for (const auto& [key, s] : progress.snapshots) {
    snaps.rows.push_back(fmt::format("{},{},{},{},{},{}", key, s.time, s.cell_length[0], s.cell_length[1], s.cell_stress[0], s.cell_stress[1]));
    for (std::size_t i = 0; i < s.x.size(); ++i) snap_p.rows.push_back(fmt::format("{},{},{},{}", key, i, s.x[i], s.y[i]));
    for (std::size_t k = 0; k < s.wall_ux.size(); ++k) snap_w.rows.push_back(fmt::format("{},{},{},{}", key, k, s.wall_ux[k], s.wall_uy[k]));
  }
  extra.push_back(std::move(snaps));
  extra.push_back(std::move(snap_p));
  extra.push_back(std::move(snap_w));
  StateSection frames{"frames", "kind,time,file", {}};
  for (const auto& [t, f] : progress.particle_frames) frames.rows.push_back(fmt::format("particles,{},{}", t, f));
  for (const auto& [t, f] : progress.contact_frames) frames.rows.push_back(fmt::format("contacts,{},{}", t, f));
  extra.push_back(std::move(frames));
  write_file_atomically(path, state_text(w, extra));
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  std::map<std::string, StateRows> extra;
  Checkpoint c;
  c.state = read_state(path, &extra);
  const std::size_t n = c.state.particles.size();
  std::map<std::string, const StateRow*> run;
  for (const auto& r : section(extra, "run", path)) {
    if (r.cells.size() < 2) throw std::runtime_error(r.where + ": expected key,value");
    run[r.cells[0]] = &r;
  }
  auto value = [&](const std::string& key) -> const StateRow& {
    const auto it = run.find(key);
    if (it == run.end()) throw std::runtime_error(path.string() + ": the checkpoint's run section has no '" + key + "'");
    return *it->second;
  };
  auto whole = [&](const std::string& key) {
    const double v = number(value(key), 1);
    if (v < 0 || v != std::floor(v)) throw std::runtime_error(value(key).where + ": " + key + " must be a whole number");
    return static_cast<std::uint64_t>(v);
  };
  {
    // a scene path may hold commas: everything after the key is the value
    const StateRow& r = value("scene_file");
    std::string file;
    for (std::size_t k = 1; k < r.cells.size(); ++k) file += (k > 1 ? "," : "") + r.cells[k];
    c.progress.scene_file = file;
  }
  c.progress.scene_hash = value("scene_hash").cells[1];
  c.resume.step = whole("step");
  c.resume.escaped = whole("escaped");
  c.progress.series_rows = static_cast<std::size_t>(whole("series_rows"));
  c.progress.watch_last_ke = number(value("watch_last_ke"), 1);
  c.progress.watch_growing = static_cast<int>(whole("watch_growing"));
  c.progress.checkpoint_every = number(value("checkpoint_every"), 1);
  c.resume.cell_length0[0] = number(value("cell_length0_x"), 1);
  c.resume.cell_length0[1] = number(value("cell_length0_y"), 1);
  const StateRows& ref = section(extra, "reference", path);
  if (ref.size() != n) throw std::runtime_error(fmt::format("{}: the reference section has {} rows for {} particles", path.string(), ref.size(), n));
  // a checkpoint without the place column came from a build that kept the scene's order
  const bool placed = n > 0 && ref[0].cells.size() == 6;
  c.resume.order.resize(n);
  std::vector<std::uint8_t> taken(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    need_cells(ref[i], placed ? 6 : 5);
    if (number(ref[i], 0) != static_cast<double>(i)) throw std::runtime_error(ref[i].where + ": reference rows must follow the particles, in order");
    c.resume.x0.push_back(number(ref[i], 1));
    c.resume.y0.push_back(number(ref[i], 2));
    c.resume.image_x.push_back(static_cast<std::int32_t>(number(ref[i], 3)));
    c.resume.image_y.push_back(static_cast<std::int32_t>(number(ref[i], 4)));
    const double place = placed ? number(ref[i], 5) : static_cast<double>(i);
    if (place < 0 || place >= static_cast<double>(n) || place != std::floor(place) || taken[static_cast<std::size_t>(place)]++)
      throw std::runtime_error(ref[i].where + ": place must be a particle index that no other row holds");
    c.resume.order[static_cast<std::size_t>(place)] = static_cast<std::uint32_t>(i);
  }
  for (const auto& r : section(extra, "wall_motion", path)) {
    need_cells(r, 10);
    c.resume.walls.push_back({r.cells[0], number(r, 1), number(r, 2), number(r, 3), number(r, 4), number(r, 5),
                              number(r, 6), number(r, 7), number(r, 8), number(r, 9)});
  }
  for (const auto& r : section(extra, "snapshots", path)) {
    need_cells(r, 6);
    Snapshot& s = c.progress.snapshots[number(r, 0)];
    s.time = number(r, 1);
    s.cell_length[0] = number(r, 2);
    s.cell_length[1] = number(r, 3);
    s.cell_stress[0] = number(r, 4);
    s.cell_stress[1] = number(r, 5);
  }
  auto snapshot_of = [&](const StateRow& r) -> Snapshot& {
    const auto it = c.progress.snapshots.find(number(r, 0));
    if (it == c.progress.snapshots.end()) throw std::runtime_error(r.where + ": a snapshot row of no snapshot");
    return it->second;
  };
  for (const auto& r : section(extra, "snapshot_particles_by_id", path)) {
    need_cells(r, 4);
    Snapshot& s = snapshot_of(r);
    s.x.push_back(number(r, 2));
    s.y.push_back(number(r, 3));
  }
  for (const auto& r : section(extra, "snapshot_walls", path)) {
    need_cells(r, 4);
    Snapshot& s = snapshot_of(r);
    s.wall_ux.push_back(number(r, 2));
    s.wall_uy.push_back(number(r, 3));
  }
  for (const auto& [key, s] : c.progress.snapshots)
    if (s.x.size() != n) throw std::runtime_error(fmt::format("{}: the snapshot at t = {} s holds {} particles, not {}", path.string(), key, s.x.size(), n));
  for (const auto& r : section(extra, "frames", path)) {
    need_cells(r, 3);
    auto& list = r.cells[0] == "contacts" ? c.progress.contact_frames : c.progress.particle_frames;
    list.emplace_back(number(r, 1), r.cells[2]);
  }
  return c;
}

}  // namespace dssi::runner
