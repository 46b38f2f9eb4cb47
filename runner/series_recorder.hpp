#pragma once
// series.csv: one row per record interval, simulated quantities only (no timings), so two runs
// of one scene compare byte for byte. Written through an AtomicFile.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/world.hpp"
#include "runner/atomic_file.hpp"
#include "runner/scene_file.hpp"

namespace dssi::runner {

class SeriesRecorder {
 public:
  SeriesRecorder(const RunSpec& spec, const World& w, const std::filesystem::path& file);
  // A resumed run's: the first `rows` data rows of `earlier` (the interrupted run's
  // series.csv.partial) are kept, as text and as values; throws when it has fewer, or another
  // header than this scene's.
  SeriesRecorder(const RunSpec& spec, const std::filesystem::path& file, const std::string& earlier, std::size_t rows);
  [[nodiscard]] std::size_t rows() const { return times_.size(); }
  void record(const World& w);
  void commit() { file_.commit(); }
  void flush() { file_.flush(); }  // whole rows so far, in series.csv.partial

  // The recorded values, kept for the end-of-run analyses: times and one column per quantity.
  [[nodiscard]] const std::vector<double>& times() const { return times_; }
  [[nodiscard]] const std::vector<double>& column(std::size_t q) const { return columns_[q]; }

 private:
  std::string header() const;

  const RunSpec& spec_;
  AtomicFile file_;
  std::string line_;
  std::vector<double> times_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace dssi::runner
