#pragma once
// The scene file's `loads:` and `motion:` sections, with their time functions (a number,
// {constant}, {ramp}, {sine} or a list summed). Fixed boundaries take neither.
#include "runner/scene/context.hpp"

namespace dssi::runner {

void read_loads(SceneContext& cx, const YAML::Node& list);
void read_motion(SceneContext& cx, const YAML::Node& list);

}  // namespace dssi::runner
