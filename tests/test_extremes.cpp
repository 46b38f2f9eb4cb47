// Stability at the extremes (issue 5): dt across the critical step, foundation/soil stiffness
// ratios from 0.001 to 10,000, damping from none to overdamped, and the blow-up checks that stop
// a run as failed with a message instead of letting it finish wrong.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "engine/world.hpp"
#include "runner/blow_up_watch.hpp"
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

TEST_CASE("an overlap past the pass-through depth stops the run naming the pair") {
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
  CHECK(o.error.find("radii 0.05 m fixed and 0.05 m free") != std::string::npos);
  // it stops when the overlap first passes the free disk's radius, 0.05 m (against a fixed disk
  // only the free one can pass): falling from rest, y = g t^2 / 2 at most, so not before
  // t = sqrt(2 * 0.05 / g) = 101 ms
  CHECK(static_cast<double>(o.steps) * 1e-3 >= 0.101);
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

TEST_CASE("a load that flings the foundation off the soil: ballistic flight - landing time - rest - no false blow-up") {
  // A 1 kg foundation disk resting on a fixed soil disk (k = 1e5 N/m, zeta 0.5) is pushed up by
  // a half sine of 10 m g at 5 Hz. Once the pulse ends, nothing but gravity acts until it lands:
  // leapfrog puts every position on the exact parabola through its start with the mean of the
  // two half-step velocities (constant force), so the highest sample lies within g dt^2 / 8 of
  // the parabola's apex and the first touching step within one dt after the analytic landing.
  const double m = 1.0, k = 1e5, g = 9.81, r = 0.05, f = 5.0, pulse_end = 1 / (2 * f);
  const std::string yaml = fmt::format(R"(gravity: [0, -9.81]
dt: 1.0e-4
steps: 1
materials:
  soil: {{density: 1000, k_n: {k}, c_n: {c}}}
particles:
  - disk: {{material: soil, group: base, x: 0, y: 0, radius: {r}, fixed: true}}
  - disk: {{material: soil, group: foundation, x: 0, y: {y0}, radius: {r}, mass: {m}}}
loads:
  - {{group: foundation, fy: {{sine: {{amplitude: {a}, frequency: {f}, end: {end}}}}}}}
)", fmt::arg("k", k), fmt::arg("c", test::damping_for(0.5, k, m)), fmt::arg("r", r), fmt::arg("m", m),
                                       fmt::arg("y0", 2 * r - m * g / k), fmt::arg("a", 10 * m * g),
                                       fmt::arg("f", f), fmt::arg("end", pulse_end));
  RunSpec spec = load_scene_text(yaml, "fling.yaml");
  spec.scene.dt = 0.1 * World(spec.scene).critical_step().dt;
  const double dt = spec.scene.dt;
  World w(spec.scene);
  BlowUpWatch watch(BlowUpLimits{});
  const Particles& p = w.particles();
  // at rest under its own weight before the pulse, up to the rounding of its position (a few
  // ulp of y, each worth k ulp of force)
  w.step();
  CHECK(std::abs(p.vy[1]) <= k * 4 * (std::nextafter(2 * r, 1.0) - 2 * r) * dt / m);

  while (w.time() < pulse_end + 2 * dt) w.step();
  const double y_start = p.y[1], t_start = w.time();
  const double u = p.vy[1] - g * dt / 2;  // velocity at t_start on the parabola
  REQUIRE(y_start > 2 * r);                // airborne when the pulse ends
  REQUIRE(u > 0);
  const double apex = y_start + u * u / (2 * g);
  const double t_land = t_start + (u + std::sqrt(u * u + 2 * g * (y_start - 2 * r))) / g;
  double highest = y_start, t_touch = -1;
  std::uint64_t checks = 0;
  while (w.time() < 4.0) {
    w.step();
    highest = std::max(highest, p.y[1]);
    if (t_touch < 0 && p.y[1] < 2 * r) t_touch = w.time();
    if (w.step_count() % 10 == 0) {
      const auto verdict = watch.check(w);
      CHECK_MESSAGE(!verdict, verdict.value_or(""));
      ++checks;
    }
  }
  CAPTURE(apex);
  // the watch was consulted every 10 steps from the pulse's end to the end of the run
  CHECK(checks + 1 >= static_cast<std::uint64_t>((4.0 - t_start) / (10 * dt)));
  CHECK(highest <= apex + 1e-12);
  CHECK(highest >= apex - g * dt * dt / 8 - 1e-12);
  CHECK(t_touch >= t_land - 1e-9);
  CHECK(t_touch <= t_land + dt + 1e-9);
  // landed, bounced and came to rest at the static overlap m g / k: the contact mode (zeta 0.5,
  // 316 1/s) has decayed by e^-400 since the landing, so what is left is rounding
  CHECK(std::abs(p.vy[1]) < 1e-9);
  CHECK((2 * r - p.y[1]) == doctest::Approx(m * g / k).epsilon(1e-6));
}

