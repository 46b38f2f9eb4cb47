#include "runner/scene/read_walls.hpp"

#include <algorithm>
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
    if (!in_.check_map(e, path, {"name", "material", "segment", "plane", "velocity", "servo"})) return;
    Wall w;
    const auto name = in_.text(e, path, "name", true);
    const auto material = material_id(e, path, "material");
    if (!name || !material) return;
    const auto& walls = spec_.scene.walls;
    if (std::any_of(walls.begin(), walls.end(), [&](const Wall& other) { return other.name == *name; })) {
      in_.error(e["name"], join(path, "name"), "a second wall named '" + *name + "'");
      return;
    }
    if (name->find_first_of(",\n") != std::string::npos) {
      in_.error(e["name"], join(path, "name"), "a wall's name may not hold a comma (state files list walls by name)");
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
    if (const Node s = e["servo"]) {
      if (e["velocity"]) {
        in_.error(s, join(path, "servo"), "a wall has a velocity or a servo, not both");
        return;
      }
      if (!servo(s, join(path, "servo"), w)) return;
    }
    spec_.scene.walls.push_back(w);
  }

  // servo: {force: f(t) N | stress: f(t) Pa | pressure: f(t) Pa, direction: [x, y],
  //         max_speed: m/s, gain_factor: 0.5}
  bool servo(const Node& s, const std::string& p, Wall& w) {
    if (!in_.check_map(s, p, {"force", "stress", "pressure", "direction", "max_speed", "gain_factor"})) return false;
    const int given = int(s["force"].IsDefined()) + int(s["stress"].IsDefined()) + int(s["pressure"].IsDefined());
    if (given != 1) {
      in_.error(s, p, "a servo needs its target as force: N, stress: Pa (on the segment's length) or pressure: Pa (where it bears), one of them");
      return false;
    }
    WallServo& v = w.servo;
    v.on = true;
    v.kind = s["force"] ? WallServo::Target::force : s["stress"] ? WallServo::Target::stress : WallServo::Target::pressure;
    const char* key = s["force"] ? "force" : s["stress"] ? "stress" : "pressure";
    if (v.kind == WallServo::Target::stress && w.kind != Wall::Kind::segment) {
      in_.error(s["stress"], join(p, "stress"), "a stress target needs a segment (its length); give a plane a force or a pressure");
      return false;
    }
    v.target = time_function(s[key], join(p, key));
    const auto d = in_.vec2(s, p, "direction", true);
    if (!d) return false;
    if ((*d)[0] == 0 && (*d)[1] == 0) {
      in_.error(s["direction"], join(p, "direction"), "the direction of advance is zero");
      return false;
    }
    v.dx = (*d)[0], v.dy = (*d)[1];
    v.max_speed = in_.positive_number(s, p, "max_speed");
    v.alpha = in_.positive_number(s, p, "gain_factor", v.alpha);
    if (v.alpha > 1) in_.error(s["gain_factor"], join(p, "gain_factor"), "must be at most 1 (the error would overshoot)");
    return true;
  }
};

}  // namespace

void read_walls(SceneContext& cx, const YAML::Node& list) { WallsReader(cx).read(list); }

}  // namespace dssi::runner
