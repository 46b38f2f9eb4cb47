// `analysis: {repose: ...}`: the angle of repose of a heap, each side fitted to its surface grains.
#include "runner/study/study.hpp"

#include "runner/analysis/repose.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct ReposeSpec {
  std::uint16_t group = 0;
  double bin_width = 0, base = 0;
  std::optional<std::array<double, 2>> x_range;  // only the particles within this range of x
  std::optional<double> paper;
};

std::vector<StudyResult> results_of(const ReposeSpec& s, const StudyInputs& in) {
  const World& w = in.world;
  const Particles& p = in.world.particles();
  std::vector<StudyResult> out;
  std::vector<double> xs, ys, rs;
  // only grains above the base can be on the heap's surface: a grain fallen away below it
  // would otherwise move where the bins start (the bin phase moved the angle by 1 degree)
  for (auto i : w.groups().of(s.group)) {
    if (s.x_range && (p.x[i] < (*s.x_range)[0] || p.x[i] > (*s.x_range)[1])) continue;
    if (p.y[i] + p.radius[i] <= s.base) continue;
    xs.push_back(p.x[i]);
    ys.push_back(p.y[i]);
    rs.push_back(p.radius[i]);
  }
  const auto r = analysis::angle_of_repose(xs, ys, rs, s.bin_width, s.base,
                                           s.x_range ? std::optional<double>((*s.x_range)[0]) : std::nullopt);
  out.push_back({"repose_angle", "deg", r.mean_deg, s.paper, std::nullopt});
  out.push_back({"repose_left", "deg", r.left_deg, s.paper, std::nullopt});
  out.push_back({"repose_right", "deg", r.right_deg, s.paper, std::nullopt});
  return out;
}

}  // namespace

std::optional<Study> read_repose(SectionReader& reader, const Node& n, const std::string& p) {
  YamlReader& in_ = reader.in();
  ReposeSpec r;
  const auto g = reader.named_group(n, p, "group");
  r.bin_width = in_.positive_number(n, p, "bin_width");
  r.base = in_.number(n, p, "base").value_or(0);
  r.paper = in_.number(n, p, "paper");
  r.x_range = in_.vec2(n, p, "x_range");
  if (!g) return std::nullopt;
  r.group = *g;
  return make_study(r, results_of);
}

}  // namespace dssi::runner
