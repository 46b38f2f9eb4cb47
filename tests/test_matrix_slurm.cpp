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
  const auto results = d / "slurm" / "results.csv";
  for (int i = 0; i < 600 && !std::filesystem::exists(results); ++i) std::this_thread::sleep_for(std::chrono::seconds(1));
  REQUIRE(std::filesystem::exists(results));
  CHECK(physics_columns(read_csv(results)) == physics_columns(read_csv(d / "local" / "results.csv")));
}
