#pragma once
// The scene file's `periodic:` section: a periodic cell (engine/periodic_cell.hpp). Each axis
// given is periodic over [from, to), its length fixed, strained at a rate, or held at a stress:
//   periodic:
//     x: {from: 0, to: 0.28, stress: 1e5, max_strain_rate: 0.5}
//     y: {from: 0, to: 0.28, strain_rate: {ramp: {t0: 0.1, t1: 0.2, to: -0.01}}}
// Stresses are compression positive (Pa); a strain rate is d(ln L)/dt (1/s), a function of time.
#include "runner/scene/context.hpp"

namespace dssi::runner {

void read_periodic(SceneContext& cx, const YAML::Node& section);

}  // namespace dssi::runner
