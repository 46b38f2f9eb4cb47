#include "runner/study_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "runner/analysis/elastic.hpp"
#include "runner/analysis/frequency.hpp"
#include "runner/analysis/repose.hpp"
#include "runner/analysis/settlement.hpp"
#include "runner/analysis/uplift.hpp"
#include "runner/atomic_file.hpp"

namespace dssi::runner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Extent {
  double x_lo = kInf, x_hi = -kInf, y_lo = kInf, y_hi = -kInf;
  [[nodiscard]] double width() const { return x_hi - x_lo; }
  [[nodiscard]] double height() const { return y_hi - y_lo; }
};

Extent extent_of(const std::vector<double>& x, const std::vector<double>& y,
                 const std::vector<double>& r, std::span<const std::uint32_t> m) {
  Extent e;
  for (auto i : m) {
    e.x_lo = std::min(e.x_lo, x[i] - r[i]);
    e.x_hi = std::max(e.x_hi, x[i] + r[i]);
    e.y_lo = std::min(e.y_lo, y[i] - r[i]);
    e.y_hi = std::max(e.y_hi, y[i] + r[i]);
  }
  return e;
}

const Snapshot& snapshot_at(const std::map<double, Snapshot>& s, double t) {
  const auto it = s.find(t);
  if (it == s.end()) throw std::runtime_error(fmt::format("no snapshot at t = {} s (is it after the run's end?)", t));
  return it->second;
}

analysis::Signal signal(const SeriesRecorder& series, std::size_t column) {
  return analysis::Signal{series.times(), series.column(column)};
}

}  // namespace

std::vector<double> snapshot_times(const AnalysisSpec& a) {
  std::vector<double> t;
  if (a.elastic) t.push_back(a.elastic->initial_time);
  if (a.settlement) t.push_back(a.settlement->initial_time);
  return t;
}

Snapshot take_snapshot(const World& w) { return {w.time(), w.particles().x, w.particles().y}; }

std::vector<StudyResult> evaluate_analyses(const AnalysisSpec& a, const World& w,
                                           const SeriesRecorder& series,
                                           const std::map<double, Snapshot>& snapshots,
                                           const std::string& dir) {
  std::vector<StudyResult> out;
  const Particles& p = w.particles();
  if (a.natural_frequency) {
    const auto& s = *a.natural_frequency;
    const auto e = analysis::dominant_frequency(analysis::window(signal(series, s.column), s.from, s.to), s.min_frequency);
    out.push_back({"natural_frequency_fft", "Hz", e.fft_hz, s.paper, s.analytic});
    out.push_back({"natural_frequency_zero_crossings", "Hz", e.zero_crossing_hz, s.paper, s.analytic});
    out.push_back({"damping_ratio", "-", e.damping_ratio, std::nullopt, std::nullopt});
  }
  if (a.steady_response) {
    const auto& s = *a.steady_response;
    const auto win = analysis::window(signal(series, s.column), s.from, s.to);
    const auto r = analysis::steady_response(win, s.frequency, s.phase_origin);
    out.push_back({"steady_frequency", "Hz", r.frequency, s.frequency, std::nullopt});
    out.push_back({"steady_amplitude", "m", r.amplitude, std::nullopt, s.analytic});
    out.push_back({"steady_phase", "deg", r.phase_deg, std::nullopt, std::nullopt});
    out.push_back({"steady_free_frequency", "Hz", r.free_frequency, std::nullopt, std::nullopt});
  }
  if (a.mean) {
    const auto& m = *a.mean;
    const auto win = analysis::window(signal(series, m.column), m.from, m.to);
    double sum = 0;
    for (double y : win.y) sum += y;
    out.push_back({m.name, "-", win.y.empty() ? NAN : sum / static_cast<double>(win.y.size()), std::nullopt, m.analytic});
  }
  if (a.uplift) {
    const auto e = analysis::detect_uplift(series.times(), series.column(a.uplift->column), a.uplift->reference_time);
    out.push_back({"lift_offs", "-", static_cast<double>(e.lift_off.size()), std::nullopt, std::nullopt});
    out.push_back({"first_lift_off", "s", e.lift_off.empty() ? NAN : e.lift_off.front(), std::nullopt, std::nullopt});
    out.push_back({"first_re_contact", "s", e.re_contact.empty() ? NAN : e.re_contact.front(), std::nullopt, std::nullopt});
    out.push_back({"time_airborne", "s", e.time_airborne, std::nullopt, std::nullopt});
    out.push_back({"min_contact_fraction", "-", e.min_contact_fraction, std::nullopt, std::nullopt});
  }
  if (a.elastic) {
    const auto& s = *a.elastic;
    const auto m = w.groups().of(s.sample);
    const Snapshot& before = snapshot_at(snapshots, s.initial_time);
    const Extent e0 = extent_of(before.x, before.y, p.radius, m), e1 = extent_of(p.x, p.y, p.radius, m);
    const double thickness = w.scene().thickness;
    // the changes of height and width: from the boundaries when the scene names them
    auto mean = [&](const std::vector<double>& v, std::uint16_t g) {
      double sum = 0;
      const auto members = w.groups().of(g);
      for (auto i : members) sum += v[i];
      return sum / static_cast<double>(members.size());
    };
    const double dh = s.top ? mean(p.y, *s.top) - mean(before.y, *s.top) : e1.height() - e0.height();
    const double dw = s.left && s.right ? (mean(p.x, *s.right) - mean(p.x, *s.left)) -
                                              (mean(before.x, *s.right) - mean(before.x, *s.left))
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
  }
  if (a.settlement) {
    const auto& s = *a.settlement;
    const Snapshot& before = snapshot_at(snapshots, s.initial_time);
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
  }
  if (a.repose) {
    const auto& s = *a.repose;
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
  }
  return out;
}

}  // namespace dssi::runner
