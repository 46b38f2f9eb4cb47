// Stability at the extremes (issue 5): dt across the critical step, foundation/soil stiffness
// ratios from 0.001 to 10,000, damping from none to overdamped, and the blow-up checks that stop
// a run as failed with a message instead of letting it finish wrong.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <random>

#include "engine/world.hpp"
#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/yaml_reader.hpp"
#include "scene_builder.hpp"
#include "tests/temp_files.hpp"

using namespace dssi;
using namespace dssi::runner;
using dssi::test::fresh_dir;

namespace {

RunSpec spec_of(Scene scene, std::uint64_t steps, std::uint64_t record_every) {
  RunSpec s;
  s.name = "extreme";
  s.scene = std::move(scene);
  s.steps = steps;
  s.record_every = record_every;
  Quantity ke;
  ke.kind = Quantity::Kind::kinetic_energy;
  ke.column = "kinetic_energy";
  s.quantities = {ke};
  return s;
}

RunOutcome run(const RunSpec& spec, const std::string& name) {
  RunOptions opt;
  opt.out = fresh_dir(name);
  opt.progress_seconds = 1e9;
  return run_scene(spec, opt);
}

// The shared bonded patch with k_t = 0: its critical step is exact.
Scene hex_patch(int n_side) {
  Scene s = test::bonded_hex_patch(n_side, 0.0, 7, false);
  s.allow_unstable_dt = true;
  return s;
}

}  // namespace

TEST_CASE("dt from 0.05 to 0.98 of the critical step runs - 1.05 and 1.2 are stopped as blow-ups") {
  Scene probe = hex_patch(6);
  probe.dt = 1e-6;
  const double crit = World(probe).critical_step().dt;
  for (double f : {0.05, 0.25, 0.5, 0.9, 0.98, 1.05, 1.2}) {
    CAPTURE(f);
    Scene s = hex_patch(6);
    s.dt = f * crit;
    const auto steps = static_cast<std::uint64_t>(std::ceil(200 / f));  // about 30 periods of the top mode
    const RunOutcome o = run(spec_of(s, steps, 10), "extreme_dt");
    if (f < 1) {
      CHECK(o.ok);
    } else {
      REQUIRE_FALSE(o.ok);
      CHECK(o.error.find("blow-up at step") != std::string::npos);
      CHECK(o.error.find("dt / critical = " + std::string(f < 1.1 ? "1.05" : "1.2")) != std::string::npos);
      CHECK(o.steps < steps);  // stopped early, not run to the end
    }
  }
}

TEST_CASE("an overlap beyond half the smaller radius stops the run naming the pair") {
  // a 1 kg disk on a 100 N/m contact under gravity would rest at m g / k = 0.098 m of overlap,
  // twice its radius: a contact far too soft for its load
  test::MaterialSpec m;
  m.k_n = 100;
  m.c_n = test::damping_for(0.5, 100, 1.0);
  Scene s = test::empty_scene(1e-3, {test::material(m)});
  s.gravity = {0, -9.81};
  s.particles.add(test::disk(s, 0, 0, 0.05, 0, true));
  auto d = test::disk(s, 0, 0.1, 0.05);
  d.mass = 1.0;
  s.particles.add(d);
  const RunOutcome o = run(spec_of(s, 2000, 10), "extreme_overlap");
  REQUIRE_FALSE(o.ok);
  CHECK(o.error.find("particles 0 and 1 overlap by") != std::string::npos);
  CHECK(o.error.find("too soft for its load") != std::string::npos);
  // it stops when the overlap first passes r / 2 = 0.025 m: falling from rest, y = g t^2 / 2 at
  // most, so not before t = sqrt(2 * 0.025 / g) = 71 ms
  CHECK(static_cast<double>(o.steps) * 1e-3 >= 0.071);
  CHECK(static_cast<double>(o.steps) * 1e-3 < 0.5);
}

