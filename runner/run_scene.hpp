#pragma once
// `dssi run`: one scene file to DIR/summary.json, DIR/series.csv and DIR/run.log.
#include <chrono>
#include <filesystem>
#include <map>
#include <string>

#include "runner/scene_file.hpp"
#include "runner/study/study.hpp"

namespace dssi::runner {

struct RunOptions {
  std::filesystem::path out;
  int threads = 0;              // 0: OpenMP's default
  double progress_seconds = 2;  // wall-time interval between progress lines
  bool generic_kernel = false;  // benchmarks: every contact slot compiled in (same physics)
  std::string lanes = "auto";  // the contact kernel's SIMD lanes: auto (where they pay), scalar, or a width on every step
  bool fixed_threads = false;   // run at `threads` throughout (benchmarks); else runner/thread_tuner.hpp
  double tuner_window_seconds = 0.02;  // the tuner's measuring window (tests: 0 switches every 3 steps)
  // whether the tuner may ask the kernel how many cores are free (runner/free_cores.hpp), and skip
  // timing 2 threads when none is (tests that need it to switch counts turn it off)
  bool tuner_free_cores = true;
  double checkpoint_every = 0;  // simulated seconds between checkpoints (DIR/checkpoint.csv); 0: none
  // Where setup_time_s starts: the options are made at the top of main, before the scene is read.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

struct RunOutcome {
  bool ok = false;
  std::vector<StudyResult> results;  // of the scene's analysis section
  std::string error;
  double wall_seconds = 0;      // from the first step's start to the end, outputs included
  double setup_seconds = 0;     // from RunOptions::started to the first step: reading, generating, the first list
  std::uint64_t steps = 0;      // the world's step count at the end
  std::uint64_t steps_run = 0;  // of them, the steps this process ran (fewer for a resumed run)
  int interrupted_by = 0;  // the signal that stopped the run (SIGINT, SIGTERM), else 0
  std::map<int, std::uint64_t> thread_steps;  // steps run at each thread count
  int probes_skipped = 0;  // the tuner's probes that found no free core for a second thread
};

// Runs the scene; never throws for a failure inside the run (it is recorded in summary.json
// with status "failed"). Input errors (bad scene) are thrown before anything is written, and so
// is DirectoryInUse. SIGINT or SIGTERM stops the run at the end of a step with status
// "interrupted" and its series so far in series.csv.partial.
// The spec is taken by value: its particles move into the engine.
RunOutcome run_scene(RunSpec spec, const RunOptions& opt);

// `dssi run --resume DIR`: goes on from DIR/checkpoint.csv (runner/checkpoint_file.hpp) with the
// scene file it names, which must be unchanged, to the result the uninterrupted run gives, bit
// for bit. Input errors (no checkpoint, a changed scene) are thrown before DIR is touched.
RunOutcome resume_run(const std::filesystem::path& dir, RunOptions opt);

}  // namespace dssi::runner
