// The analyses on synthetic signals with known answers.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "runner/analysis/elastic.hpp"
#include "runner/analysis/frequency.hpp"
#include "runner/analysis/repose.hpp"
#include "runner/analysis/settlement.hpp"
#include "runner/analysis/uplift.hpp"

using namespace dssi::analysis;
constexpr double kPi = std::numbers::pi;

TEST_CASE("dominant frequency of a damped oscillation on a settling trend") {
  // y = offset + slow settlement + A exp(-zeta w t) sin(w_d t + phi), 9.6 Hz, zeta = 0.01,
  // sampled at 1 kHz for 2 s (the record of a foundation's free vibration).
  const double f = 9.6, zeta = 0.01, w = 2 * kPi * f, wd = w * std::sqrt(1 - zeta * zeta);
  Signal s;
  for (int i = 0; i <= 2000; ++i) {
    const double t = 1e-3 * i;
    s.t.push_back(t);
    s.y.push_back(-3e-4 - 2e-5 * t + 1e-5 * std::exp(-zeta * w * t) * std::sin(wd * t + 0.4));
  }
  const FrequencyEstimate e = dominant_frequency(s);
  // the peak bin of the 8x zero-padded FFT is within half a bin (1 / (16384 dt) = 0.061 Hz) of
  // the true peak, and the log-parabola only refines it
  CHECK(std::abs(e.fft_hz - wd / (2 * kPi)) <= 0.5 / (16384 * 1e-3));
  // zero crossings of exp(-a t) sin(w_d t) are exactly a period apart; the linear detrend leaves
  // an offset below A / (w T) that shifts late crossings of the decayed signal by < 0.2 %
  CHECK(e.zero_crossing_hz == doctest::Approx(wd / (2 * kPi)).epsilon(2e-3));
  CHECK(e.crossings >= 18);
  // log decrement: peaks sampled to within (1 - cos(pi f dt)) = 5e-4 relative
  CHECK(e.damping_ratio == doctest::Approx(zeta).epsilon(0.05));
}

TEST_CASE("dominant frequency under creep: min_frequency ignores the slow part") {
  // a foundation still sinking under load: 7.9 Hz, 0.1 mm, on a creep of 3 mm that decelerates
  // (exp), sampled at 2 kHz over 1.2 s
  const double f = 7.9;
  Signal s;
  for (int i = 0; i <= 2400; ++i) {
    const double t = 5e-4 * i;
    const double creep = -3e-3 * (1 - std::exp(-t / 0.4));
    s.t.push_back(t);
    s.y.push_back(creep + 1e-4 * std::sin(2 * kPi * f * t));
  }
  // the FFT over the whole spectrum finds the creep (a linear detrend cannot remove it)
  CHECK(dominant_frequency(s).fft_hz < 2.0);
  // above 2 Hz the oscillation is the peak: within half a bin of 8x zero padding (1 / (32768 dt))
  const FrequencyEstimate e = dominant_frequency(s, 2.0);
  CHECK(std::abs(e.fft_hz - f) <= 0.5 / (32768 * 5e-4));
  // zero crossings of the signal minus its spline of knot spacing h = 0.2 s: the creep's
  // residual is of order h^4 y / 384 = 1e-7 at the start (y = 3e-3 / 0.4^4), 1e-3 of the
  // amplitude; the LS spline's ends follow a little of the oscillation too (it passes 0.9 or
  // more at f h = 1.58). A crossing moves by at most that fraction / (2 pi f), well under 1 ms
  // over a 1.2 s span of crossings: 0.1 %
  CHECK(e.zero_crossing_hz == doctest::Approx(f).epsilon(1e-3));
}