TEST_CASE("size ratio 10: a disk ten times the grains' size comes to rest on two of them at the analytic height") {
  // A free disk of R = 0.05 m on a row of fixed disks of r = 0.005 m (spacing 2 r), centred over
  // a gap, frictionless, zeta 0.5: it rests on the two grains at horizontal offset a = r, each
  // pushing k delta along its normal, so 2 k delta h / D = m g with D = R + r - delta and
  // h = sqrt(D^2 - a^2). The search cell is sized by the big disk and holds ten grains a side.
  const double R = 0.05, r = 0.005, k = 1e6, g = 9.81;
  std::string row;
  for (int i = -10; i <= 10; ++i)
    row += fmt::format("  - disk: {{material: m, group: bed, x: {}, y: 0, radius: {}, fixed: true}}\n", 2 * r * i, r);
  const double m = 2500 * std::numbers::pi * R * R;
  RunSpec spec = load_scene_text(fmt::format(R"(gravity: [0, -9.81]
accuracy: 0.2
steps: 1
search: {{skin: 0.001}}
materials:
  m: {{density: 2500, k_n: {k}, c_n: {c}}}
particles:
{row}  - disk: {{material: m, group: big, x: {x}, y: {y}, radius: {R}}}
)", fmt::arg("k", k), fmt::arg("c", test::damping_for(0.5, k, m)), fmt::arg("row", row),
                                                 fmt::arg("x", r), fmt::arg("y", std::sqrt((R + r) * (R + r) - r * r)),
                                                 fmt::arg("R", R)), "ratio10.yaml");
  // the analytic rest: solve 2 k delta h(delta) / D(delta) = m g by Newton
  double delta = m * g / (2 * k);
  for (int it = 0; it < 50; ++it) {
    const double D = R + r - delta, h = std::sqrt(D * D - r * r);
    const double res = 2 * k * delta * h / D - m * g;
    const double eps = 1e-12;
    const double D2 = D - eps, h2 = std::sqrt(D2 * D2 - r * r);
    const double slope = (2 * k * (delta + eps) * h2 / D2 - m * g - res) / eps;
    delta -= res / slope;
  }
  const double D = R + r - delta, y_rest = std::sqrt(D * D - r * r);
  World w(spec.scene);
  // the vertical mode (two springs and dashpots in parallel: omega = sqrt(2 k / m) = 319 1/s,
  // zeta 0.71) decays as e^-225 in 1 s; the horizontal one is barely damped but never excited:
  // the disk starts exactly over the gap, so symmetry keeps it there
  w.run(static_cast<std::uint64_t>(1.0 / w.dt()));
  const Particles& p = w.particles();
  const std::size_t big = w.index_of(p.size() - 1);  // the scene's last disk, wherever the engine keeps it
  CHECK(p.x[big] == doctest::Approx(r).epsilon(1e-9));
  // what remains is rounding: an ulp of y (7e-18 m) is 1e-13 of delta; 1e-9 of delta leaves room
  // for its accumulation over the run and nothing else
  CHECK(std::abs(p.y[big] - y_rest) <= 1e-9 * delta);
  CHECK(std::abs(p.vy[big]) < 1e-9);
}

