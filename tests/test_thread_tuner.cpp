// The runner's thread tuner (runner/thread_tuner.hpp) on a simulated clock: each step takes a
// fixed time at each thread count, as on an idle machine (2 threads twice as fast) or beside
// another busy process (2 threads three times slower than 1, as measured in
// docs/performance.md, "Contention"). What it must do follows from its contract: run the faster
// count after one probe of each, measure again after `hold` windows, keep the first probe short
// and end a 2-thread window early once it is clearly slower (on a busy machine those windows are
// time lost), choose 1 thread only where it is more than 10 % faster, and not be misled by a rate
// that changes as the scene does.
#include <doctest/doctest.h>

#include <functional>
#include <map>
#include <utility>

#include "runner/thread_tuner.hpp"

using dssi::runner::ThreadTuner;

namespace {

struct Clock {
  explicit Clock(std::map<int, double> s) : step_s(std::move(s)) {}
  std::map<int, double> step_s;   // seconds a step takes at each thread count
  std::map<int, double> time_at;  // stepping time spent at each count
  // a step's cost relative to step_s, as a function of the stepping time so far (a scene that
  // changes as it runs)
  std::function<double(double)> cost = [](double) { return 1.0; };
  [[nodiscard]] double now() const {
    double sum = 0;
    for (const auto& [threads, seconds] : time_at) sum += seconds;
    return sum;
  }
};

// Runs `steps` steps, starting at the tuner's count as run_scene does; returns the count after
// the last.
int run(ThreadTuner& tuner, Clock& clock, int steps) {
  int threads = tuner.current();
  for (int s = 0; s < steps; ++s) {
    clock.time_at[threads] += clock.step_s.at(threads) * clock.cost(clock.now());
    threads = tuner.after_step(clock.now());
  }
  return threads;
}

}  // namespace

TEST_CASE("thread tuner: beside a busy process it settles on 1 thread and each probe's 2-thread window is short") {
  // 2 threads three times slower. Every probe's window at 2 threads ends once it has run 2 ms
  // at under half the 1-thread rate (plus the step that crosses that mark): far less than a
  // first window (5 ms) or a full one (20 ms).
  const double window = 0.02, slow_mark = 0.002;
  ThreadTuner tuner(2, false, window, 10);
  Clock clock({{1, 1e-4}, {2, 3e-4}});
  CHECK(tuner.current() == 1);  // the probe starts at 1 thread, with the untimed first step
  CHECK(run(tuner, clock, 20000) == 1);
  // probes: the first, then one per hold of 10 windows at 1 thread (0.2 s of stepping)
  const double probes = 1 + clock.time_at[1] / (10 * window);
  CHECK(clock.time_at[2] <= doctest::Approx(probes * (slow_mark + clock.step_s[2])).epsilon(1e-9));
  CHECK(clock.time_at[2] > slow_mark);  // it did probe
}

TEST_CASE("thread tuner: where a 2-thread step takes a scheduler slice the first probe lasts one step") {
  // beside a busy process a descheduled thread holds its partner at each barrier: a step of a
  // small scene then takes milliseconds at 2 threads, against 0.1 ms at 1
  ThreadTuner tuner(2, false, 0.02, 100);
  Clock clock({{1, 1e-4}, {2, 10e-3}});
  CHECK(run(tuner, clock, 2000) == 1);
  // one step at 2 threads: 10 ms, where a window of 3 steps would be 30
  CHECK(clock.time_at[2] == doctest::Approx(10e-3).epsilon(1e-9));
}

TEST_CASE("thread tuner: on an idle machine it keeps 2 threads") {
  ThreadTuner tuner(2, false, 0.02, 100);
  Clock clock({{1, 2e-4}, {2, 1e-4}});
  CHECK(run(tuner, clock, 5000) == 2);
  // the untimed first step and two first windows at 1 thread, and later probes of two full
  // windows each, one probe per hold of 100 windows at most (each window may overrun by the step
  // that crosses its end)
  const double total = clock.now();
  const double probes = total / (100 * 0.02);
  CHECK(clock.time_at[1] <=
        doctest::Approx(2e-4 + 2 * (0.02 / 4 + 2e-4) + probes * 2 * (0.02 + 2e-4)).epsilon(1e-9));
}

TEST_CASE("thread tuner: it chooses 1 thread only where that is more than 10 percent faster") {
  ThreadTuner close(2, false, 0.02, 100);
  Clock near({{1, 1e-4}, {2, 1.05e-4}});  // 1 thread 5 % faster: within a window's scatter
  CHECK(run(close, near, 2000) == 2);
  ThreadTuner clear(2, false, 0.02, 100);
  Clock apart({{1, 1e-4}, {2, 1.2e-4}});  // 1 thread 20 % faster
  CHECK(run(clear, apart, 2000) == 1);
}

TEST_CASE("thread tuner: a rate that grows as the scene runs does not decide the probe") {
  // The rate grows by 60 % over each 5 ms first window (a scene whose work falls as it runs),
  // and 2 threads are 1.2 times faster throughout. Timed at 2 threads first and at 1 thread
  // after, 1 thread would look 1.22 times faster; with 1-thread windows on both sides of the
  // 2-thread one, a rate linear in time weighs on both alike.
  ThreadTuner tuner(2, false, 0.02, 100);
  Clock clock({{1, 1e-4}, {2, 1e-4 / 1.2}});
  const double tau = 0.005 / 0.6;
  clock.cost = [tau](double t) { return 1 / (1 + t / tau); };
  CHECK(run(tuner, clock, 1000) == 2);
  // only the untimed first step and the first probe's two windows ran at 1 thread
  CHECK(clock.time_at[1] <= doctest::Approx(1e-4 + 2 * (0.005 + 1e-4)).epsilon(1e-9));
}

TEST_CASE("thread tuner: after its hold it measures again and follows a machine that got freer") {
  ThreadTuner tuner(2, false, 0.02, 10);
  Clock clock({{1, 1e-4}, {2, 3e-4}});
  CHECK(run(tuner, clock, 1000) == 1);  // busy: 1 thread
  clock.step_s[2] = 0.5e-4;             // the other process ended
  // within one hold (10 windows of 0.02 s at 1e-4 s a step: 2,000 steps) and a probe
  CHECK(run(tuner, clock, 4000) == 2);
}

TEST_CASE("thread tuner: a fixed count never changes and one thread has nothing to choose") {
  ThreadTuner fixed(2, true, 0.02, 100);
  Clock clock({{1, 1e-4}, {2, 3e-4}});
  CHECK(run(fixed, clock, 1000) == 2);
  CHECK(fixed.steps_at().at(2) == 1000);
  ThreadTuner one(1, false, 0.02, 100);
  int t = 1;
  for (int s = 0; s < 100; ++s) t = one.after_step(s * 1e-4);
  CHECK(t == 1);
}
