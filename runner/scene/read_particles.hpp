#pragma once
// The scene file's `particles:` section: a list of generators (row, lattice, box, disk, disks
// from a list or a CSV, random packing, a saved state), each in a name -> reader table.
#include "runner/scene/context.hpp"

namespace dssi::runner {

void read_particles(SceneContext& cx, const YAML::Node& list);

}  // namespace dssi::runner
