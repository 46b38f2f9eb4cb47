// The runner's thread tuner (runner/thread_tuner.hpp) on a simulated clock: each step takes a
// fixed time at each thread count, as on an idle machine (2 threads twice as fast) or beside
// another busy process (2 threads three times slower than 1, as measured in
// docs/performance.md, "Contention"). What it must do follows from its contract: run the faster
// count after one probe of each, measure again after `hold` windows, keep the first probe short
// and end a 2-thread window early once it is clearly slower (on a busy machine those windows are
// time lost), choose 1 thread only where it is more than 10 % faster, and not be misled by a rate
// that changes as the scene does.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <map>
#include <optional>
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

TEST_CASE("thread tuner: where no core is free for a second thread it never times 2 threads") {
  // the kernel's count (runner/free_cores.hpp) says one free core, ours, at every look
  ThreadTuner tuner(2, false, 0.02, 10, [] { return std::optional<int>(1); });
  Clock clock({{1, 1e-4}, {2, 3e-4}});
  CHECK(run(tuner, clock, 20000) == 1);
  CHECK(clock.time_at[2] == 0);
  // A skipped probe after the first window (5 ms), then one per 6 windows (a skip holds 5, then
  // the next probe's 1-thread window), each of them 0.02 s and at most one step more; each
  // probe's window had 4 looks or more, one every quarter window at 0.1 ms a step.
  const double after_first = clock.now() - (0.005 + 1e-4);
  CHECK(tuner.probes_skipped() >= 1 + static_cast<int>(after_first / (6 * (0.02 + 1e-4))));
}

TEST_CASE("thread tuner: a machine full at some looks only or no answer from the kernel times 2 threads as usual") {
  // processes passing through: full at every other look
  int looks = 0;
  ThreadTuner passing(2, false, 0.02, 100, [&looks] { return std::optional<int>(++looks % 2 == 1 ? 1 : 2); });
  Clock idle({{1, 2e-4}, {2, 1e-4}});
  CHECK(run(passing, idle, 5000) == 2);
  CHECK(passing.probes_skipped() == 0);
  // where the kernel cannot tell (not Linux, a pinned cluster job)
  ThreadTuner unknown(2, false, 0.02, 100, [] { return std::optional<int>(); });
  Clock busy({{1, 1e-4}, {2, 3e-4}});
  CHECK(run(unknown, busy, 2000) == 1);
  CHECK(busy.time_at[2] > 0);
  CHECK(unknown.probes_skipped() == 0);
}

TEST_CASE("thread tuner: a window too short for 4 looks is timed at 2 threads even on a full machine") {
  // 10 ms a step: the first window (5 ms) is one step, one look at its start and one after it
  ThreadTuner tuner(2, false, 0.02, 100, [] { return std::optional<int>(1); });
  Clock clock({{1, 10e-3}, {2, 30e-3}});
  CHECK(run(tuner, clock, 50) == 1);
  CHECK(clock.time_at[2] > 0);
  CHECK(tuner.probes_skipped() == 0);
}

TEST_CASE("thread tuner: a scene that slows as it runs starts no probe where every thread has a core") {
  // a step's cost grows by its own size every 0.05 s of stepping (a bed settling), 2 threads
  // twice as fast throughout; 1,500 steps take 0.05 (e^3 - 1) = 0.95 s at 2 threads, within one
  // hold (2 s), and the rate falls 20-fold
  auto slowing = [](double t) { return 1 + t / 0.05; };
  ThreadTuner told(2, false, 0.02, 100, [] { return std::optional<int>(2); });
  Clock a({{1, 2e-4}, {2, 1e-4}});
  a.cost = slowing;
  CHECK(run(told, a, 1500) == 2);
  // no answer from the kernel: each fall of the rate below 0.7 of the chosen one starts a probe
  ThreadTuner blind(2, false, 0.02, 100);
  Clock b({{1, 2e-4}, {2, 1e-4}});
  b.cost = slowing;
  run(blind, b, 1500);
  // told: only the untimed first step and the first probe's two windows ran at 1 thread (each
  // window may overrun by a step, 2e-4 * (1 + 0.015 / 0.05) = 2.6e-4 s at most by then)
  CHECK(a.time_at[1] <= 2.6e-4 + 2 * (0.005 + 2.6e-4));
  CHECK(b.time_at[1] > a.time_at[1] + 2 * 0.02);  // at least one more probe
}
