// `analysis: {mean: ...}`: the mean of a recorded quantity over a window (a static settlement read through the
// residual vibration about it).
#include "runner/study/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "runner/analysis/elastic.hpp"
#include "runner/analysis/frequency.hpp"
#include "runner/analysis/repose.hpp"
#include "runner/analysis/settlement.hpp"
#include "runner/analysis/uplift.hpp"
#include "runner/atomic_file.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

// The mean of a recorded quantity over a window: a static settlement read through the residual
// vibration about it.
struct MeanSpec {
  std::size_t column = 0;
  double from = 0, to = 0;
  std::string name;  // the result's name
  std::optional<double> analytic;
};

std::vector<StudyResult> evaluate(const MeanSpec& m, const StudyInputs& in) {
  [[maybe_unused]] const World& w = in.world;
  [[maybe_unused]] const Particles& p = w.particles();
  [[maybe_unused]] const SeriesRecorder& series = in.series;
  [[maybe_unused]] const auto& snapshots = in.snapshots;
  [[maybe_unused]] const std::string& dir = in.dir;
  std::vector<StudyResult> out;
  const auto win = analysis::window(signal(series, m.column), m.from, m.to);
  double sum = 0;
  for (double y : win.y) sum += y;
  out.push_back({m.name, "-", win.y.empty() ? NAN : sum / static_cast<double>(win.y.size()), std::nullopt, m.analytic});
  return out;
}

Study make_study(const MeanSpec& spec) {
  Study study;
  study.evaluate = [spec](const StudyInputs& in) { return evaluate(spec, in); };
  return study;
}

}  // namespace

std::optional<Study> read_mean(SectionReader& r, const Node& n, const std::string& p) {
  YamlReader& in_ = r.in();
  MeanSpec m;
  const auto c = r.windowed(n, p, m.from, m.to);
  m.name = in_.text(n, p, "name").value_or("mean");
  m.analytic = in_.number(n, p, "analytic");
  if (!c) return std::nullopt;
  m.column = *c;
  return make_study(m);
}

}  // namespace dssi::runner