TEST_CASE("spline high-pass: cubic trends out exactly - slow sinusoids out and fast ones through") {
  // 1.2 s at 2 kHz, knots 0.1 s apart (min_frequency 4 Hz)
  const double h = 0.1;
  Signal cubic;
  for (int i = 0; i <= 2400; ++i) {
    const double t = 5e-4 * i;
    cubic.t.push_back(t);
    cubic.y.push_back(-3e-2 + 4e-3 * t - 2e-3 * t * t + 1e-3 * t * t * t);
  }
  // a cubic lies in the spline space: what is left is rounding of the normal equations
  for (const double r : spline_high_passed(cubic, h)) CHECK(std::abs(r) < 1e-15);
  // a sinusoid's rms left after the fit, the worst of 7 phases; the bounds come from an
  // independent implementation (numpy: the B-spline basis orthonormalised by QR), which gave
  // 0.030-0.033 at f h = 0.3 and 0.928-0.971 at f h = 0.8
  auto passed = [&](double fh) {
    double worst_low = 1, worst_high = 0;
    for (int k = 0; k < 7; ++k) {
      Signal s = cubic;
      for (std::size_t i = 0; i < s.t.size(); ++i) s.y[i] = std::sin(2 * kPi * fh / h * s.t[i] + 0.5 * k);
      const std::vector<double> r = spline_high_passed(s, h);
      double in = 0, out = 0;
      for (std::size_t i = 0; i < r.size(); ++i) in += s.y[i] * s.y[i], out += r[i] * r[i];
      worst_low = std::min(worst_low, std::sqrt(out / in));
      worst_high = std::max(worst_high, std::sqrt(out / in));
    }
    return std::pair{worst_low, worst_high};
  };
  CHECK(passed(0.3).second < 0.035);
  CHECK(passed(0.3).first > 0.028);
  CHECK(passed(0.8).first > 0.92);
  CHECK(passed(0.8).second < 0.975);
}

TEST_CASE("dominant frequency through a slip: the loaded bed's sudden settlement is not the ringing") {
  // A foundation rings at 12 Hz (0.1 mm, zeta = 0.03) on a bed that creeps and, at 0.8 s, slips
  // 0.8 mm in 0.12 s (a raised-cosine step): the shape of the spatial-order Table 3 beds'
  // records (docs/physics.md, natural frequency). The old high-pass, a local quadratic 1 /
  // min_frequency wide, left the slip's leakage above the ringing at 3.7-4.9 Hz.
  const double f = 12.0, zeta = 0.03, w = 2 * kPi * f, wd = w * std::sqrt(1 - zeta * zeta);
  Signal s;
  for (int i = 0; i <= 2400; ++i) {
    const double t = 0.3 + 5e-4 * i;
    const double u = std::clamp((t - 0.8) / 0.12, 0.0, 1.0);
    const double slip = -8e-4 * 0.5 * (1 - std::cos(kPi * u));
    const double creep = -1e-3 * (1 - std::exp(-(t - 0.3) / 0.5));
    s.t.push_back(t);
    s.y.push_back(-0.028 + creep + slip + 1e-4 * std::exp(-zeta * w * (t - 0.3)) * std::sin(wd * (t - 0.3)));
  }
  const FrequencyEstimate e = dominant_frequency(s, 4.0);
  // the slip's residual (a step 2.4 h wide) leaks into the spectrum; the peak stays within a
  // tenth of the Rayleigh resolution 1 / T = 0.83 Hz of the damped frequency
  CHECK(std::abs(e.fft_hz - wd / (2 * kPi)) < 0.083);
  // (the zero crossings are not asserted: after 0.5 s the ringing has decayed to a third, below
  // what a step 1.2 knot spacings wide leaves about the spline, and crossings count it; the FFT
  // integrates over the window and is the estimate to read on such records)
}

