// The runner's thread tuner (runner/thread_tuner.hpp) on a simulated clock: each step takes a
// fixed time at each thread count, as on an idle machine (2 threads twice as fast) or beside
// another busy process (2 threads three times slower than 1, as measured in
// docs/performance.md, "Contention"). What it must do follows from its contract: run the faster
// count after one probe of each, measure again after `hold` windows, and keep the first probe
// short, since on a busy machine that probe's window at 2 threads is time lost.
#include <doctest/doctest.h>

#include <map>
#include <utility>

#include "runner/thread_tuner.hpp"

using dssi::runner::ThreadTuner;

namespace {

struct Clock {
  explicit Clock(std::map<int, double> s) : step_s(std::move(s)) {}
  std::map<int, double> step_s;  // seconds a step takes at each thread count
  double now = 0;
  std::map<int, double> time_at;  // wall time spent at each count
};

// Runs `steps` steps from 2 threads, as run_scene does; returns the count after the last.
int run(ThreadTuner& tuner, Clock& clock, int steps) {
  int threads = 2;
  for (int s = 0; s < steps; ++s) {
    clock.now += clock.step_s.at(threads);
    clock.time_at[threads] += clock.step_s.at(threads);
    threads = tuner.after_step(clock.now);
  }
  return threads;
}

}  // namespace

TEST_CASE("thread tuner: beside a busy process it settles on 1 thread after a short first probe") {
  const double window = 0.02, first = 0.005;
  ThreadTuner tuner(2, false, window, 100, first);
  Clock clock({{1, 1e-4}, {2, 3e-4}});
  CHECK(run(tuner, clock, 2000) == 1);
  // The first probe at 2 threads lasts one first window (plus the untimed first step and the step
  // that crosses the window's end): not a full window.
  const double first_probe_at_2 = first + 2 * clock.step_s[2];
  CHECK(clock.time_at[2] <= doctest::Approx(first_probe_at_2).epsilon(1e-9));
  CHECK(clock.time_at[2] < window);
}

TEST_CASE("thread tuner: where a 2-thread step takes a scheduler slice the first probe lasts one timed step") {
  // beside a busy process a descheduled thread holds its partner at each barrier: a step of a
  // small scene then takes milliseconds at 2 threads, against 0.1 ms at 1
  ThreadTuner tuner(2, false, 0.02, 100, 0.005);
  Clock clock({{1, 1e-4}, {2, 10e-3}});
  CHECK(run(tuner, clock, 2000) == 1);
  // the untimed first step and one timed step: 20 ms, where a window of 3 steps would be 40
  CHECK(clock.time_at[2] <= doctest::Approx(2 * 10e-3).epsilon(1e-9));
}

TEST_CASE("thread tuner: on an idle machine it keeps 2 threads") {
  ThreadTuner tuner(2, false, 0.02, 100, 0.005);
  Clock clock({{1, 2e-4}, {2, 1e-4}});
  CHECK(run(tuner, clock, 5000) == 2);
  // one first window at 1 thread, and later probes of full windows, never more than one window
  // per hold of 100 (each probe: one window at each count)
  const double total = clock.now;
  const double probes = 1 + total / (100 * 0.02);
  CHECK(clock.time_at[1] <= doctest::Approx(0.005 + probes * (0.02 + 2e-4)).epsilon(1e-9));
}

TEST_CASE("thread tuner: after its hold it measures again and follows a machine that got freer") {
  ThreadTuner tuner(2, false, 0.02, 10, 0.005);
  Clock clock({{1, 1e-4}, {2, 3e-4}});
  CHECK(run(tuner, clock, 1000) == 1);  // busy: 1 thread
  clock.step_s[2] = 0.5e-4;             // the other process ended
  // within one hold (10 windows of 0.02 s at 1e-4 s a step: 2,000 steps) and a probe
  CHECK(run(tuner, clock, 4000) == 2);
}

TEST_CASE("thread tuner: a fixed count never changes and one thread has nothing to choose") {
  ThreadTuner fixed(2, true, 0.02, 100, 0.005);
  Clock clock({{1, 1e-4}, {2, 3e-4}});
  CHECK(run(fixed, clock, 1000) == 2);
  CHECK(fixed.steps_at().at(2) == 1000);
  ThreadTuner one(1, false, 0.02, 100, 0.005);
  int t = 1;
  for (int s = 0; s < 100; ++s) t = one.after_step(s * 1e-4);
  CHECK(t == 1);
}
