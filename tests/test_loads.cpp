// Load shapes and how a group load is shared; bond breakage under load.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "scene_builder.hpp"

using namespace dssi;

TEST_CASE("time functions: constant - ramp then hold - sine from its start - and their sum") {
  TimeTerm ramp{TimeTerm::Kind::ramp};
  ramp.t0 = 1.0;
  ramp.t1 = 3.0;
  ramp.value = -10.0;
  TimeTerm sine{TimeTerm::Kind::sine};
  sine.amplitude = 2.0;
  sine.frequency = 0.25;
  sine.t0 = 2.0;
  sine.end = 6.0;
  TimeFunction f{{TimeTerm{TimeTerm::Kind::constant, 1.5}, ramp, sine}};
  CHECK(f(0.0) == 1.5);                  // before the ramp and the sine
  CHECK(f(1.0) == 1.5);
  CHECK(f(2.0) == doctest::Approx(1.5 - 5.0));              // half-way up the ramp, sine at 0
  CHECK(f(3.0) == doctest::Approx(1.5 - 10.0 + 2.0));       // ramp held; sine at its peak
  CHECK(f(5.0) == doctest::Approx(1.5 - 10.0 + 2.0 * std::sin(std::numbers::pi * 1.5)));
  CHECK(f(7.0) == doctest::Approx(1.5 - 10.0));             // sine switched off after `end`
}

TEST_CASE("a group load is the group's total - shared equally - per_particle gives each the full value") {
  test::MaterialSpec spec;
  Scene s = test::empty_scene(1e-4, {test::material(spec)});
  s.groups = {"shared", "each"};
  for (int k = 0; k < 4; ++k) {
    auto d = test::disk(s, 0.1 * k, 0, 0.01);
    d.group = k < 2 ? 0 : 1;  // two particles per group, far apart
    s.particles.add(d);
  }
  GroupLoad shared, each;
  shared.group = 0;
  shared.fy = TimeFunction::constant(-8.0);
  each.group = 1;
  each.fy = TimeFunction::constant(-8.0);
  each.per_particle = true;
  s.loads = {shared, each};
  World w(std::move(s));
  w.step();
  const auto& p = w.particles();
  CHECK(p.fy[0] == -4.0);
  CHECK(p.fy[1] == -4.0);
  CHECK(p.fy[2] == -8.0);
  CHECK(p.fy[3] == -8.0);
}

TEST_CASE("a bond breaks when its tensile strength is exceeded and the pair becomes a contact") {
  // Two bonded disks pulled apart by opposite forces ramped from 0 to 20 N over 0.2 s: a bond
  // of 10 N strength holds below 10 N (the ramp is slow: quasi-static) and breaks there. From
  // t = 0.25 s the load reverses to 20 N of compression: the disks come back together and must
  // carry it as an ordinary compression-only contact, at the elastic overlap F / k_n.
  test::MaterialSpec glue;
  glue.k_n = 1e6;
  glue.c_n = test::damping_for(0.5, 1e6, test::disk_mass(0.01, 2500) / 2);  // e about 0.3
  glue.bonded = true;
  Material m = test::material(glue);
  m.keys.set("bond_tensile_strength", 10.0);
  Scene s = test::empty_scene(1e-5, {m});
  s.groups = {"left", "right"};
  auto a = test::disk(s, 0, 0, 0.01), b = test::disk(s, 0.02, 0, 0.01);
  b.group = 1;
  s.particles.add(a);
  s.particles.add(b);
  auto load = [](std::uint16_t g, double sign) {
    GroupLoad l;
    l.group = g;
    l.fx.terms = {TimeTerm{TimeTerm::Kind::ramp, sign * 20.0, 0.0, 0.2},
                  TimeTerm{TimeTerm::Kind::ramp, -sign * 40.0, 0.25, 0.3}};
    return l;
  };
  s.loads = {load(0, -1), load(1, +1)};
  World w(std::move(s));
  REQUIRE(w.bonds().size() == 1);
  double load_at_break = -1;
  bool touched_again = false;
  while (w.time() < 2.0) {
    w.step();
    if (load_at_break < 0 && w.bonds().empty()) load_at_break = 20.0 * w.time() / 0.2;
    touched_again |= load_at_break > 0 && w.particles().fx[0] != 0.0 && w.time() > 0.3 &&
                     w.contacts().size() == 1;
  }
  REQUIRE(load_at_break > 0);
  // the bond force lags the load by the dashpot: C (dL/dt) / k_n = 625 * 100 / 1e6 = 0.06 N
  CHECK(load_at_break == doctest::Approx(10.0).epsilon(0.01));
  CHECK(touched_again);
  CHECK(w.bonds().empty());
  // at rest under 20 N of compression: the rebounds (e = 0.3) have died out long before t = 2 s
  const double gap = w.particles().x[1] - w.particles().x[0] - 0.02;
  CHECK(gap == doctest::Approx(-20.0 / 1e6).epsilon(1e-3));
}
