#pragma once
// `dssi matrix collect` and `dssi matrix status`: read a matrix's output directory (plan.json and
// each job's summary.json, from any number of shards) and build its tables.
#include <filesystem>
#include <string>

namespace dssi::runner::matrix {

struct CollectReport {
  std::size_t rows = 0, ok = 0, failed = 0, pending = 0;
  std::string tables_markdown;  // the summary tables, as written to DIR/tables.md
};

// Writes DIR/results.csv and DIR/results.jsonl (one row per job of the matrix, prerequisites
// excluded, in plan order), DIR/tables/<name>.csv and DIR/tables.md; every file atomically.
// Throws std::runtime_error when DIR has no plan.json.
CollectReport collect_matrix(const std::filesystem::path& dir);

// A human-readable account of which jobs are finished, failed or still to run.
std::string matrix_status(const std::filesystem::path& dir);

}  // namespace dssi::runner::matrix
