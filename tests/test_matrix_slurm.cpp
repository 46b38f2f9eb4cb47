// `dssi matrix submit --slurm` against a real Slurm (tools/slurm-ci.sh start makes a one-node
// cluster; .ci/run does): the collected table of the submitted matrix must equal a local run's.
// Skips, saying so, where no Slurm answers.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "tests/matrix_helpers.hpp"

using namespace dssi::test;

TEST_CASE("matrix submit --slurm: prerequisite array - job array - collect - same table as a local run") {
  if (std::system("command -v sbatch > /dev/null 2>&1 && sinfo -h > /dev/null 2>&1") != 0) {
    MESSAGE("skipped: no Slurm answers here (start one with tools/slurm-ci.sh start)");
    return;
  }
  const std::string m = source_path("experiments/frequency_sweep/fast.yaml");
  const auto d = fresh_dir("mx_slurm");
  REQUIRE(run_dssi("matrix run " + m + " -o " + (d / "local").string(), d / "local.log") == 0);
  // two array tasks for the five jobs: each runs a shard
  REQUIRE(run_dssi("matrix submit " + m + " -o " + (d / "slurm").string() + " --slurm --max-tasks 2 --time 10",
                   d / "submit.log") == 0);
  INFO(read_file(d / "submit.log"));
  CHECK(read_file(d / "slurm" / "slurm" / "jobs.sbatch").find("--shard ${SLURM_ARRAY_TASK_ID}/2") != std::string::npos);
  // status and collect answer from the moment submit returns, before any task has started
  CHECK(run_dssi("matrix status " + (d / "slurm").string(), d / "status.log") == 0);
  CHECK(read_file(d / "status.log").find("jobs: ") != std::string::npos);
  const auto results = d / "slurm" / "results.csv";
  for (int i = 0; i < 600 && !std::filesystem::exists(results); ++i) std::this_thread::sleep_for(std::chrono::seconds(1));
  REQUIRE(std::filesystem::exists(results));
  CHECK(physics_columns(read_csv(results)) == physics_columns(read_csv(d / "local" / "results.csv")));
  // a finished directory: submitting again submits nothing, and says so
  REQUIRE(run_dssi("matrix submit " + m + " -o " + (d / "slurm").string() + " --slurm", d / "again.log") == 0);
  CHECK(read_file(d / "again.log").find("nothing submitted") != std::string::npos);
}

TEST_CASE("matrix status and collect answer right after submit - before the first task starts") {
  // --dry-run writes the scripts and the plan but queues nothing: the state a queued matrix is
  // in before its first task starts, whatever the cluster's speed
  const std::string m = source_path("experiments/frequency_sweep/fast.yaml");
  const auto d = fresh_dir("mx_submit_status");
  REQUIRE(run_dssi("matrix submit " + m + " -o " + (d / "q").string() + " --slurm --dry-run --retry-failed --checkpoint-every 0.5",
                   d / "submit.log") == 0);
  // the array tasks run failed jobs again, and checkpoint (and resume) theirs
  const std::string jobs = read_file(d / "q" / "slurm" / "jobs.sbatch");
  CHECK(jobs.find(" --retry-failed") != std::string::npos);
  CHECK(jobs.find(" --checkpoint-every 0.5") != std::string::npos);
  CHECK(run_dssi("matrix status " + (d / "q").string(), d / "status.log") == 0);
  CHECK(read_file(d / "status.log").find("jobs: 0 of 5 ok, 0 failed, 5 to run") != std::string::npos);
  CHECK(run_dssi("matrix collect " + (d / "q").string(), d / "collect.log") == 3);  // 3: jobs still to run
  std::filesystem::remove_all(d);
}
