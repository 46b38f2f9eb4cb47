// Scene features the studies rely on: the domain freeze, VTK frames, place_on, drop_groups.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/state_file.hpp"
#include "runner/text_number.hpp"
#include "runner/vtk_writer.hpp"
#include "runner/yaml_reader.hpp"
#include "scene_builder.hpp"
#include "temp_files.hpp"

using namespace dssi;
using namespace dssi::runner;
namespace fs = std::filesystem;

namespace {

RunSpec spec_from(const fs::path& dir, const std::string& yaml) {
  return load_scene_file(test::write_file(dir, "scene.yaml", yaml).string());
}

// The values of a VTK DataArray, by name.
std::vector<double> vtk_array(const std::string& vtp, const std::string& name) {
  const auto at = vtp.find("Name=\"" + name + "\"");
  REQUIRE(at != std::string::npos);
  const auto begin = vtp.find('>', at) + 1;
  std::istringstream values(vtp.substr(begin, vtp.find('<', begin) - begin));
  std::vector<double> out;
  for (double v; values >> v;) out.push_back(v);
  return out;
}

}  // namespace

TEST_CASE("a particle leaving the domain is frozen where it left and counted - the rest go on") {
  test::MaterialSpec spec;
  Scene s = test::empty_scene(1e-4, {test::material(spec)});
  s.has_domain = true;
  s.domain_lower[0] = -1;
  s.domain_lower[1] = -1;
  s.domain_upper[0] = 1;
  s.domain_upper[1] = 1;
  s.skin = 0.001;
  auto runaway = test::disk(s, 0.9, 0, 0.01), stay = test::disk(s, 0, 0, 0.01);
  runaway.vx = 2.0;  // leaves through x = 1 after 0.05 s
  stay.vx = 0.1;
  s.particles.add(runaway);
  s.particles.add(stay);
  World w(std::move(s));
  w.run(1000);  // 0.1 s
  const auto& p = w.particles();
  CHECK(w.escaped() == 1);
  CHECK(p.fixed[0] == 1);
  CHECK(p.vx[0] == 0.0);
  // frozen at the rebuild after it crossed: beyond the boundary by less than skin / 2 + one step
  CHECK(p.x[0] > 1.0);
  CHECK(p.x[0] <= 1.0 + 0.0005 + 2.0 * 1e-4);
  const double frozen_at = p.x[0];
  w.run(100);
  CHECK(w.particles().x[0] == frozen_at);
  // the other disk moved freely all along: x = 0.1 m/s * t
  CHECK(w.particles().x[1] == doctest::Approx(0.1 * w.time()).epsilon(1e-9));
}

