#include "runner/scene/read_loads.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

class LoadsReader : public SectionReader {
 public:
  using SectionReader::SectionReader;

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

};

}  // namespace

void read_loads(SceneContext& cx, const Node& list) { LoadsReader(cx).parse_loads(list); }
void read_motion(SceneContext& cx, const Node& list) { LoadsReader(cx).parse_motions(list); }

}  // namespace dssi::runner
