// The update fused into the force pass's blocks (engine/forces.hpp, BlockUpdate) gives the bits
// of the two passes apart, at any thread count, in input order (most pairs cross blocks, so
// blocks wait for the barrier) and in spatial order (most blocks update at once).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>

#include "scene_builder.hpp"
#include "state_hash.hpp"

using namespace dssi;

namespace {

using test::state_hash;

// the settling bed (friction, both rolling models, bonds, a prescribed group) with a load on the
// soil too, so that every input of the update is exercised
Scene loaded_bed(bool spatial_order) {
  Scene s = test::settling_bed(60, 40);
  s.spatial_order = spatial_order;
  GroupLoad push;
  push.group = 0;
  push.fx = TimeFunction::constant(0.02);
  push.fy = TimeFunction::constant(-0.01);
  push.torque = TimeFunction::constant(1e-5);
  s.loads = {push};
  return s;
}

std::uint64_t run(bool fused, int threads, bool spatial_order, int steps) {
  World w(loaded_bed(spatial_order), threads);
  w.fuse_update(fused);
  REQUIRE(w.fuses_update() == fused);
  w.run(static_cast<std::uint64_t>(steps));
  REQUIRE(w.contacts().builds > 2);
  REQUIRE(w.bonds().size() > 0);
  return state_hash(w.particles());
}

// reached_from[b] by brute force: the lowest block of any pair (i, j) with j in block b
std::vector<std::uint32_t> lowest_block_reaching(const ContactList& l) {
  const std::size_t n = l.offset.size() - 1;
  const std::uint32_t bits = l.block_bits;
  std::vector<std::uint32_t> from(((n - 1) >> bits) + 1);
  for (std::size_t b = 0; b < from.size(); ++b) from[b] = static_cast<std::uint32_t>(b);
  for_each_pair(l, [&](std::uint32_t i, std::uint32_t j, std::uint32_t) {
    from[j >> bits] = std::min(from[j >> bits], i >> bits);
  });
  return from;
}

}  // namespace

TEST_CASE("the fused update gives the bits of separate passes at 1 2 and 3 threads") {
  const int steps = 1000;
  for (bool spatial : {false, true}) {
    CAPTURE(spatial);
    const std::uint64_t apart = run(false, 1, spatial, steps);
    CHECK(run(true, 1, spatial, steps) == apart);
    CHECK(run(true, 2, spatial, steps) == apart);
    CHECK(run(true, 3, spatial, steps) == apart);
  }
}

TEST_CASE("each block knows the lowest block whose pairs reach it") {
  for (bool spatial : {false, true}) {
    CAPTURE(spatial);
    World w(loaded_bed(spatial), 2);
    w.run(300);
    const ContactList& l = w.contacts();
    REQUIRE(l.reached_from.size() >= 4);
    CHECK(l.reached_from == lowest_block_reaching(l));
    // with two threads the second one's run of blocks starts at blocks / 2: in input order
    // some of its blocks are reached from the first thread's and must wait for the barrier
    const std::size_t half = l.reached_from.size() / 2;
    const bool waits = std::any_of(l.reached_from.begin() + static_cast<std::ptrdiff_t>(half), l.reached_from.end(),
                                   [&](std::uint32_t from) { return from < half; });
    if (!spatial) CHECK(waits);
  }
}

TEST_CASE("the update stays a pass of its own where something adds forces after the pairs") {
  Scene energy = loaded_bed(false);
  energy.energy = true;
  CHECK_FALSE(World(energy, 1).fuses_update());
  CHECK(World(loaded_bed(false), 1).fuses_update());
}
