// `analysis: {natural_frequency: ...}`: the free vibration of a recorded signal: its frequency by
// FFT peak and by zero crossings, and its damping ratio (runner/analysis/frequency.hpp).
#include "runner/study/study.hpp"

#include "runner/analysis/frequency.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct NaturalFrequencySpec {
  std::size_t column = 0;  // index into the recorded quantities
  double from = 0, to = 0;
  double min_frequency = 0;  // ignore slower content (creep, drift), Hz
  std::optional<double> paper, analytic;
};

std::vector<StudyResult> results_of(const NaturalFrequencySpec& s, const StudyInputs& in) {
  const SeriesRecorder& series = in.series;
  std::vector<StudyResult> out;
  const auto e = analysis::dominant_frequency(analysis::window(signal(series, s.column), s.from, s.to), s.min_frequency);
  out.push_back({"natural_frequency_fft", "Hz", e.fft_hz, s.paper, s.analytic});
  out.push_back({"natural_frequency_zero_crossings", "Hz", e.zero_crossing_hz, s.paper, s.analytic});
  out.push_back({"damping_ratio", "-", e.damping_ratio, std::nullopt, std::nullopt});
  return out;
}

}  // namespace

std::optional<Study> read_natural_frequency(SectionReader& r, const Node& n, const std::string& p) {
  YamlReader& in_ = r.in();
  NaturalFrequencySpec f;
  const auto c = r.windowed(n, p, f.from, f.to);
  f.min_frequency = in_.non_negative_number(n, p, "min_frequency", 0);
  f.paper = in_.number(n, p, "paper");
  f.analytic = in_.number(n, p, "analytic");
  if (!c) return std::nullopt;
  f.column = *c;
  return make_study(f, results_of);
}

}  // namespace dssi::runner
