#pragma once
// Evaluates a scene's `analysis:` section at the end of its run: each result with the values it
// is compared with (the paper's, and an analytic one where it exists).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/world.hpp"
#include "runner/analysis_spec.hpp"
#include "runner/series_recorder.hpp"

namespace dssi::runner {

struct StudyResult {
  std::string name, unit;
  double value = 0;
  std::optional<double> paper, analytic;
};

// Positions of all particles at a moment of the run.
struct Snapshot {
  double time = 0;
  std::vector<double> x, y;
};

// Times at which the analyses need the state.
std::vector<double> snapshot_times(const AnalysisSpec& a);
Snapshot take_snapshot(const World& w);

// Evaluates the analyses at the end of the run; writes profile.csv (settlement) into `dir` when
// asked for. Snapshots are matched to the times of snapshot_times().
std::vector<StudyResult> evaluate_analyses(const AnalysisSpec& a, const World& w,
                                           const SeriesRecorder& series,
                                           const std::map<double, Snapshot>& snapshots,
                                           const std::string& dir);

}  // namespace dssi::runner