TEST_CASE("foundation/soil stiffness ratios from 0.001 to 10000: static settlement of the column") {
  // a soil disk on a fixed base (k_1 = k_s) carrying a foundation disk (foundation-soil pair
  // k_2 = ratio k_s), all bonded, damped at zeta = 0.7 per contact; dt at half the critical step
  for (double ratio : {0.001, 0.1, 1.0, 100.0, 10000.0}) {
    CAPTURE(ratio);
    // k_s so stiff that the softest spring (ratio 0.001) deflects m g / k_2 = 1 mm, 2 % of r
    const double ks = 1e7, m = 1.0, g = 9.81, k2 = ratio * ks;
    const std::string yaml = fmt::format(R"(gravity: [0, -9.81]
dt: 1.0e-6
duration: 1.0
materials:
  soil: {{density: 1000, k_n: {ks}, c_n: {c1}, bonded: true}}
  foundation: {{density: 1000, k_n: {k2}, c_n: {c2}, bonded: true}}
pairs:
  - {{materials: [soil, foundation], k_n: {k2}, c_n: {c2}}}
particles:
  - disk: {{material: soil, group: base, x: 0, y: 0, radius: 0.05, fixed: true}}
  - disk: {{material: soil, group: soil, x: 0, y: 0.1, radius: 0.05, mass: 1.0}}
  - disk: {{material: foundation, group: foundation, x: 0, y: 0.2, radius: 0.05, mass: 1.0}}
record: {{every: 1.0e-3, quantities: [group.foundation.uy]}}
)", fmt::arg("ks", ks), fmt::arg("k2", k2), fmt::arg("c1", test::damping_for(0.7, ks, m)),
                                         fmt::arg("c2", test::damping_for(0.7, k2, m / 2)));
    RunSpec spec = load_scene_text(yaml, "column.yaml");
    const double crit = World(spec.scene).critical_step().dt;
    spec.scene.dt = 0.5 * crit;
    // long enough for the slowest mode to decay e^-12: w_min >= sqrt(min(k1, k2) / (2 m))
    const double w_min = std::sqrt(std::min(ks, k2) / (2 * m));
    const double duration = 12 / (0.7 * w_min) + 0.05;
    spec.steps = static_cast<std::uint64_t>(duration / spec.scene.dt);
    spec.record_every = std::max<std::uint64_t>(1, spec.steps / 200);
    World w(spec.scene);
    w.run(spec.steps);
    const double u_soil = -2 * m * g / ks, u_f = u_soil - m * g / k2;
    const Particles& p = w.particles();
    CHECK(p.y[2] - p.y0[2] == doctest::Approx(u_f).epsilon(1e-3));
    CHECK(p.y[1] - p.y0[1] == doctest::Approx(u_soil).epsilon(1e-3));
  }
}

TEST_CASE("damping from none to overdamped: restitution of a disk dropped on a fixed one") {
  // e(zeta) of the clipped linear dashpot: 1 at zeta = 0 and falling with zeta (the contact ends
  // when the clipped force reaches zero, so e stays above 0 even past critical damping);
  // every case stable at half the damped critical step
  double previous = 2;
  for (double zeta : {0.0, 0.3, 0.9, 1.0, 2.0, 5.0}) {
    CAPTURE(zeta);
    const double k = 1e5, m = test::disk_mass(0.01, 2500), v0 = 1.0;
    test::MaterialSpec ms;
    ms.k_n = k;
    ms.c_n = test::damping_for(zeta, k, m);
    Scene s = test::empty_scene(1.0, {test::material(ms)});
    s.particles.add(test::disk(s, 0, 0, 0.01, 0, true));
    auto d = test::disk(s, 0, 0.0201, 0.01);
    d.vy = -v0;
    s.particles.add(d);
    s.dt = 1e-7;
    s.dt = 0.5 * World(s).critical_step().dt;
    World w(s);
    const double w0 = std::sqrt(k / m);
    w.run(static_cast<std::uint64_t>((20 + 40 * zeta) / w0 / s.dt));  // long past the contact
    const double e = w.particles().vy[1] / v0;
    CHECK(std::isfinite(e));
    CHECK(e <= previous + 1e-12);  // never more elastic with more damping
    // undamped: the leapfrog map's restitution error is at most 0.126 (w h)^2 (test_normal_impact)
    const double wh = w0 * s.dt;
    if (zeta == 0.0) CHECK(std::abs(e - 1) <= 0.126 * wh * wh);
    previous = e;
  }
}

TEST_CASE("the smallest scenes: one free disk falls as the leapfrog map says - a scene of fixed disks runs") {
  // one disk, nothing to touch: y_n = y_0 - g t^2 / 2 up to the half-step start of the
  // velocity, a drift of at most g t dt / 2
  const double dt = 1e-3, g = 9.81;
  RunSpec one = load_scene_text(R"(gravity: [0, -9.81]
dt: 1.0e-3
steps: 1000
materials: {m: {density: 1000, k_n: 1.0e4}}
particles:
  - disk: {material: m, x: 0, y: 0, radius: 0.01}
record: {every: 0.1, quantities: [particle.0.y]}
)", "one.yaml");
  World w(one.scene);
  w.run(1000);
  const double t = 1.0;
  CHECK(std::abs(w.particles().y[0] - (-g * t * t / 2)) <= g * t * dt / 2 + 1e-12);
  CHECK(w.contacts().size() == 0);
  // only fixed disks: nothing limits dt, so a fixed dt runs and an accuracy preset is refused
  const char* fixed_only = R"(dt: 1.0e-3
steps: 10
materials: {m: {density: 1000, k_n: 1.0e4}}
particles:
  - row: {material: m, start: [0, 0], count: 3, radius: 0.01, fixed: true}
)";
  RunSpec fixed = load_scene_text(fixed_only, "fixed.yaml");
  World wf(fixed.scene);
  wf.run(10);
  CHECK(wf.particles().x[1] == doctest::Approx(0.02));
  std::string text(fixed_only);
  text.replace(text.find("dt: 1.0e-3"), 10, "accuracy: balanced");
  try {
    (void)load_scene_text(text, "fixed_accuracy.yaml");
    FAIL("an accuracy preset on a scene without free particles must be refused");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("nothing in the scene limits the time step") != std::string::npos);
  }
}
