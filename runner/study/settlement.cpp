// `analysis: {settlement: ...}`: the settlement profile of a strip load against the elastic half-
// plane (Poulos), written to profile.csv.
#include "runner/study/study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "runner/analysis/settlement.hpp"
#include "runner/atomic_file.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct SettlementSpec {
  std::uint16_t group = 0;    // soil group whose top layer is the surface
  double initial_time = 0;    // the surface and its reference heights are taken here
  double center = 0, half_width = 0, force = 0;  // strip load: total force (N) over 2a
  double young_2d = 0, reference = 0;            // E_2D of the soil, reference distance D
};

std::vector<StudyResult> results_of(const SettlementSpec& s, const StudyInputs& in) {
  const World& w = in.world;
  const Particles& p = in.world.particles();
  const auto& snapshots = in.snapshots;
  const std::string& dir = in.dir;
  std::vector<StudyResult> out;
  const Snapshot& before = snapshot_at(snapshots, s.initial_time, in.world);
  // the top layer: the highest particle of the group in each bin one diameter wide
  const auto m = w.groups().of(s.group);
  double r_max = 0, x_lo = kInf;
  for (auto i : m) {
    r_max = std::max(r_max, p.radius[i]);
    x_lo = std::min(x_lo, before.x[i]);
  }
  std::map<long, std::uint32_t> top;
  for (auto i : m) {
    const long bin = std::lround(std::floor((before.x[i] - x_lo) / (2 * r_max)));
    auto it = top.find(bin);
    if (it == top.end() || before.y[i] + p.radius[i] > before.y[it->second] + p.radius[it->second]) top[bin] = i;
  }
  std::vector<double> xs, ws;
  std::string csv = "x_relative,settlement,elastic\n";
  for (const auto& [bin, i] : top) {
    xs.push_back(before.x[i] - s.center);
    ws.push_back(before.y[i] - p.y[i]);  // settlement, positive downward
  }
  const double pressure = s.force / (2 * s.half_width * w.scene().thickness);
  const auto err = analysis::compare_with_strip(xs, ws, s.half_width, pressure, s.young_2d, s.reference);
  // the measured profile shifted to zero at |x| = D, like the elastic one
  const double shift = [&] {
    double best = kInf, val = 0;
    for (std::size_t k = 0; k < xs.size(); ++k)
      if (std::abs(std::abs(xs[k]) - s.reference) < best) {
        best = std::abs(std::abs(xs[k]) - s.reference);
        val = ws[k];
      }
    return val;
  }();
  for (std::size_t k = 0; k < xs.size(); ++k)
    csv += fmt::format("{},{},{}\n", xs[k], ws[k] - shift,
                       analysis::strip_settlement(xs[k], s.half_width, pressure, s.young_2d, s.reference));
  write_file_atomically(std::filesystem::path(dir) / "profile.csv", csv);
  out.push_back({"settlement_rms_error", "m", err.rms, std::nullopt, std::nullopt});
  out.push_back({"settlement_relative_error", "-", err.relative, std::nullopt, std::nullopt});
  out.push_back({"settlement_elastic_peak", "m", err.peak, std::nullopt, std::nullopt});
  return out;
}

}  // namespace

std::optional<Study> read_settlement(SectionReader& r, const Node& n, const std::string& p) {
  YamlReader& in_ = r.in();
  SettlementSpec st;
  const auto g = r.named_group(n, p, "group");
  st.initial_time = r.time_in_run(n, p, "initial_time");
  st.center = in_.number(n, p, "center", true).value_or(0);
  st.half_width = in_.positive_number(n, p, "half_width");
  st.force = in_.number(n, p, "force", true).value_or(0);
  st.young_2d = in_.positive_number(n, p, "young_2d");
  st.reference = in_.positive_number(n, p, "reference");
  if (!g) return std::nullopt;
  st.group = *g;
  return make_study(st, results_of, {st.initial_time});
}

}  // namespace dssi::runner
