// `analysis: {steady_response: ...}`: the steady forced response: amplitude and phase at the
// forcing frequency, with the free vibration fitted beside it (runner/analysis/frequency.hpp).
#include "runner/study/study.hpp"

#include "runner/analysis/frequency.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct SteadyResponseSpec {
  std::size_t column = 0;
  double frequency = 0, from = 0, to = 0;
  double phase_origin = 0;         // t0 of the force's sin(2 pi f (t - t0)), for the phase
  std::optional<double> analytic;  // expected steady amplitude
};

std::vector<StudyResult> results_of(const SteadyResponseSpec& s, const StudyInputs& in) {
  const SeriesRecorder& series = in.series;
  std::vector<StudyResult> out;
  const auto win = analysis::window(signal(series, s.column), s.from, s.to);
  const auto r = analysis::steady_response(win, s.frequency, s.phase_origin);
  out.push_back({"steady_frequency", "Hz", r.frequency, s.frequency, std::nullopt});
  out.push_back({"steady_amplitude", "m", r.amplitude, std::nullopt, s.analytic});
  out.push_back({"steady_phase", "deg", r.phase_deg, std::nullopt, std::nullopt});
  out.push_back({"steady_free_frequency", "Hz", r.free_frequency, std::nullopt, std::nullopt});
  return out;
}

}  // namespace

std::optional<Study> read_steady_response(SectionReader& r, const Node& n, const std::string& p) {
  YamlReader& in_ = r.in();
  SteadyResponseSpec f;
  const auto c = r.windowed(n, p, f.from, f.to);
  f.frequency = in_.positive_number(n, p, "frequency");
  f.phase_origin = in_.number(n, p, "phase_origin").value_or(0);
  f.analytic = in_.number(n, p, "analytic");
  if (!c) return std::nullopt;
  f.column = *c;
  return make_study(f, results_of);
}

}  // namespace dssi::runner
