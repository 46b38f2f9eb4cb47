#pragma once
// What a finished job left in its directory: summary.json, read back.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace dssi::runner::matrix {

struct JobSummary {
  std::string status;  // "ok" or "failed"
  std::string error;
  std::map<std::string, double> results;  // the scene's analysis results (NaN for null)
  std::map<std::string, double> numbers;  // top-level numbers: steps, wall_time_s, ...
};

// std::nullopt when the job has not finished: no summary.json, one that does not parse, or one
// of a run stopped by a signal (status "interrupted": it is run again, not counted as failed).
std::optional<JobSummary> read_job_summary(const std::filesystem::path& dir);

// The job's run was stopped by a signal (its summary says "interrupted").
bool job_interrupted(const std::filesystem::path& dir);

}  // namespace dssi::runner::matrix
