// `analysis: {mean: ...}`.
#include "runner/study/study.hpp"

#include <cmath>

#include "runner/analysis/frequency.hpp"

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

std::vector<StudyResult> results_of(const MeanSpec& m, const StudyInputs& in) {
  const SeriesRecorder& series = in.series;
  std::vector<StudyResult> out;
  const auto win = analysis::window(signal(series, m.column), m.from, m.to);
  double sum = 0;
  for (double y : win.y) sum += y;
  out.push_back({m.name, "-", win.y.empty() ? NAN : sum / static_cast<double>(win.y.size()), std::nullopt, m.analytic});
  return out;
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
  return make_study(m, results_of);
}

}  // namespace dssi::runner