TEST_CASE("a million disks: 500000 head-on elastic impacts each return the energy the leapfrog map allows") {
  // Pairs of equal disks, 1000 rows of 500 pairs, each pair closing at 2 v0 along x with no
  // gravity, damping or friction: every pair is the two-body impact of test_normal_impact, so
  // each disk must leave with its velocity reversed up to the map's restitution error
  // 0.126 (omega h)^2, no y velocity at all (every normal is exactly along x), and the rows'
  // momentum (zero) kept to rounding. At this count every index, offset and cell count is
  // exercised at the sizes the benchmark runs.
  const int rows = 1000, pairs_per_row = 500;
  const double r = 0.01, k = 1e6, v0 = 0.1;
  test::MaterialSpec ms;
  ms.k_n = k;
  Scene s = test::empty_scene(1.0, {test::material(ms)});
  const double m = test::disk_mass(r, ms.density), omega = std::sqrt(k / (m / 2));
  s.dt = 0.1 * 2 / omega;  // a tenth of the pair's critical step: 16 steps a contact
  s.skin = 0.002;          // one list for the whole run
  const double gap = 3 * 2 * v0 * s.dt;  // closed in three steps
  s.particles.reserve(2 * static_cast<std::size_t>(rows * pairs_per_row));
  for (int row = 0; row < rows; ++row)
    for (int c = 0; c < pairs_per_row; ++c) {
      const double xc = 0.05 * c, y = 0.03 * row;
      auto a = test::disk(s, xc - r - gap / 2, y, r);
      auto b = test::disk(s, xc + r + gap / 2, y, r);
      a.vx = v0;
      b.vx = -v0;
      s.particles.add(a);
      s.particles.add(b);
    }
  World w(s);
  const auto contact_steps = static_cast<std::uint64_t>(std::ceil(std::numbers::pi / omega / s.dt));
  w.run(3 + contact_steps / 2);
  // mid-contact: every pair touches, and no two disks of different pairs do
  {
    const Particles& p = w.particles();
    const ContactList& l = w.contacts();
    std::size_t touching = 0, within_pairs = 0;
    for (std::uint32_t i = 0; i + 1 < l.offset.size(); ++i)
      for (std::uint32_t c = l.offset[i]; c < l.offset[i + 1]; ++c) {
        const std::uint32_t j = l.partner[c];
        if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < p.radius[i] + p.radius[j]) {
          ++touching;
          within_pairs += (i % 2 == 0 && j == i + 1);
        }
      }
    CHECK(touching == static_cast<std::size_t>(rows * pairs_per_row));
    CHECK(within_pairs == touching);
  }
  w.run(contact_steps + 3);
  const Particles& p = w.particles();
  const double wh = omega * s.dt, bound = 0.126 * wh * wh * v0;
  double worst = 0, momentum = 0;
  bool no_vy = true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double expected = (i % 2 == 0) ? -v0 : v0;
    worst = std::max(worst, std::abs(p.vx[i] - expected));
    momentum += p.vx[i];
    no_vy = no_vy && p.vy[i] == 0.0;
  }
  CAPTURE(worst);
  CAPTURE(bound);
  CHECK(worst > 0);  // the map's error is there, and within its bound
  CHECK(worst <= bound);
  CHECK(no_vy);
  // each pair's two velocities are opposite to rounding: the sum is a few ulp of v0 per pair
  CHECK(std::abs(momentum) <= 1e-15 * v0 * static_cast<double>(p.size()));
  CHECK(w.contacts().builds == 1);
}

TEST_CASE("a Table 3 grain landing on a boundary disk: the watch stays quiet and records the damped-impact peak") {
  // The failure that stopped the Table 3 bed: a 3.6 mm grain (12,105 kg/m^3, 0.493 kg) lands at
  // 2.8 m/s (a fall of 0.4 m) head-on on a fixed 1.25 mm boundary disk, k_n = 9e5 N/m, c_n = 400
  // N s/m (the bed's settling dashpot: zeta = 0.30). A damped linear impact from zero overlap
  // peaks at (v0 / w) exp(-zeta / sqrt(1 - zeta^2) atan(sqrt(1 - zeta^2) / zeta)) = 1.39 mm:
  // 1.11 of the boundary disk's radius (the old limit was 0.5 of it) but 0.39 of the grain's,
  // the depth at which the grain passes between two boundary disks. No gravity, so the
  // peak is the impact's alone.
  test::MaterialSpec m;
  m.density = 12105;
  m.k_n = 9e5;
  m.c_n = 400;
  Scene s = test::empty_scene(1e-6, {test::material(m)});
  const double rb = 0.00125, rg = 0.0036, v0 = 2.8;
  s.particles.add(test::disk(s, 0, 0, rb, 0, true));
  auto g = test::disk(s, 0, rb + rg, rg);
  g.vy = -v0;
  s.particles.add(g);
  RunSpec spec = spec_of(s, 3000, 1);
  Quantity q;
  q.kind = Quantity::Kind::max_overlap;
  q.column = "max_overlap";
  spec.quantities.push_back(q);
  RunOptions opt;
  opt.out = fresh_dir("table3_grain_landing");
  opt.progress_seconds = 1e9;
  const RunOutcome o = run_scene(spec, opt);
  REQUIRE(o.ok);
  const double mass = g.mass, w = std::sqrt(m.k_n / mass), zeta = m.c_n / (2 * std::sqrt(m.k_n * mass));
  const double root = std::sqrt(1 - zeta * zeta);
  const double peak = v0 / w * std::exp(-zeta / root * std::atan(root / zeta));
  double recorded = 0;
  {
    std::ifstream in(opt.out / "series.csv");
    std::string line;
    std::getline(in, line);  // header: time,kinetic_energy,max_overlap,thickness_m
    while (std::getline(in, line)) {
      std::stringstream row(line);
      std::string cell;
      for (int k = 0; k < 3; ++k) std::getline(row, cell, ',');
      recorded = std::max(recorded, std::stod(cell));
    }
  }
  // the old criterion (0.5 of the smaller radius) would have stopped this run
  CHECK(recorded * rg / rb > 0.5);
  // the leapfrog's start (velocity at t = 0, force from the first step) moves the impact by at
  // most w dt = 1.4e-3 of its amplitude; a peak sampled every step is within (w dt)^2 / 8
  CHECK(recorded * rg == doctest::Approx(peak).epsilon(3e-3));
  std::filesystem::remove_all(opt.out);
}
