#include "runner/study/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace dssi::runner {

// Each analysis's reader, in runner/study/<name>.cpp.
std::optional<Study> read_natural_frequency(SectionReader& r, const YAML::Node& n, const std::string& path);
std::optional<Study> read_steady_response(SectionReader& r, const YAML::Node& n, const std::string& path);
std::optional<Study> read_mean(SectionReader& r, const YAML::Node& n, const std::string& path);
std::optional<Study> read_uplift(SectionReader& r, const YAML::Node& n, const std::string& path);
std::optional<Study> read_elastic(SectionReader& r, const YAML::Node& n, const std::string& path);
std::optional<Study> read_elastic_cell(SectionReader& r, const YAML::Node& n, const std::string& path);
std::optional<Study> read_settlement(SectionReader& r, const YAML::Node& n, const std::string& path);
std::optional<Study> read_repose(SectionReader& r, const YAML::Node& n, const std::string& path);

namespace {

using YAML::Node;

// The analyses a scene may ask for, in the order they are read and evaluated (reading may add
// recorded quantities, so the order fixes series.csv's columns).
struct StudyKind {
  const char* name;
  std::vector<std::string_view> keys;
  std::optional<Study> (*read)(SectionReader& r, const Node& n, const std::string& path);
};

const std::vector<StudyKind>& study_kinds() {
  static const std::vector<StudyKind> kinds = {
    {"natural_frequency", {"quantity", "from", "to", "min_frequency", "paper", "analytic"}, &read_natural_frequency},
    {"steady_response", {"quantity", "frequency", "from", "to", "phase_origin", "analytic"}, &read_steady_response},
    {"mean", {"quantity", "from", "to", "name", "analytic"}, &read_mean},
    {"uplift", {"quantity", "reference_time"}, &read_uplift},
    {"elastic", {"sample", "initial_time", "force", "compare", "paper_young", "paper_poisson", "top", "left", "right"}, &read_elastic},
    {"elastic_cell", {"initial_time", "sample", "compare", "paper_young", "paper_poisson"}, &read_elastic_cell},
    {"settlement", {"group", "initial_time", "center", "half_width", "force", "young_2d", "reference"}, &read_settlement},
    {"repose", {"group", "bin_width", "base", "paper", "x_range"}, &read_repose},
  };
  return kinds;
}

}  // namespace

void read_analysis(SceneContext& cx, const Node& a) {
  std::vector<std::string_view> names;
  for (const auto& k : study_kinds()) names.push_back(k.name);
  if (!cx.in.check_map(a, "analysis", names)) return;
  SectionReader r(cx);
  for (const auto& k : study_kinds()) {
    const Node n = a[k.name];
    const std::string path = join("analysis", k.name);
    if (!n || !cx.in.check_map(n, path, k.keys)) continue;
    if (auto study = k.read(r, n, path)) cx.spec.analysis.push_back(std::move(*study));
  }
}

std::vector<double> snapshot_times(const std::vector<Study>& studies) {
  std::vector<double> t;
  for (const auto& s : studies) t.insert(t.end(), s.snapshot_times.begin(), s.snapshot_times.end());
  return t;
}

std::vector<StudyResult> evaluate_studies(const std::vector<Study>& studies, const StudyInputs& in) {
  std::vector<StudyResult> out;
  for (const auto& s : studies) {
    auto r = s.evaluate(in);
    out.insert(out.end(), r.begin(), r.end());
  }
  return out;
}

Snapshot take_snapshot(const World& w) {
  const CellState& c = w.cell();
  const Particles& p = w.particles();
  const std::size_t n = p.size();
  Snapshot s{w.time(), std::vector<double>(n), std::vector<double>(n), {c.length[0], c.length[1]}, {c.stress[0], c.stress[3]},
             w.walls().ux, w.walls().uy};
  for (std::size_t id = 0; id < n; ++id) {
    s.x[id] = p.x[w.index_of(id)];
    s.y[id] = p.y[w.index_of(id)];
  }
  return s;
}

Snapshot snapshot_at(const std::map<double, Snapshot>& s, double t, const World& w) {
  const auto it = s.find(t);
  if (it == s.end()) throw std::runtime_error(fmt::format("no snapshot at t = {} s (is it after the run's end?)", t));
  Snapshot out = it->second;
  for (std::size_t i = 0; i < out.x.size(); ++i) {
    out.x[i] = it->second.x[w.id_of(i)];
    out.y[i] = it->second.y[w.id_of(i)];
  }
  return out;
}

analysis::Signal signal(const SeriesRecorder& series, std::size_t column) {
  return analysis::Signal{series.times(), series.column(column)};
}

Extent extent_of(std::span<const double> x, std::span<const double> y, std::span<const double> r,
                 std::span<const std::uint32_t> m) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Extent e{inf, -inf, inf, -inf};
  for (auto i : m) {
    e.x_lo = std::min(e.x_lo, x[i] - r[i]);
    e.x_hi = std::max(e.x_hi, x[i] + r[i]);
    e.y_lo = std::min(e.y_lo, y[i] - r[i]);
    e.y_hi = std::max(e.y_hi, y[i] + r[i]);
  }
  return e;
}

}  // namespace dssi::runner
