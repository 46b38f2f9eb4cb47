// The scene file's driver: the top-level keys in their order of dependence, each section read
// by its own reader under runner/scene/ (materials and pairs, particles, loads and motion, run
// control and record) and runner/study/ (analyses).
#include "runner/scene_file.hpp"

#include <fmt/format.h>

#include "runner/scene/context.hpp"
#include "runner/scene/read_loads.hpp"
#include "runner/scene/read_materials.hpp"
#include "runner/scene/read_particles.hpp"
#include "runner/scene/read_periodic.hpp"
#include "runner/scene/read_run.hpp"
#include "runner/scene/read_walls.hpp"
#include "runner/study/study.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

constexpr std::string_view kTopKeys[] = {
    "name",      "description", "thickness", "gravity", "dt",       "duration", "steps",      "allow_unstable_dt",
    "search",    "bond_tolerance", "materials", "pairs", "particles", "loads",   "motion",     "record",
    "analysis",  "vtk",         "save_state", "stop",   "domain",   "accuracy", "walls",      "periodic",
    "allow_initial_overlap"};

// A scene's particles are kept in spatial order unless its `search: {order: input}` says not.
constexpr bool kSpatialOrderByDefault = true;
// Steps between the checks of how far a flow has mixed that order (Scene::reorder_every):
// `search: {reorder_every: 0}` never sorts again.
constexpr std::uint64_t kReorderEveryByDefault = 0;

// The scene-wide scalars: name, thickness, gravity, dt, search.
void read_globals(SceneContext& cx, const Node& root) {
  YamlReader& in = cx.in;
  Scene& s = cx.spec.scene;
  cx.spec.name = in.text(root, "", "name").value_or("scene");
  // unset keys keep Scene's defaults (engine/scene.hpp): each written once
  s.thickness = in.positive_number(root, "", "thickness", s.thickness);
  if (auto g = in.vec2(root, "", "gravity")) s.gravity = {(*g)[0], (*g)[1]};
  if (root["dt"] && root["accuracy"]) in.error(root["accuracy"], "accuracy", "give dt or accuracy, not both");
  if (!root["accuracy"])
    if (auto dt = in.number(root, "", "dt", true)) s.dt = in.positive(root, "", "dt", *dt);
  if (root["dt"]) cx.spec.dt_location = in.location(root["dt"]);
  if (root["accuracy"]) cx.spec.dt_location = in.location(root["accuracy"]);
  s.allow_unstable_dt = in.boolean(root, "", "allow_unstable_dt").value_or(false);
  cx.spec.allow_initial_overlap = in.boolean(root, "", "allow_initial_overlap").value_or(false);
  s.bond_tolerance = in.non_negative_number(root, "", "bond_tolerance", s.bond_tolerance);
  s.spatial_order = kSpatialOrderByDefault;
  s.reorder_every = kReorderEveryByDefault;
  if (const Node search = root["search"]) {
    if (in.check_map(search, "search", {"skin", "order", "reorder_every"})) {
      s.skin = in.non_negative_number(search, "search", "skin", s.skin);
      // the engine's particle order: `spatial` (neighbours in space near in memory) or `input`
      // (as listed); outputs are in the listed order either way
      if (const auto order = in.text(search, "search", "order")) {
        if (*order == "spatial" || *order == "input") s.spatial_order = *order == "spatial";
        else in.error(search["order"], "search.order", "expected spatial or input, got '" + *order + "'");
      }
      if (const auto every = in.integer(search, "search", "reorder_every")) {
        if (*every < 0) in.error(search["reorder_every"], "search.reorder_every", "expected a number of steps >= 0 (0: never), got " + std::to_string(*every));
        else s.reorder_every = static_cast<std::uint64_t>(*every);
      }
    }
  }
}

RunSpec parse(const std::string& path, const std::string* text) {
  SceneContext cx(path);
  YamlReader& in = cx.in;
  const Node root = text ? in.load_text(*text) : in.load();
  in.throw_if_errors();
  if (!in.check_map(root, "", kTopKeys)) in.throw_if_errors();
  read_globals(cx, root);
  read_materials(in, root["materials"], cx.spec.scene, cx.material_ids, cx.spec.warnings);
  if (root["pairs"]) read_pairs(in, root["pairs"], cx.spec.scene, cx.material_ids, cx.spec.warnings);
  read_particles(cx, root["particles"]);
  if (root["loads"]) read_loads(cx, root["loads"]);
  if (root["motion"]) read_motion(cx, root["motion"]);
  if (root["walls"]) read_walls(cx, root["walls"]);
  if (root["periodic"]) read_periodic(cx, root["periodic"]);
  else if (cx.spec.scene.saved_cell)
    in.error(root, "periodic", "the particles come from a state saved in a periodic cell: give periodic: with its axes (their bounds come from the state)");
  if (root["accuracy"]) read_accuracy(cx, root);  // needs the whole scene: its critical step
  read_duration(cx, root);                        // needs dt
  read_record(cx, root["record"]);                // needs the duration
  if (root["analysis"]) read_analysis(cx, root["analysis"]);
  cx.spec.save_state = in.boolean(root, "", "save_state").value_or(false);
  if (const Node d = root["domain"]) read_domain(cx, d);
  if (const Node st = root["stop"]) read_stop(cx, st);
  if (const Node v = root["vtk"]) read_vtk(cx, v);
  // World::reorder_due: sorting mid-run is for open scenes in spatial order without the ledger
  const Scene& sc = cx.spec.scene;
  if (root["search"] && root["search"]["reorder_every"] && sc.reorder_every > 0 &&
      (!sc.spatial_order || sc.periodic.any() || sc.energy))
    cx.spec.warnings.push_back(fmt::format(
        "{}: search.reorder_every has no effect {}: the particles keep the order they start in",
        in.location(root["search"]["reorder_every"]),
        !sc.spatial_order ? "with search.order: input" : sc.periodic.any() ? "in a periodic cell" : "with the energy ledger (an energy quantity is recorded)"));
  in.throw_if_errors();
  cx.spec.key_locations = in.locations();
  return std::move(cx.spec);
}

}  // namespace

RunSpec load_scene_file(const std::string& path) { return parse(path, nullptr); }

RunSpec load_scene_text(const std::string& text, const std::string& path) { return parse(path, &text); }

}  // namespace dssi::runner
