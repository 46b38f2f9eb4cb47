// A scene in which nothing can turn (no tangential or rolling model at any pair, no bonds, no
// walls, no torque load, no prescribed rotation, no spin) runs an update without rotation
// (engine/integrate.hpp, kTurns). It must give the bits of the full update, and every scene that
// can turn must still turn.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/world.hpp"
#include "scene_builder.hpp"
#include "state_hash.hpp"

using namespace dssi;

namespace {

// Adds a torque load that is zero at all times: the scene now counts as one that can turn, and
// its physics is the same.
Scene with_zero_torque_load(Scene s) {
  GroupLoad l;
  l.group = 0;
  l.torque = TimeFunction::constant(0.0);
  s.loads.push_back(l);
  return s;
}

std::uint64_t run_hash(Scene s, int steps) {
  World w(std::move(s), 1);
  for (int k = 0; k < steps; ++k) w.step();
  return test::state_hash(w.particles());
}

}  // namespace

TEST_CASE("a frictionless bed that cannot turn runs bit for bit as the full update does") {
  // loose frictionless soil thrown about in a box of fixed disks, a block pushed into it: the
  // list is rebuilt as it settles, and the block's prescribed velocity runs the motion path
  const Scene bed = test::settling_bed(30, 10, /*full_physics=*/false);
  CHECK_FALSE(World(bed, 1).turns());
  CHECK(World(with_zero_torque_load(bed), 1).turns());
  CHECK(run_hash(bed, 600) == run_hash(with_zero_torque_load(bed), 600));
  // and without the pushed block: the update without prescribed motion
  Scene still = bed;
  still.motions.clear();
  CHECK_FALSE(World(still, 1).turns());
  CHECK(run_hash(still, 600) == run_hash(with_zero_torque_load(still), 600));
}

TEST_CASE("a frictionless scene still turns a disk that spins or carries a torque load") {
  test::MaterialSpec spec;  // frictionless, no rolling
  const double dt = 1e-4, omega0 = 3.0, torque = 2.0;
  Scene s = test::empty_scene(dt, {test::material(spec)});
  s.groups = {"spun", "loaded"};
  auto spun = test::disk(s, 0, 0, 0.01);
  spun.omega = omega0;
  auto loaded = test::disk(s, 1, 0, 0.01);
  loaded.group = 1;
  const double inertia = loaded.inertia;
  s.particles.add(spun);
  s.particles.add(loaded);
  GroupLoad l;
  l.group = 1;
  l.torque = TimeFunction::constant(torque);
  l.per_particle = true;
  s.loads = {l};
  World w(std::move(s), 1);
  CHECK(w.turns());
  const int n = 1000;
  double theta_ref = 0;  // the leapfrog's own recurrence, step by step
  for (int k = 0; k < n; ++k) {
    w.step();
    theta_ref += omega0 * dt;
  }
  const auto& p = w.particles();
  CHECK(p.omega[0] == omega0);
  CHECK(p.theta[0] == theta_ref);
  // a constant torque: omega_{n} = n T dt / I, to the rounding of n additions
  CHECK(p.omega[1] == doctest::Approx(n * torque * dt / inertia).epsilon(1e-12));
}

TEST_CASE("a spin alone or an angle of -0 makes a scene one that turns") {
  test::MaterialSpec spec;
  Scene s = test::empty_scene(1e-4, {test::material(spec)});
  s.particles.add(test::disk(s, 0, 0, 0.01));
  CHECK_FALSE(World(s, 1).turns());
  Scene spun = s;
  spun.particles.omega[0] = -1e-3;
  CHECK(World(spun, 1).turns());
  // +0 added to -0 gives +0: the full update would change that angle's sign bit
  Scene negative_zero = s;
  negative_zero.particles.theta[0] = -0.0;
  CHECK(World(negative_zero, 1).turns());
}
