#pragma once
// Run-time blow-up detection, checked at every record step: a non-finite state, an overlap
// that reaches the depth at which one disk passes through the other's side (pass_through_depth:
// the free disk's radius against a fixed one, the smaller radius between two free ones), or
// kinetic energy growing tenfold in each of three record intervals in a row (the exponential
// growth of an unstable integration, which no load or release of the scenes here produces). The run then stops as failed, with a message naming
// the step, the particles and the likely cause.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "engine/world.hpp"

namespace dssi::runner {

struct BlowUpLimits {
  double max_overlap = 1.0;  // of the pair's pass-through depth (engine/stability.hpp)
  double growth = 10;        // kinetic-energy factor per record interval...
  int intervals = 3;         // ...for this many intervals in a row
};

class BlowUpWatch {
 public:
  explicit BlowUpWatch(BlowUpLimits limits) : limits_(limits) {}
  // The reason to stop, if any.
  std::optional<std::string> check(const World& w);
  // what a checkpoint keeps of it
  [[nodiscard]] double last_kinetic_energy() const { return last_ke_; }
  [[nodiscard]] int growing_intervals() const { return growing_; }
  void resume(double last_ke, int growing) { last_ke_ = last_ke, growing_ = growing; }
  // a deep overlap the scene allowed at the start: the first suspect of a blow-up
  void note_initial_overlap(std::string what) { initial_overlap_ = std::move(what); }

 private:
  BlowUpLimits limits_;
  double last_ke_ = -1;
  int growing_ = 0;
  std::string initial_overlap_;
};

}  // namespace dssi::runner
