#pragma once
// The scene file's `walls:` section: flat walls (engine/wall.hpp), each a segment or a
// half-plane with a name, a material and an optional constant velocity:
//   walls:
//     - {name: floor, material: steel, plane: {point: [0, 0], normal: [0, 1]}}
//     - {name: lid, material: steel, segment: {from: [0, 0.3], to: [0.28, 0.3]}, velocity: [0, -0.01]}
#include "runner/scene/context.hpp"

namespace dssi::runner {

void read_walls(SceneContext& cx, const YAML::Node& list);

}  // namespace dssi::runner
