// `analysis: {elastic: ...}`: Young's modulus and Poisson's ratio of a sample loaded on its top,
// from its extents or its boundaries, with the affine fit of its interior as a cross-check.
#include "runner/study/study.hpp"

#include <algorithm>

#include "runner/analysis/elastic.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct ElasticSpec {
  std::uint16_t sample = 0;   // group whose height and width are measured
  double initial_time = 0;    // before the load
  // N, the load increment on the top: positive adds compression; negative takes it off, the
  // unloading branch, which a sample loaded to its state along a plastic path answers elastically
  double force = 0;
  bool hexagonal = false;     // compare with the lattice formulas of the sample's material
  // Biaxial tests: the height change from the platen's mean y and the width change from the
  // walls' mean x, instead of from the sample's outer particles. Each is a particle group, or a
  // flat wall (its displacement).
  struct Boundary {
    std::optional<std::uint16_t> group;
    std::optional<std::size_t> wall;
    [[nodiscard]] bool given() const { return group || wall; }
  };
  Boundary top, left, right;
  std::optional<double> paper_young, paper_poisson;
};

std::vector<StudyResult> results_of(const ElasticSpec& s, const StudyInputs& in) {
  const World& w = in.world;
  const Particles& p = in.world.particles();
  const auto& snapshots = in.snapshots;
  std::vector<StudyResult> out;
  const auto m = w.groups().of(s.sample);
  const Snapshot& before = snapshot_at(snapshots, s.initial_time, in.world);
  const Extent e0 = extent_of(before.x, before.y, p.radius, m), e1 = extent_of(p.x, p.y, p.radius, m);
  const double thickness = w.scene().thickness;
  // the changes of height and width: from the boundaries when the scene names them
  auto mean = [&](std::span<const double> v, std::uint16_t g) {
    double sum = 0;
    const auto members = w.groups().of(g);
    for (auto i : members) sum += v[i];
    return sum / static_cast<double>(members.size());
  };
  // a boundary's position along x (axis 0) or y, now or at initial_time: a group's mean, or a
  // wall's displacement (a wall's offset cancels in the differences below)
  auto at = [&](const ElasticSpec::Boundary& b, int axis, bool now) {
    if (b.wall) {
      const auto& u = axis == 0 ? (now ? w.walls().ux : before.wall_ux) : (now ? w.walls().uy : before.wall_uy);
      return u[*b.wall];
    }
    const std::span<const double> v = axis == 0 ? (now ? std::span<const double>(p.x) : before.x)
                                                : (now ? std::span<const double>(p.y) : before.y);
    return mean(v, *b.group);
  };
  const double dh = s.top.given() ? at(s.top, 1, true) - at(s.top, 1, false) : e1.height() - e0.height();
  const double dw = s.left.given() && s.right.given()
                        ? (at(s.right, 0, true) - at(s.left, 0, true)) - (at(s.right, 0, false) - at(s.left, 0, false))
                        : e1.width() - e0.width();
  const auto c = analysis::elastic_from_sample(s.force, e0.width() * thickness, e0.height(),
                                               e0.height() + dh, e0.width(), e0.width() + dw);
  std::optional<double> e_hex, nu_hex;
  if (s.hexagonal) {
    // the lattice formulas are those of linear springs (verification note 5)
    const ContactParams& cp = w.pairs()(p.material[m.front()], p.material[m.front()]);
    if (cp.model[contact::kNormal] == contact::IndexOf<contact::NormalModels, contact::LinearNormal>::value) {
      const double k_n = cp.get<contact::LinearNormal>().k_n, k_t = cp.get<contact::LinearTangential>().k_t;
      e_hex = analysis::hexagonal_young(k_n, k_t, thickness);
      nu_hex = analysis::hexagonal_poisson(k_n, k_t);
    }
  }
  out.push_back({"young_modulus", "Pa", c.young, s.paper_young, e_hex});
  out.push_back({"poisson_ratio", "-", c.poisson, s.paper_poisson, nu_hex});
  // cross-check: affine fit of the displacements of the particles away from the free edges
  std::vector<double> xs, ys, ux, uy;
  double r_max = 0;
  for (auto i : m) r_max = std::max(r_max, p.radius[i]);
  const double margin = 4 * r_max;
  for (auto i : m) {
    if (before.x[i] < e0.x_lo + margin || before.x[i] > e0.x_hi - margin ||
        before.y[i] < e0.y_lo + margin || before.y[i] > e0.y_hi - margin)
      continue;
    xs.push_back(before.x[i]);
    ys.push_back(before.y[i]);
    ux.push_back(p.x[i] - before.x[i]);
    uy.push_back(p.y[i] - before.y[i]);
  }
  if (xs.size() >= 3) {
    const auto g = analysis::fit_displacement_gradient(xs, ys, ux, uy);
    const double stress = s.force / (e0.width() * thickness);
    out.push_back({"young_modulus_affine", "Pa", stress / -g.h[1][1], s.paper_young, e_hex});
    out.push_back({"poisson_ratio_affine", "-", -g.h[0][0] / g.h[1][1], s.paper_poisson, nu_hex});
  }
  return out;
}

}  // namespace

std::optional<Study> read_elastic(SectionReader& r, const Node& n, const std::string& p) {
  YamlReader& in_ = r.in();
  ElasticSpec e;
  const auto g = r.named_group(n, p, "sample");
  e.initial_time = r.time_in_run(n, p, "initial_time");
  e.force = in_.number(n, p, "force", true).value_or(0);
  if (n["force"] && e.force == 0)
    in_.error(n["force"], join(p, "force"), "must not be zero (a load increment, or a negative one: an unloading)");
  if (auto cmp = in_.text(n, p, "compare")) {
    if (*cmp == "hexagonal") e.hexagonal = true;
    else in_.error(n["compare"], join(p, "compare"), "expected hexagonal (the lattice formulas)");
  }
  // a boundary: a flat wall of that name, else a particle group
  auto boundary = [&](const char* key) {
    ElasticSpec::Boundary b;
    const auto name = in_.text(n, p, key, true);
    if (!name) return b;
    const auto& walls = r.spec().scene.walls;
    const auto it = std::find_if(walls.begin(), walls.end(), [&](const Wall& wall) { return wall.name == *name; });
    if (it != walls.end()) b.wall = static_cast<std::size_t>(it - walls.begin());
    else b.group = r.named_group(n, p, key);
    return b;
  };
  if (n["top"]) e.top = boundary("top");
  if (n["left"] || n["right"]) {
    e.left = boundary("left");
    e.right = boundary("right");
  }
  e.paper_young = in_.number(n, p, "paper_young");
  e.paper_poisson = in_.number(n, p, "paper_poisson");
  if (!g) return std::nullopt;
  e.sample = *g;
  return make_study(e, results_of, {e.initial_time});
}

}  // namespace dssi::runner