TEST_CASE("steady response of a sinusoid on a quadratic trend - and windowing") {
  // the model is exact here, so frequency, amplitude and phase come back to rounding
  Signal s;
  for (int i = 0; i <= 4000; ++i) {
    const double t = 5e-4 * i;
    s.t.push_back(t);
    s.y.push_back(t < 1 ? 0.0 : -1e-3 - 4e-6 * t + 3e-6 * t * t + 2.5e-5 * std::sin(2 * kPi * 1.92 * (t - 0.4) - 0.7));
  }
  const Signal steady = window(s, 1.0, 2.0);
  CHECK(steady.t.front() == doctest::Approx(1.0));
  CHECK(steady.t.back() == doctest::Approx(2.0));
  const SteadyResponse r = steady_response(steady, 1.92, 0.4);
  CHECK(r.amplitude == doctest::Approx(2.5e-5).epsilon(1e-9));
  CHECK(r.phase_deg == doctest::Approx(-0.7 * 180 / kPi).epsilon(1e-9));
  CHECK(r.frequency == doctest::Approx(1.92).epsilon(1e-8));
}

TEST_CASE("steady response at resonance: no free vibration read off the edge of a lobe") {
  // Forced near its natural frequency (study 6's sweep at ratio 1), the record holds the forced
  // sinusoid and a free vibration still decaying at nearly the same frequency, both inside
  // 2 / T: the fit cannot tell them apart and takes no free vibration. The residual's "strongest
  // other" component must then be a peak of its own, not the falling edge of the main lobe just
  // outside 2 / T: there a parabola through three falling bins put a free vibration 0.016 Hz
  // from the force, and the fit of two near-equal sinusoids blew up to 1.2 m. What is left of
  // the free vibration leaks into the forced fit, so the amplitude is asserted only to its size.
  const double f = 12.636, fn = 12.70, zeta = 0.02, t0 = 0.4, a = 3e-4, b = 5e-5;
  const double wn = 2 * kPi * fn;
  Signal s;
  for (int i = 0; i <= 4000; ++i) {
    const double t = 1.5 + 2.5e-4 * i;
    s.t.push_back(t);
    s.y.push_back(-0.03 - 2e-5 * (1 - std::exp(-t / 2.0)) + a * std::sin(2 * kPi * f * (t - t0) + 0.4) +
                  b * std::exp(-zeta * wn * (t - 1.5)) * std::sin(wn * (t - 1.5)));
  }
  const SteadyResponse r = steady_response(s, f, t0);
  const double span = s.t.back() - s.t.front();
  CHECK((r.free_frequency == 0 || std::abs(r.free_frequency - f) > 2 / span));
  CHECK(std::abs(r.amplitude - a) <= b);
}

TEST_CASE("steady response after a transient on a creep: the forcing frequency to 0.1 percent") {
  // Study 6's signal as the full run shows it: from t0 = 0.4 s a 60 um response at 1.92 Hz
  // (lagging by 0.05 rad), the free vibration the sudden sine starts (7.9 Hz, zeta 0.01: still
  // 60 um when the window opens at 1.5 s), and a creep of 20 um with a 2 s time constant, read
  // over 1.5-3.5 s. A fit of the forced sinusoid alone takes a leak of the free vibration of
  // about B / (pi T (f_n - f)) = 2.7 % of B; with the free vibration in the model (amplitudes
  // quadratic in time: exp(-zeta w_n t) over the window's half-length h = 1 s differs from its
  // quadratic by (zeta w_n h)^3 / 6 = 2.1 %), what is left is 2.1 % of 60 um leaking by 2.7 %:
  // 0.06 % of the response. The creep's part beyond the quadratic, its cubic term
  // y''' h^3 / 6 = 2.4e-7 m, projects onto a sinusoid of f T = 3.8 periods by about
  // 1 / (pi f T) of itself: 0.03 %. A leak of a fraction e of A in quadrature moves the phase
  // by e rad: 1e-3 rad for 0.1 %.
  const double f = 1.92, fn = 7.9, zeta = 0.01, t0 = 0.4, a = 60e-6, lag = 0.05;
  const double wn = 2 * kPi * fn, wd = wn * std::sqrt(1 - zeta * zeta);
  const double b0 = 60e-6 * std::exp(zeta * wn * 1.1);  // 60 um at the window's start
  Signal s;
  for (int i = 0; i <= 7000; ++i) {
    const double t = 5e-4 * i, tau = std::max(0.0, t - t0);
    const double steady = t < t0 ? 0.0 : a * std::sin(2 * kPi * f * tau - lag);
    const double transient = t < t0 ? 0.0 : b0 * std::exp(-zeta * wn * tau) * std::sin(wd * tau + 0.3);
    const double creep = -2e-5 * (1 - std::exp(-tau / 2.0));
    s.t.push_back(t);
    s.y.push_back(-0.034 + creep + steady + transient);
  }
  const SteadyResponse r = steady_response(window(s, 1.5, 3.5), f, t0);
  // the free frequency is the FFT peak of the window's 4001 samples, zero-padded to 8 x 4096:
  // within half a padded bin, 0.5 / (32768 dt)
  CHECK(std::abs(r.free_frequency - wd / (2 * kPi)) <= 0.5 / (32768 * 5e-4));
  CHECK(r.frequency == doctest::Approx(f).epsilon(1e-3));
  CHECK(r.amplitude == doctest::Approx(a).epsilon(1e-3));
  CHECK(std::abs(r.phase_deg * kPi / 180 + lag) <= 1e-3);
}

