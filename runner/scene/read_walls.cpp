#include "runner/scene/read_walls.hpp"

#include <cmath>

namespace dssi::runner {
namespace {

using YAML::Node;

class WallsReader : public SectionReader {
 public:
  using SectionReader::SectionReader;

  void read(const Node& list) {
    if (!list.IsSequence()) {
      in_.error(list, "walls", "expected a list of walls");
      return;
    }
    for (std::size_t k = 0; k < list.size(); ++k) wall(list[k], "walls[" + std::to_string(k) + "]");
  }

 private:
  void wall(const Node& e, const std::string& path) {
    if (!in_.check_map(e, path, {"name", "material", "segment", "plane", "velocity"})) return;
    Wall w;
    const auto name = in_.text(e, path, "name", true);
    const auto material = material_id(e, path, "material");
    if (!name || !material) return;
    if (wall_ids_.count(*name)) {
      in_.error(e["name"], join(path, "name"), "a second wall named '" + *name + "'");
      return;
    }
    w.name = *name;
    w.material = *material;
    if (e["segment"] && e["plane"]) {
      in_.error(e["plane"], path, "a wall is a segment or a plane, not both");
      return;
    }
    if (const Node s = e["segment"]) {
      const std::string p = join(path, "segment");
      if (!in_.check_map(s, p, {"from", "to"})) return;
      const auto a = in_.vec2(s, p, "from", true), b = in_.vec2(s, p, "to", true);
      if (!a || !b) return;
      if ((*a)[0] == (*b)[0] && (*a)[1] == (*b)[1]) {
        in_.error(s["to"], join(p, "to"), "the segment has no length (from = to)");
        return;
      }
      w.kind = Wall::Kind::segment;
      w.ax = (*a)[0], w.ay = (*a)[1], w.bx = (*b)[0], w.by = (*b)[1];
    } else if (const Node h = e["plane"]) {
      const std::string p = join(path, "plane");
      if (!in_.check_map(h, p, {"point", "normal"})) return;
      const auto a = in_.vec2(h, p, "point", true), n = in_.vec2(h, p, "normal", true);
      if (!a || !n) return;
      if ((*n)[0] == 0 && (*n)[1] == 0) {
        in_.error(h["normal"], join(p, "normal"), "the normal is zero (it points from the solid into the particles' side)");
        return;
      }
      w.kind = Wall::Kind::half_plane;
      w.ax = (*a)[0], w.ay = (*a)[1];
      w.nx = (*n)[0], w.ny = (*n)[1];
    } else {
      in_.error(e, path, "a wall needs a segment: {from, to} or a plane: {point, normal}");
      return;
    }
    if (auto v = in_.vec2(e, path, "velocity")) w.vx = (*v)[0], w.vy = (*v)[1];
    wall_ids_[w.name] = static_cast<std::uint16_t>(spec_.scene.walls.size());
    spec_.scene.walls.push_back(w);
  }
};

}  // namespace

void read_walls(SceneContext& cx, const YAML::Node& list) { WallsReader(cx).read(list); }

}  // namespace dssi::runner
