#pragma once
// `dssi matrix submit --slurm`: the matrix as Slurm job arrays. The prerequisites run as one
// array, the matrix's jobs as a second that starts after it (afterok), and a last job collects
// the tables (afterany). Each array task runs `dssi matrix run --shard i/n` into the same
// output directory.
#include <filesystem>
#include <string>
#include <vector>

#include "runner/matrix/matrix_plan.hpp"

namespace dssi::runner::matrix {

struct SlurmOptions {
  int cpus_per_task = 1;
  bool retry_failed = false;      // the array tasks run failed jobs again
  double checkpoint_every = 0;    // each job checkpoints; a task killed at its time limit resumes
  int max_tasks = 0;           // array tasks per stage (0: one per job)
  std::string partition, time, account;
  std::vector<std::string> extra;  // further sbatch options, passed as given
  bool dry_run = false;        // write the scripts, do not submit
};

struct SubmitReport {
  std::vector<std::filesystem::path> scripts;
  std::vector<std::string> slurm_ids;  // needs (if any), jobs, collect
};

SubmitReport submit_slurm(const Plan& plan, const std::filesystem::path& matrix_file,
                          const std::filesystem::path& out, const std::filesystem::path& exe,
                          const SlurmOptions& opt);

}  // namespace dssi::runner::matrix
