#pragma once
// A scalar function of time built as a sum of simple terms, the load shapes the paper uses:
// constants, ramps to a level then hold (fig. 8b), and sinusoids started at a given time
// (figs 12a, 13a).
#include <vector>

namespace dssi {

struct TimeTerm {
  enum class Kind { constant, ramp, sine } kind = Kind::constant;
  double value = 0;                  // constant: the value; ramp: level reached at t1
  double t0 = 0, t1 = 0;             // ramp: 0 before t0, linear to `value` at t1, held after
  double amplitude = 0, frequency = 0, phase = 0;  // sine: A sin(2 pi f (t - t0) + phase)
  double end = -1;                   // sine: switched off after `end` (< 0: never)
};

struct TimeFunction {
  std::vector<TimeTerm> terms;
  [[nodiscard]] double operator()(double t) const;
  [[nodiscard]] bool empty() const { return terms.empty(); }
  static TimeFunction constant(double v) {
    return TimeFunction{{TimeTerm{TimeTerm::Kind::constant, v}}};
  }
};

}  // namespace dssi
