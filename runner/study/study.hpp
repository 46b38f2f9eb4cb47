#pragma once
// A scene's `analysis:` section: each analysis is read from its own keys into a Study, which
// says when it needs the state (snapshot times) and what it computes at the end of the run. The
// reader and the evaluation of each analysis live together in runner/study/<name>.cpp; the
// table of names is in runner/study/study.cpp.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/world.hpp"
#include "runner/analysis/frequency.hpp"
#include "runner/scene/context.hpp"
#include "runner/series_recorder.hpp"
#include "runner/study/study_types.hpp"

namespace dssi::runner {

Snapshot take_snapshot(const World& w);

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- for the analyses' own files ----
// The snapshot taken at time t (an error if the run ended before it), its particles in w's
// order now (the engine may have sorted them since: Scene::reorder_every).
Snapshot snapshot_at(const std::map<double, Snapshot>& s, double t, const World& w);
// A recorded column with its times.
analysis::Signal signal(const SeriesRecorder& series, std::size_t column);
// The box around the disks of `members` at positions x, y.
struct Extent {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  [[nodiscard]] double width() const { return x_hi - x_lo; }
  [[nodiscard]] double height() const { return y_hi - y_lo; }
};
Extent extent_of(std::span<const double> x, std::span<const double> y, std::span<const double> r,
                 std::span<const std::uint32_t> members);

// The Study of an analysis's parameters and its evaluation, needing the state at `snapshots`.
template <class Spec, class Evaluate>
Study make_study(Spec spec, Evaluate evaluate, std::vector<double> snapshots = {}) {
  return {std::move(snapshots), [spec, evaluate](const StudyInputs& in) { return evaluate(spec, in); }};
}

// ---- for the scene reader and the run ----
void read_analysis(SceneContext& cx, const YAML::Node& analysis);
std::vector<double> snapshot_times(const std::vector<Study>& studies);
// Evaluates every study, in the table's order; writes their files (profile.csv) into `dir`.
std::vector<StudyResult> evaluate_studies(const std::vector<Study>& studies, const StudyInputs& in);

}  // namespace dssi::runner