TEST_CASE("E and nu from the sample's heights and widths (eqs 9-10)") {
  // 1000 N on a 0.28 m x 1 m top: sigma = 3571.4 Pa; height 0.29 -> 0.2899 (strain 3.448e-4);
  // width 0.28 -> 0.2800294 (strain 1.05e-4): E = 1.0357e7 Pa, nu = 0.3045
  const ElasticConstants c = elastic_from_sample(1000, 0.28, 0.29, 0.2899, 0.28, 0.28 + 2.94e-5);
  CHECK(c.stress == doctest::Approx(1000 / 0.28));
  CHECK(c.vertical_strain == doctest::Approx(1e-4 / 0.29));
  CHECK(c.young == doctest::Approx((1000 / 0.28) / (1e-4 / 0.29)));
  CHECK(c.poisson == doctest::Approx((2.94e-5 / 0.28) / (1e-4 / 0.29)));
  CHECK(c.shear == doctest::Approx(c.young / (2 * (1 + c.poisson))));
}

TEST_CASE("affine fit recovers a uniform displacement gradient exactly") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 0.3);
  std::vector<double> x, y, ux, uy;
  const double h00 = 1e-4, h01 = -2e-5, h10 = 3e-5, h11 = -4e-4;
  for (int i = 0; i < 200; ++i) {
    x.push_back(u(rng));
    y.push_back(u(rng));
    ux.push_back(h00 * x.back() + h01 * y.back() + 1e-6);
    uy.push_back(h10 * x.back() + h11 * y.back() - 2e-6);
  }
  const DisplacementGradient g = fit_displacement_gradient(x, y, ux, uy);
  CHECK(g.h[0][0] == doctest::Approx(h00).epsilon(1e-9));
  CHECK(g.h[0][1] == doctest::Approx(h01).epsilon(1e-9));
  CHECK(g.h[1][0] == doctest::Approx(h10).epsilon(1e-9));
  CHECK(g.h[1][1] == doctest::Approx(h11).epsilon(1e-9));
}

TEST_CASE("hexagonal lattice constants (verification note 5)") {
  CHECK(hexagonal_poisson(1e6, 0) == doctest::Approx(1.0 / 3.0));
  CHECK(hexagonal_young(1e6, 0, 1.0) == doctest::Approx(1.1547e6).epsilon(1e-4));
  CHECK(hexagonal_poisson(1e6, 1e6) == doctest::Approx(0.0));
}