TEST_CASE("VTK output: a .pvd per kind listing every frame - frames with every particle and contact") {
  const auto dir = test::fresh_dir("vtk");
  const RunSpec spec = spec_from(dir, R"(dt: 1.0e-5
steps: 1000
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 20}
  glue: {density: 2500, k_n: 1.0e6, bonded: true}
particles:
  - row: {material: sand, start: [0, 0], count: 5, radius: 0.01, fixed: true}
  - row: {material: glue, start: [0.01, 0.0173], count: 3, radius: 0.01}
record: {every: 2.5e-3, quantities: [contacts, kinetic_energy]}
vtk: {every: 2.5e-3, contacts: true}
)");
  RunOptions opt;
  opt.out = dir / "out";
  opt.progress_seconds = 1e9;
  REQUIRE(run_scene(spec, opt).ok);
  const std::string pvd = test::read_file(opt.out / "particles.pvd");
  // frames at t = 0 and every 250 steps: 0, 250, 500, 750, 1000
  // (plain string search: std::regex trips GCC 12's maybe-uninitialized under the sanitizers)
  int frames = 0;
  for (int k = 0; k < 6; ++k)
    frames += pvd.find(fmt::format("file=\"vtk/particles_{:06}.vtp\"", k)) != std::string::npos;
  CHECK(frames == 5);
  CHECK(pvd.find("<DataSet timestep=") != std::string::npos);
  const std::string last = test::read_file(opt.out / "vtk" / "particles_000004.vtp");
  CHECK(last.find("NumberOfPoints=\"8\"") != std::string::npos);
  for (const char* name : {"radius", "velocity", "displacement", "omega", "force", "material", "group", "fixed"})
    CHECK(last.find(std::string("Name=\"") + name + "\"") != std::string::npos);
  // coordination at t = 0: fixed disks at x = 0..0.08 touch 1, 2, 2, 1, 0 glued disks; the glued
  // ones touch two fixed disks each and hold 1, 2, 1 bonds
  const std::string first = test::read_file(opt.out / "vtk" / "particles_000000.vtp");
  CHECK(vtk_array(first, "coordination") == std::vector<double>{1, 2, 2, 1, 0, 3, 4, 3});
  // contact lines: the glued row's 2 bonds plus the touching contacts the recorder counted at the
  // same time; at t = 0 each glued disk overlaps the two fixed disks below it (6 contacts)
  std::vector<int> recorded;
  std::vector<double> kinetic;
  {
    std::istringstream rows(test::read_file(opt.out / "series.csv"));
    std::string row;
    std::getline(rows, row);  // header
    while (std::getline(rows, row)) {
      const auto cells = runner::split_cells(row);
      recorded.push_back(std::stoi(std::string(cells[1])));
      kinetic.push_back(std::stod(std::string(cells[2])));
    }
  }
  REQUIRE(recorded.size() == 5);
  // the per-particle kinetic energies add up to the recorded total (the fixed row's are 0)
  for (int k = 1; k < 5; ++k) {
    const std::string frame = test::read_file(opt.out / "vtk" / fmt::format("particles_{:06}.vtp", k));
    double sum = 0;
    for (const char* name : {"kinetic_energy_translational", "kinetic_energy_rotational"})
      for (double e : vtk_array(frame, name)) sum += e;
    CHECK(sum == doctest::Approx(kinetic[static_cast<std::size_t>(k)]).epsilon(1e-12));
    CHECK(kinetic[static_cast<std::size_t>(k)] > 0);
  }
  CHECK(recorded[0] == 6);
  for (int k = 0; k < 5; ++k) {
    const std::string contacts = test::read_file(opt.out / "vtk" / ("contacts_00000" + std::to_string(k) + ".vtp"));
    const auto at = contacts.find("NumberOfLines=\"");
    REQUIRE(at != std::string::npos);
    CHECK(std::stoi(contacts.substr(at + 15)) == 2 + recorded[static_cast<std::size_t>(k)]);
  }
  CHECK(fs::exists(opt.out / "contacts.pvd"));
  CHECK_FALSE(fs::exists(opt.out / "vtk" / "particles_000004.vtp.partial"));
  fs::remove_all(dir);
}

TEST_CASE("place_on rests a block on a group: touching - not overlapping") {
  const auto dir = test::fresh_dir("place");
  const RunSpec spec = spec_from(dir, R"(dt: 1.0e-5
steps: 1
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - lattice: {material: sand, group: bed, kind: hexagonal, origin: [0, 0], columns: 10, rows: 3, radius: 0.005,
              spacing: 0.0101, radius_jitter: 0.3, seed: 2}
  - lattice: {material: sand, group: block, kind: rectangular, origin: [0.02, 0.5], columns: 4, rows: 2,
              radius: 0.004, spacing: 0.008, place_on: {group: bed}}
)");
  const Particles& p = spec.scene.particles;
  double closest = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      if (p.group[i] == 1 && p.group[j] == 0)
        closest = std::min(closest, std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]) - p.radius[i] - p.radius[j]);
  CHECK(std::abs(closest) < 1e-12);  // one contact exactly touching, none overlapping
  fs::remove_all(dir);
}

