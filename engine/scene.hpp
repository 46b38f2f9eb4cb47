#pragma once
// Everything the engine needs to run: plain data, built by the runner from a scene file or by a
// test directly. The engine never reads files.
#include <string>
#include <vector>

#include "engine/integrate.hpp"
#include "engine/loads.hpp"
#include "engine/materials.hpp"
#include "engine/particles.hpp"

namespace dssi {

struct Scene {
  double thickness = 1.0;  // out-of-plane thickness (m): mass = rho * pi r^2 * thickness
  Gravity gravity;
  double dt = 0;
  double skin = 0;            // neighbour-list skin (m); 0 = search every step
  double bond_tolerance = 0.01;  // bonds form where the gap <= tolerance * smaller radius
  bool allow_unstable_dt = false;
  std::vector<Material> materials;
  std::vector<PairOverride> pairs;
  std::vector<std::string> groups;  // group names, indexed by Particles::group
  Particles particles;
  std::vector<GroupLoad> loads;
  std::vector<GroupMotion> motions;
};

}  // namespace dssi
