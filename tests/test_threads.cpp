// Same input, bit-identical output for any thread count: a settling bed with every feature on
// (friction, both rolling models, damping, bonds, a prescribed group, contact-list rebuilds).
#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "engine/integrate.hpp"
#include "scene_builder.hpp"
#include "state_hash.hpp"

using namespace dssi;

namespace {

using test::state_hash;

std::uint64_t run_with_threads(int threads, int steps, bool spatial_order = false, int columns = 60, int rows = 40) {
  Scene s = test::settling_bed(columns, rows);
  s.spatial_order = spatial_order;
  World w(s, threads);
  REQUIRE(w.threads() == threads);
  if (spatial_order) REQUIRE_FALSE(std::is_sorted(w.ids().begin(), w.ids().end()));  // the order is in force
  w.run(static_cast<std::uint64_t>(steps));
  REQUIRE(w.contacts().builds > 2);
  REQUIRE(w.bonds().size() > 0);
  return state_hash(w.particles());
}

}  // namespace

TEST_CASE("identical output for 1 and 2 threads on a settling bed with every feature on") {
  const int steps = 1500;
  const std::uint64_t one = run_with_threads(1, steps);
  const std::uint64_t two = run_with_threads(2, steps);
  const std::uint64_t three = run_with_threads(3, steps);
  CHECK(one == two);
  CHECK(one == three);
}

TEST_CASE("identical output for 1 and 2 threads in the engine's spatial order") {
  const std::uint64_t one = run_with_threads(1, 1500, true);
  CHECK(one == run_with_threads(2, 1500, true));
}

TEST_CASE("identical output for 1 and 2 threads where one thread updates in several ranges of larger blocks") {
  // one thread updates kMaxLeapfrogRange particles at a time, two the force pass's blocks, which
  // from 8,192 particles grow past 256 (16 or more of them)
  const std::size_t n = test::settling_bed(130, 66).particles.size();
  REQUIRE(n > kMaxLeapfrogRange);
  REQUIRE(pair_block_bits(n) > 8);
  CHECK(run_with_threads(1, 300, false, 130, 66) == run_with_threads(2, 300, false, 130, 66));
}

TEST_CASE("switching between 1 and 2 threads mid-run (the runner's thread tuner) changes no bit") {
  // the tuner may change the count at any step: here every 7 steps, against a run on 1 thread
  const int steps = 1500;
  const std::uint64_t one = run_with_threads(1, steps);
  World w(test::settling_bed(60, 40), 2);
  for (int s = 0; s < steps; ++s) {
    if (s % 7 == 0) w.set_threads(1 + (s / 7) % 2);
    w.step();
  }
  CHECK(state_hash(w.particles()) == one);
}