TEST_CASE("drop_groups removes a group from a state and renumbers the contacts and bonds that stay") {
  LoadedState st;
  for (int k = 0; k < 4; ++k) {
    ParticleSpec ps;
    ps.x = 0.02 * k;
    ps.radius = 0.01;
    ps.mass = ps.inertia = 1;
    st.particles.push_back(ps);
    st.materials.push_back("m");
    st.groups.push_back(k == 1 ? "wall" : "soil");
  }
  st.contacts = {{0, 1, 0.5, 0}, {2, 3, 0.25, 0}};
  st.bonds = {{0, 2, 0, 0.1, 0}, {1, 3, 0, 0.2, 0}};
  const auto dir = test::fresh_dir("drop");
  // write the state file through the reader's format and load it with drop_groups
  test::write_file(dir, "state.csv", "# dssi state 1\n# time 0 thickness 1\nparticles\n"
                                      "material,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia\n"
                                      "m,soil,0,0,0,0,0,0,0,0.01,1,1\nm,wall,0,0.02,0,0,0,0,0,0.01,1,1\n"
                                      "m,soil,0,0.04,0,0,0,0,0,0.01,1,1\nm,soil,0,0.06,0,0,0,0,0,0.01,1,1\n"
                                      "contacts\ni,j,tangential,rolling\n0,1,0.5,0\n2,3,0.25,0\n"
                                      "bonds\ni,j,rest_gap,tangential,rolling\n0,2,0,0.1,0\n1,3,0,0.2,0\n");
  const RunSpec spec = spec_from(dir, R"(dt: 1.0e-5
steps: 1
materials:
  m: {density: 2500, k_n: 1.0e6}
particles:
  - state: {file: state.csv, drop_groups: [wall]}
)");
  CHECK(spec.scene.particles.size() == 3);
  REQUIRE(spec.scene.contact_history.size() == 1);  // 0-1 went with the wall
  CHECK(spec.scene.contact_history[0].i == 1);       // old 2 -> new 1
  CHECK(spec.scene.contact_history[0].j == 2);       // old 3 -> new 2
  CHECK(spec.scene.contact_history[0].tangential == 0.25);
  REQUIRE(spec.scene.saved_bonds.size() == 1);       // 1-3 went with the wall
  CHECK(spec.scene.saved_bonds[0].i == 0);
  CHECK(spec.scene.saved_bonds[0].j == 1);
  CHECK(spec.scene.saved_bonds[0].tangential == 0.1);
  fs::remove_all(dir);
}

