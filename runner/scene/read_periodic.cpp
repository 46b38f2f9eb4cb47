#include "runner/scene/read_periodic.hpp"

#include <fmt/format.h>

namespace dssi::runner {
namespace {

using YAML::Node;

class PeriodicReader : public SectionReader {
 public:
  using SectionReader::SectionReader;

  void read(const Node& section) {
    if (!in_.check_map(section, "periodic", {"x", "y"})) return;
    saved_ = spec_.scene.saved_cell ? &*spec_.scene.saved_cell : nullptr;
    if (!section["x"] && !section["y"]) {
      in_.error(section, "periodic", "give the periodic axes: x: {from, to}, y: {from, to} or both");
      return;
    }
    PeriodicCell& cell = spec_.scene.periodic;
    for (int a = 0; a < 2; ++a) {
      const char* name = a == 0 ? "x" : "y";
      if (const Node n = section[name]) axis(n, join("periodic", name), a, cell);
    }
    const bool both = cell.periodic[0] && cell.periodic[1];
    for (int a = 0; a < 2; ++a)
      if (cell.periodic[a] && cell.control[a].kind == CellAxisControl::Kind::stress && !both)
        in_.error(section[a == 0 ? "x" : "y"]["stress"], join(join("periodic", a == 0 ? "x" : "y"), "stress"),
                  "a stress servo needs both axes periodic: its stress is over the cell's area");
    if (saved_)
      for (int a = 0; a < 2; ++a)
        if (saved_->periodic[a] != cell.periodic[a])
          in_.error(section, "periodic",
                    fmt::format("the state was saved in a cell periodic along {}: this scene's cell must have the same axes", a == 0 ? "x" : "y"));
    inside(section, cell);
  }

  // Where the scene's particles come from a state saved in a periodic cell, the cell's bounds
  // come from it too (where the saved run left them), and `from`, `to` must be left out.
  const CellState* saved_ = nullptr;

 private:
  void axis(const Node& n, const std::string& path, int a, PeriodicCell& cell) {
    if (!in_.check_map(n, path, {"from", "to", "strain_rate", "stress", "max_strain_rate", "gain_factor"})) return;
    if (saved_ && saved_->periodic[a]) {
      if (n["from"] || n["to"]) {
        in_.error(n["from"] ? n["from"] : n["to"], path, "the particles come from a state saved in a periodic cell: the cell's bounds come from it (leave out from and to)");
        return;
      }
      cell.lower[a] = saved_->centre[a] - 0.5 * saved_->length[a];
      cell.upper[a] = saved_->centre[a] + 0.5 * saved_->length[a];
    } else {
      const auto from = in_.number(n, path, "from", true), to = in_.number(n, path, "to", true);
      if (!from || !to) return;
      if (!(*to > *from)) {
        in_.error(n["to"], join(path, "to"), "the cell's upper bound must lie above `from`");
        return;
      }
      cell.lower[a] = *from;
      cell.upper[a] = *to;
    }
    cell.periodic[a] = true;
    CellAxisControl& c = cell.control[a];
    if (n["strain_rate"] && n["stress"]) {
      in_.error(n["stress"], path, "an axis has a strain_rate or a stress, not both");
      return;
    }
    if (n["strain_rate"]) {
      c.kind = CellAxisControl::Kind::strain_rate;
      c.strain_rate = time_function(n["strain_rate"], join(path, "strain_rate"));
    } else if (n["stress"]) {
      c.kind = CellAxisControl::Kind::stress;
      c.target = time_function(n["stress"], join(path, "stress"));
      c.max_strain_rate = in_.positive_number(n, path, "max_strain_rate");
      c.alpha = in_.positive_number(n, path, "gain_factor", c.alpha);
      if (c.alpha > 1) in_.error(n["gain_factor"], join(path, "gain_factor"), "must be at most 1 (the error would overshoot)");
    }
    for (const char* k : {"max_strain_rate", "gain_factor"})
      if (n[k] && !n["stress"]) in_.error(n[k], join(path, k), "only a stress servo takes this key");
  }

  // Every centre must start inside the cell: a disk outside would be wrapped onto others.
  void inside(const Node& section, const PeriodicCell& cell) {
    if (saved_) return;  // the saved run kept them inside its cell (World takes its bounds exactly)
    const Particles& p = spec_.scene.particles;
    for (int a = 0; a < 2; ++a) {
      if (!cell.periodic[a]) continue;
      const auto& c = a == 0 ? p.x : p.y;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (!(c[i] >= cell.lower[a] && c[i] < cell.upper[a])) {
          const char* name = a == 0 ? "x" : "y";
          in_.error(section[name], join("periodic", name),
                    fmt::format("particle {} has {} = {}, outside the cell [{}, {}): place the particles inside it", i, name,
                                c[i], cell.lower[a], cell.upper[a]));
          break;
        }
    }
  }
};

}  // namespace

void read_periodic(SceneContext& cx, const YAML::Node& section) { PeriodicReader(cx).read(section); }

}  // namespace dssi::runner
