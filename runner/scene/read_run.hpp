#pragma once
// How long and how a scene runs: `accuracy:` (dt from the critical step), `duration:` or
// `steps:`, `record:`, `stop:`, `domain:` and `vtk:`.
#include "runner/scene/context.hpp"

namespace dssi::runner {

void read_accuracy(SceneContext& cx, const YAML::Node& root);  // after the scene is whole
void read_duration(SceneContext& cx, const YAML::Node& root);
void read_record(SceneContext& cx, const YAML::Node& record);   // after the duration
void read_stop(SceneContext& cx, const YAML::Node& stop);
void read_domain(SceneContext& cx, const YAML::Node& domain);
void read_vtk(SceneContext& cx, const YAML::Node& vtk);

}  // namespace dssi::runner
