#pragma once
// Natural frequency and damping of a recorded displacement history (studies 4-6).
#include <optional>
#include <vector>

namespace dssi::analysis {

struct Signal {
  std::vector<double> t, y;  // uniformly sampled
};

// The samples with t0 <= t <= t1.
Signal window(const Signal& s, double t0, double t1);

struct FrequencyEstimate {
  double fft_hz = 0;             // Hann-windowed, zero-padded FFT peak, refined by a parabola
                                 // through the log-magnitudes of the three top bins
  double zero_crossing_hz = 0;   // mean period between the first and last upward crossings
  int crossings = 0;             // upward zero crossings used
  double damping_ratio = 0;      // logarithmic decrement of successive maxima (0 if < 2 peaks)
};

// s minus its least-squares cubic spline with uniform knots knot_spacing apart from s.t.front():
// a high-pass that keeps a cubic trend out exactly, leaves 3 % or less of a sinusoid with
// f knot_spacing = 0.3, passes 0.9 or more of one at 0.8 (rms over a window of 10 knots and
// more) and follows slips as short as about 2 knot spacings.
std::vector<double> spline_high_passed(const Signal& s, double knot_spacing);

// Estimates the dominant frequency of s about its mean (a linear trend is removed first, so a
// slow settlement under the oscillation does not shift the peak).
// With min_frequency > 0, content below it is ignored: the FFT peak is sought above it, and the
// FFT, zero crossings and decrement read s high-passed by a spline with knots 0.4 /
// min_frequency apart: it takes out creep and the slips of a loaded bed, and passes 0.9 or more
// of an oscillation at 2 min_frequency (keep min_frequency at half the expected frequency or
// less).
FrequencyEstimate dominant_frequency(const Signal& s, double min_frequency = 0);

// The steady response of a system forced at frequency f_force, from a window after the
// transient: the least-squares fit
//   y = c0 + c1 tau + c2 tau^2 + A sin(2 pi f (t - t0) + phase) + free vibration,
// tau the time from the window's middle. The quadratic takes a creep or a settlement under the
// oscillation; the free vibration is a sinusoid at the residual's strongest other frequency
// (free_frequency, more than 2 / T from f_force, T the window's length) with amplitudes
// quadratic in time, for a transient still decaying in the window. amplitude and phase are the
// fit at f = f_force (phase in degrees, of the response against sin(2 pi f (t - t0)): a response
// that lags the force has phase < 0). frequency is the f that minimises the residual, searched
// within one Rayleigh resolution 1 / T of f_force: it shows whether the response follows the
// force.
struct SteadyResponse {
  double frequency = 0, amplitude = 0, phase_deg = 0;
  double free_frequency = 0;  // the free vibration taken into the fit, Hz (0: none)
};
SteadyResponse steady_response(const Signal& s, double f_force, double t0 = 0);

}  // namespace dssi::analysis
