#pragma once
// What a scene's `analysis:` section asks for: plain data, filled by the scene file reader and
// evaluated at the end of a run by study_analysis.
#include <cstddef>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace dssi::runner {

struct NaturalFrequencySpec {
  std::size_t column = 0;  // index into the recorded quantities
  double from = 0, to = 0;
  double min_frequency = 0;  // ignore slower content (creep, drift), Hz
  std::optional<double> paper, analytic;
};
struct SteadyResponseSpec {
  std::size_t column = 0;
  double frequency = 0, from = 0, to = 0;
  double phase_origin = 0;         // t0 of the force's sin(2 pi f (t - t0)), for the phase
  std::optional<double> analytic;  // expected steady amplitude
};
// The mean of a recorded quantity over a window: a static settlement read through the residual
// vibration about it.
struct MeanSpec {
  std::size_t column = 0;
  double from = 0, to = 0;
  std::string name;  // the result's name
  std::optional<double> analytic;
};
struct UpliftSpec {
  std::size_t column = 0;  // a contacts.<a>.<b> quantity
  double reference_time = 0;
};
struct ElasticSpec {
  std::uint16_t sample = 0;   // group whose height and width are measured
  double initial_time = 0;    // before the load
  double force = 0;           // N, the compressive load on the top at the end
  bool hexagonal = false;     // compare with the lattice formulas of the sample's material
  // Biaxial tests: the height change from the platen's mean y and the width change from the
  // walls' mean x, instead of from the sample's outer particles.
  std::optional<std::uint16_t> top, left, right;
  std::optional<double> paper_young, paper_poisson;
};
struct SettlementSpec {
  std::uint16_t group = 0;    // soil group whose top layer is the surface
  double initial_time = 0;    // the surface and its reference heights are taken here
  double center = 0, half_width = 0, force = 0;  // strip load: total force (N) over 2a
  double young_2d = 0, reference = 0;            // E_2D of the soil, reference distance D
};
struct ReposeSpec {
  std::uint16_t group = 0;
  double bin_width = 0, base = 0;
  std::optional<std::array<double, 2>> x_range;  // only the particles within this range of x
  std::optional<double> paper;
};

struct AnalysisSpec {
  std::optional<NaturalFrequencySpec> natural_frequency;
  std::optional<SteadyResponseSpec> steady_response;
  std::optional<UpliftSpec> uplift;
  std::optional<ElasticSpec> elastic;
  std::optional<SettlementSpec> settlement;
  std::optional<ReposeSpec> repose;
  std::optional<MeanSpec> mean;
  [[nodiscard]] bool empty() const {
    return !natural_frequency && !steady_response && !uplift && !elastic && !settlement && !repose && !mean;
  }
};

}  // namespace dssi::runner