TEST_CASE("flexible strip settlement: centre minus edge - symmetry - and profile comparison") {
  const double a = 0.05, p = 1e4, e2d = 1e7;
  // w(0) - w(a) = 4 p a ln 2 / (pi E_2D) (the plane-strain 2 (1 - nu) p a ln 2 / (pi G))
  CHECK(strip_settlement(0, a, p, e2d, a) == doctest::Approx(4 * p * a * std::log(2.0) / (kPi * e2d)));
  CHECK(flamant_integral(-0.07, a) == doctest::Approx(flamant_integral(0.07, a)));
  // settlement falls off monotonically away from the strip
  CHECK(strip_settlement(0.1, a, p, e2d, 0.3) > strip_settlement(0.2, a, p, e2d, 0.3));
  std::vector<double> x, w, w_scaled;
  for (int i = -30; i <= 30; ++i) {
    x.push_back(0.01 * i);
    w.push_back(strip_settlement(x.back(), a, p, e2d, 0.3) + 1.234e-4);  // any constant offset
    w_scaled.push_back(1.2 * strip_settlement(x.back(), a, p, e2d, 0.3));
  }
  CHECK(compare_with_strip(x, w, a, p, e2d, 0.25).relative < 1e-9);
  CHECK(compare_with_strip(x, w_scaled, a, p, e2d, 0.25).relative > 0.05);
}

TEST_CASE("angle of repose of a synthetic 21 degree heap") {
  const double theta = 21 * kPi / 180, r = 0.001, height = 0.1;
  std::vector<double> x, y, rr;
  for (int i = -4000; i <= 4000; ++i) {
    const double xi = 0.0001 * i;
    const double top = height - std::abs(xi) * std::tan(theta);
    if (top < 0) continue;
    for (double yi = top - r; yi > 0; yi -= 0.02) {  // a column of disks under the surface
      x.push_back(xi);
      y.push_back(yi);
      rr.push_back(r);
    }
  }
  const ReposeAngle a = angle_of_repose(x, y, rr, 4 * r, 0.0);
  CHECK(a.flanks == 2);
  // the bin maximum sits at the bin's upslope end on every bin: a constant shift along x, so the
  // fitted slope is exact up to the 0.1 mm placement step over a 0.15 m flank
  CHECK(a.left_deg == doctest::Approx(21.0).epsilon(1e-3));
  CHECK(a.right_deg == doctest::Approx(21.0).epsilon(1e-3));
}

TEST_CASE("uplift: lift-off and re-contact times - time airborne - contact fraction") {
  std::vector<double> t, c;
  for (int i = 0; i <= 300; ++i) {
    const double ti = 0.01 * i;
    t.push_back(ti);
    const bool up = (ti >= 1.0 && ti < 1.3) || (ti >= 2.0 && ti < 2.2);
    c.push_back(up ? 0 : (ti > 2.2 ? 4 : 10));
  }
  const UpliftEvents e = detect_uplift(t, c, 0.5);
  REQUIRE(e.lift_off.size() == 2);
  REQUIRE(e.re_contact.size() == 2);
  CHECK(e.lift_off[0] == doctest::Approx(1.0));
  CHECK(e.re_contact[0] == doctest::Approx(1.3));
  CHECK(e.lift_off[1] == doctest::Approx(2.0));
  CHECK(e.re_contact[1] == doctest::Approx(2.2));
  CHECK(e.time_airborne == doctest::Approx(0.5));
  CHECK(e.min_contact_fraction == 0.0);
}

TEST_CASE("plane elastic constants from one stress and strain increment") {
  // e_x = (s_x - nu s_y) / E, e_y = (s_y - nu s_x) / E forward, then solved back
  const double young = 3.1e7, nu = 0.27;
  for (auto [sx, sy] : {std::pair{0.0, -5e3}, std::pair{-2e3, -7e3}, std::pair{1e3, -4e3}}) {
    const double ex = (sx - nu * sy) / young, ey = (sy - nu * sx) / young;
    const auto c = dssi::analysis::plane_elastic_constants(sx, sy, ex, ey);
    CHECK(c.young == doctest::Approx(young).epsilon(1e-12));
    CHECK(c.poisson == doctest::Approx(nu).epsilon(1e-12));
  }
}