TEST_CASE("disks from a CSV: any column order - a short row or a non-number is an error with file and line") {
  const auto dir = test::fresh_dir("csv");
  const std::string scene = R"(dt: 1.0e-5
steps: 10
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - disks: {material: sand, file: bed.csv}
)";
  // extra columns (names included) are ignored; diameter stands for radius; CRLF line ends
  test::write_file(dir, "bed.csv", "id,diameter,y,x\r\na,0.02,0.5,0.25\r\nb,0.04,0.6,1.5e-1\r\n");
  const RunSpec good = spec_from(dir, scene);
  REQUIRE(good.scene.particles.size() == 2);
  CHECK(good.scene.particles.x[1] == 0.15);
  CHECK(good.scene.particles.radius[1] == 0.02);
  auto error_with = [&](const std::string& csv) {
    test::write_file(dir, "bed.csv", csv);
    try {
      spec_from(dir, scene);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string csv = (dir / "bed.csv").string();
  CHECK(error_with("x,y,radius\n0,0,0.01\n0.1,0.2\n").find(csv + ":3: 2 fields, the header has 3") != std::string::npos);
  CHECK(error_with("x,y,radius\n0,0,0.01\n0.1,abc,0.01\n").find(csv + ":3: y: expected a number, got 'abc'") != std::string::npos);
  CHECK(error_with("x,y,radius\n0,0,0.01x\n").find(csv + ":2: radius: expected a number, got '0.01x'") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the shared number parser: whole text - finite - subnormals kept") {
  CHECK(parse_number(" 1.5e-3 ").value() == 1.5e-3);
  CHECK(parse_number("2.5e-320").value() == 2.5e-320);  // std::stod would throw: a state file may hold one
  CHECK_FALSE(parse_number("1.0x"));
  CHECK_FALSE(parse_number(""));
  CHECK_FALSE(parse_number("inf"));
  CHECK_FALSE(parse_number("nan"));
  CHECK(split_cells("a,,b").size() == 3);
}

TEST_CASE("VTK coordination counts flat-wall contacts beside disk contacts and bonds") {
  const auto dir = test::fresh_dir("vtk_walls");
  // disk 0 sits in the corner (floor and left wall), disk 1 on the floor touching disk 0,
  // disk 2 touches only disk 1, disk 3 is free, disk 4 presses through the floor's face
  const RunSpec spec = spec_from(dir, R"(dt: 1.0e-5
steps: 1
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - disk: {material: sand, x: 0.0099, y: 0.0099, radius: 0.01}
  - disk: {material: sand, x: 0.0297, y: 0.0099, radius: 0.01}
  - disk: {material: sand, x: 0.0297, y: 0.0298, radius: 0.01}
  - disk: {material: sand, x: 0.2, y: 0.2, radius: 0.01}
  - disk: {material: sand, x: 0.3, y: -0.005, radius: 0.01}
walls:
  - {name: floor, material: sand, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: sand, segment: {from: [0, 0], to: [0, 1]}}
)");
  World w(spec.scene);
  VtkWriter(dir / "out", false).write_frame(w);
  const std::string frame = test::read_file(dir / "out" / "vtk" / "particles_000000.vtp");
  CHECK(vtk_array(frame, "coordination") == std::vector<double>{3, 3, 1, 0, 1});
  fs::remove_all(dir);
}

TEST_CASE("kinetic_energy_rattlers counts the grains that touch nothing - a stop criterion may leave them out") {
  // two disks: one resting on a fixed one (z = 1), one spinning alone (z = 0), no gravity
  const auto dir = dssi::test::fresh_dir("rattlers");
  const std::string text = R"(dt: 2.0e-5
steps: 2000
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 50}
particles:
  - disk: {material: sand, x: 0, y: 0, radius: 0.01, fixed: true}
  - disk: {material: sand, x: 0, y: 0.01999999, radius: 0.01, vx: 0.001}
  - disk: {material: sand, x: 0.2, y: 0, radius: 0.01, omega: 20}
record: {every: 1.0e-3, quantities: [kinetic_energy, kinetic_energy_rattlers]}
stop: {kinetic_energy_below: 1.0e-3, without_rattlers: true}
)";
  RunOptions opt;
  opt.out = dir / "out";
  opt.progress_seconds = 1e9;
  const RunOutcome o = run_scene(load_scene_file(dssi::test::write_file(dir, "s.yaml", text).string()), opt);
  REQUIRE(o.ok);
  const double m = 2500 * std::numbers::pi * 1e-4, spin = 0.5 * (0.5 * m * 1e-4) * 400;  // I w^2 / 2
  const std::string series = dssi::test::read_file(opt.out / "series.csv");
  const auto row = series.substr(series.find('\n') + 1);  // the first record, t = 0
  double t, ke, rattlers;
  REQUIRE(std::sscanf(row.c_str(), "%lf,%lf,%lf", &t, &ke, &rattlers) == 3);
  CHECK(rattlers == doctest::Approx(spin).epsilon(1e-12));
  CHECK(ke == doctest::Approx(spin + 0.5 * m * 1e-6).epsilon(1e-12));
  // the spinning disk alone is above 1e-3 J (7.9e-3 J), but it is left out: stopped at the first
  // check, the first record step (1e-3 s / 2e-5 s = 50; the resting disk's 1e-8 m overlap stores
  // 5e-11 J); counted, it keeps the run going to its end
  CHECK(spin > 1e-3);
  CHECK(o.steps == 50);
  std::string counted = text;
  counted.replace(counted.find(", without_rattlers: true"), 24, "");
  opt.out = dir / "counted";
  CHECK(run_scene(load_scene_file(dssi::test::write_file(dir, "c.yaml", counted).string()), opt).steps == 2000);
  fs::remove_all(dir);
}

TEST_CASE("a run without a skin says in run.log that it searched every step - one with a skin does not") {
  const auto dir = test::fresh_dir("skin_hint");
  const std::string scene = R"(name: drop
dt: 1.0e-4
steps: 1000
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 30}
particles:
  - row: {material: sand, start: [0, 0], count: 20, radius: 0.005}
)";
  auto log_of = [&](const std::string& yaml, const std::string& name) {
    RunOptions opt;
    opt.out = dir / name;
    opt.progress_seconds = 1e9;
    REQUIRE(run_scene(spec_from(dir, yaml), opt).ok);
    std::ifstream in(opt.out / "run.log");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string hint = "search.skin is 0, so the contact list was rebuilt every step";
  CHECK(log_of(scene, "no_skin").find(hint) != std::string::npos);
  std::string with_skin = scene;
  with_skin.replace(with_skin.find("steps: 1000"), 11, "steps: 1000\nsearch: {skin: 0.001}");
  CHECK(log_of(with_skin, "skin").find(hint) == std::string::npos);
  // too short a run to matter: no hint
  std::string short_run = scene;
  short_run.replace(short_run.find("steps: 1000"), 11, "steps: 999");
  CHECK(log_of(short_run, "short").find(hint) == std::string::npos);
  fs::remove_all(dir);
}
