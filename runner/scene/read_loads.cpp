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
