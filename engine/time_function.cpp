#include "engine/time_function.hpp"

#include <cmath>
#include <numbers>

namespace dssi {

double TimeFunction::operator()(double t) const {
  double sum = 0;
  for (const auto& term : terms) {
    switch (term.kind) {
      case TimeTerm::Kind::constant:
        sum += term.value;
        break;
      case TimeTerm::Kind::ramp:
        if (t >= term.t1)
          sum += term.value;
        else if (t > term.t0)
          sum += term.value * (t - term.t0) / (term.t1 - term.t0);
        break;
      case TimeTerm::Kind::sine:
        if (t >= term.t0 && (term.end < 0 || t <= term.end))
          sum += term.amplitude *
                 std::sin(2 * std::numbers::pi * term.frequency * (t - term.t0) + term.phase);
        break;
    }
  }
  return sum;
}

}  // namespace dssi
