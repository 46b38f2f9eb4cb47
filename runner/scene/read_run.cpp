#include "runner/scene/read_run.hpp"

#include <cmath>

#include "engine/world.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

class RunReader : public SectionReader {
 public:
  using SectionReader::SectionReader;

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


  void stop(const Node& st) {
    if (!in_.check_map(st, "stop", {"kinetic_energy_ratio", "kinetic_energy_below", "after", "max_overlap", "without_rattlers"})) return;
    spec_.stop_without_rattlers = in_.boolean(st, "stop", "without_rattlers").value_or(false);
    if (auto m = in_.number(st, "stop", "max_overlap")) spec_.blow_up.max_overlap = in_.positive(st, "stop", "max_overlap", *m);
    spec_.stop_ratio = in_.non_negative_number(st, "stop", "kinetic_energy_ratio", 0);
    spec_.stop_energy = in_.non_negative_number(st, "stop", "kinetic_energy_below", 0);
    spec_.stop_after = in_.non_negative_number(st, "stop", "after", 0);
    if (spec_.stop_ratio > 0 && spec_.scene.gravity.x == 0 && spec_.scene.gravity.y == 0)
      in_.error(st, "stop.kinetic_energy_ratio", "needs gravity (it compares with the potential energy); use kinetic_energy_below");
    if (spec_.stop_ratio == 0 && spec_.stop_energy == 0 && !st["max_overlap"])
      in_.error(st, "stop", "give kinetic_energy_ratio or kinetic_energy_below");
  }

  void domain(const Node& d) {
    if (!in_.check_map(d, "domain", {"lower", "upper"})) return;
    const auto lo = in_.vec2(d, "domain", "lower", true), hi = in_.vec2(d, "domain", "upper", true);
    if (!lo || !hi) return;
    if ((*hi)[0] <= (*lo)[0] || (*hi)[1] <= (*lo)[1]) in_.error(d["upper"], "domain.upper", "must lie above and right of lower");
    spec_.scene.has_domain = true;
    spec_.scene.domain_lower[0] = (*lo)[0];
    spec_.scene.domain_lower[1] = (*lo)[1];
    spec_.scene.domain_upper[0] = (*hi)[0];
    spec_.scene.domain_upper[1] = (*hi)[1];
  }

  void vtk(const Node& v) {
    if (!in_.check_map(v, "vtk", {"every", "contacts"})) return;
    const double every = in_.positive_number(v, "vtk", "every");
    spec_.vtk_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(every / (spec_.scene.dt > 0 ? spec_.scene.dt : 1))));
    spec_.vtk_contacts = in_.boolean(v, "vtk", "contacts").value_or(false);
  }
};

}  // namespace

void read_accuracy(SceneContext& cx, const Node& root) { RunReader(cx).dt_from_accuracy(root); }
void read_duration(SceneContext& cx, const Node& root) { RunReader(cx).parse_duration(root); }
void read_record(SceneContext& cx, const Node& record) { RunReader(cx).parse_record(record); }
void read_stop(SceneContext& cx, const Node& stop) { RunReader(cx).stop(stop); }
void read_domain(SceneContext& cx, const Node& domain) { RunReader(cx).domain(domain); }
void read_vtk(SceneContext& cx, const Node& vtk) { RunReader(cx).vtk(vtk); }

}  // namespace dssi::runner
