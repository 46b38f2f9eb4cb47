#pragma once
// What an analysis of a scene's `analysis:` section is once read (runner/study/study.hpp).
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dssi {
class World;
}

namespace dssi::runner {

class SeriesRecorder;

struct StudyResult {
  std::string name, unit;
  double value = 0;
  std::optional<double> paper, analytic;
};

// Positions of all particles at a moment of the run (by the scene's ids: the engine's order may
// change after it), a periodic cell's lengths and normal stresses (xx, yy), and the flat walls'
// displacements.
struct Snapshot {
  double time = 0;
  std::vector<double> x, y;
  double cell_length[2] = {0, 0}, cell_stress[2] = {0, 0};
  std::vector<double> wall_ux, wall_uy;  // the flat walls' displacements
};

// What an analysis sees at the end of a run; `dir` is where it may write a file of its own.
struct StudyInputs {
  const World& world;
  const SeriesRecorder& series;
  const std::map<double, Snapshot>& snapshots;
  const std::string& dir;
};

struct Study {
  std::vector<double> snapshot_times;  // moments whose state it needs
  std::function<std::vector<StudyResult>(const StudyInputs&)> evaluate;
};

}  // namespace dssi::runner
