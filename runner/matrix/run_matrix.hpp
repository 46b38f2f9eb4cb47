#pragma once
// `dssi matrix run`: the jobs of a plan, several at once as child processes of the dssi command
// (one crash or blow-up cannot take the others down), resumable, optionally a shard of the jobs.
#include <filesystem>

#include "runner/matrix/matrix_plan.hpp"

namespace dssi::runner::matrix {

enum class Stage { all, needs, jobs };  // which jobs this invocation runs

struct Shard {
  int index = 0, count = 1;  // this runs jobs k with k % count == index, in plan order per stage
};

struct MatrixRunOptions {
  std::filesystem::path out;
  std::filesystem::path exe;   // the dssi executable that runs one job (`dssi run`)
  int jobs = 0, threads = 0;   // 0: chosen from the cores
  Shard shard;
  Stage stage = Stage::all;
  bool retry_failed = false;
  double checkpoint_every = 0;     // passed to each job's `dssi run`; an interrupted job resumes
  double progress_seconds = 10;    // between progress lines when stderr is not a terminal
  double wait_seconds = 7 * 86400;  // how long a shard waits for another shard's prerequisite
};

struct MatrixRunReport {
  int ran = 0, failed = 0, skipped = 0, left = 0;
  int interrupted_jobs = 0;  // stopped by a signal of their own: left to run again
  bool interrupted = false;
};

// Parses "i/n" (0 <= i < n); throws std::invalid_argument.
Shard parse_shard(const std::string& text);

MatrixRunReport run_matrix(Plan& plan, const MatrixRunOptions& opt);

// Is every job of the plan finished (ok or failed; with only_ok, ok)?
bool plan_finished(const Plan& plan, const std::filesystem::path& out, bool only_ok = false);

}  // namespace dssi::runner::matrix
