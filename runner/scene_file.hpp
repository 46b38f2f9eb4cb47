#pragma once
// Scene files: YAML in, an engine Scene plus what to run and record out.
// The format is documented in README.md ("Scene files").
#include <map>
#include <string>
#include <vector>

#include "engine/scene.hpp"
#include "runner/blow_up_watch.hpp"
#include "runner/quantity.hpp"
#include "runner/study/study_types.hpp"

namespace dssi::runner {

// dt as a fraction of the critical step for `accuracy: fast | balanced | accurate`.
inline constexpr double kAccuracyFast = 0.7, kAccuracyBalanced = 0.35, kAccuracyAccurate = 0.1;

struct RunSpec {
  std::string source;      // scene file path
  std::string name;
  Scene scene;
  std::uint64_t steps = 0;
  std::uint64_t record_every = 0;  // steps between rows of series.csv
  std::vector<Quantity> quantities;
  std::string dt_location;  // "file:line:col" of the dt key, for messages about dt
  // "file:line:col" of every key by its path, for messages raised while the world is built
  std::map<std::string, std::string> key_locations;
  // what the scene gives but the run will not use, said in run.log and summary.json
  std::vector<std::string> warnings;
  std::vector<Study> analysis;  // the `analysis:` section, in the order it is evaluated
  // which entry of `particles:` made which particles: (first index, "particles[2].random"),
  // ascending, for messages that name a particle
  std::vector<std::pair<std::size_t, std::string>> particle_sources;
  bool allow_initial_overlap = false;  // the scene accepts disks that overlap deeply at the start
  std::uint64_t vtk_every = 0;  // steps between VTK frames (0: none)
  bool save_state = false;      // write DIR/state.csv at the end
  // Stop early once settled: kinetic energy below `stop_ratio` times the potential energy above
  // the lowest free particle, or below `stop_energy` (J), checked at record steps after stop_after.
  double stop_ratio = 0, stop_energy = 0, stop_after = 0;
  bool stop_without_rattlers = false;  // the criterion leaves out the kinetic energy of particles touching nothing
  bool vtk_contacts = false;
  BlowUpLimits blow_up;  // `stop: {max_overlap: ...}`
};

// Parses and validates a scene file; throws InputError listing every problem.
RunSpec load_scene_file(const std::string& path);
// The same for a scene held in memory; `path` names it in messages and anchors relative paths.
RunSpec load_scene_text(const std::string& text, const std::string& path);

}  // namespace dssi::runner
