#pragma once
// Checkpoints: `dssi run --checkpoint-every T` writes DIR/checkpoint.csv atomically every T
// simulated seconds, and `dssi run --resume DIR` goes on from the last one to the result an
// uninterrupted run gives, bit for bit. A checkpoint is a state file (version 2, so it can also
// start another scene) with sections of its own for what a state does not carry:
//   run                 scene file and the hash of its text, step, escaped particles, rows of the
//                       series so far, the blow-up watch, a periodic cell's starting lengths
//   reference           per particle: reference positions (displacements, prescribed motion)
//                       and a periodic cell's wrap counts
//   wall_motion         per flat wall: where it is, its velocity, displacement and servo gain
//   snapshots, snapshot_particles, snapshot_walls   the analyses' snapshots taken so far
//   frames              the VTK frames written so far
// The series itself is the run's series.csv.partial, cut to the rows the checkpoint counts.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/scene.hpp"
#include "engine/world.hpp"
#include "runner/state_file.hpp"
#include "runner/study/study_types.hpp"

namespace dssi::runner {

using VtkFrames = std::vector<std::pair<double, std::string>>;  // (time, file)

// The runner's side of a checkpoint.
struct RunProgress {
  std::string scene_file;       // absolute
  std::string scene_hash;       // FNV-1a of the scene file's text: a resume of an edited scene is refused
  std::size_t series_rows = 0;  // data rows of series.csv.partial at the checkpoint
  std::map<double, Snapshot> snapshots;
  VtkFrames particle_frames, contact_frames;
  double watch_last_ke = -1;
  int watch_growing = 0;
  double checkpoint_every = 0;  // the interval the run was given, for its resumption
};

void write_checkpoint(const std::filesystem::path& path, const World& w, const RunProgress& progress);

struct Checkpoint {
  LoadedState state;
  ResumePoint resume;
  RunProgress progress;
};
// Throws std::runtime_error naming the file and line of what is wrong.
Checkpoint read_checkpoint(const std::filesystem::path& path);

// The hash a checkpoint keeps of a scene file's text.
std::string scene_text_hash(const std::string& text);

}  // namespace dssi::runner
