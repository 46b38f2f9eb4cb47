// Fast variants of the paper's studies, run from their experiment files, against analytic
// expectations.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <string>

#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/yaml_reader.hpp"
#include "temp_files.hpp"

using namespace dssi::runner;
namespace fs = std::filesystem;

namespace {

// Runs an experiment file and returns its results by name.
std::map<std::string, double> run_study(const std::string& relative) {
  const RunSpec spec = load_scene_file(std::string(DSSI_SOURCE_DIR) + "/" + relative);
  RunOptions opt;
  opt.out = dssi::test::fresh_dir("study_" + spec.name);
  opt.progress_seconds = 1e9;
  std::map<std::string, double> values;
  const RunOutcome o = run_scene(spec, opt);
  REQUIRE(o.ok);
  for (const auto& r : o.results) values[r.name] = r.value;
  fs::remove_all(opt.out);
  return values;
}

}  // namespace

TEST_CASE("study 4 (fast): a foundation disk on one contact spring vibrates at sqrt(k/m)/(2 pi)") {
  const auto r = run_study("experiments/natural_frequency/single_disk.yaml");
  const double f = std::sqrt(1e4 / 1.0) / (2 * std::numbers::pi);  // 15.9155 Hz
  // FFT over 2 s sampled at 1 kHz, 8x zero padding: half a padded bin is 0.031 Hz
  CHECK(std::abs(r.at("natural_frequency_fft") - f) <= 0.5 / (16384 * 1e-3));
  // damping ratio set to 0.01 through C_n = 2 zeta sqrt(k m); log decrement of 30 peaks
  CHECK(r.at("damping_ratio") == doctest::Approx(0.01).epsilon(0.05));
}

TEST_CASE("study 2 (fast): a hexagonal patch's E and nu converge as 1/N to the lattice formulas") {
  // The free sides and loaded ends leave a surface layer of fixed thickness, so the measured
  // constants err by O(1/N) for N disks a side: doubling N must halve the error, and the
  // Richardson extrapolation 2 X(24) - X(12) removes it.
  const auto coarse = run_study("experiments/elastic/hexagonal_fast_12.yaml");
  const auto fine = run_study("experiments/elastic/hexagonal_fast.yaml");
  const double kn = 1e6, kt = 2.5e5;
  const double nu = (kn - kt) / (3 * kn + kt), e = 2 * std::sqrt(3.0) * kn * (kn + kt) / (3 * kn + kt);
  for (const char* key : {"poisson_ratio_affine", "young_modulus_affine"}) {
    CAPTURE(key);
    const double exact = std::string(key).find("poisson") != std::string::npos ? nu : e;
    const double err12 = coarse.at(key) / exact - 1, err24 = fine.at(key) / exact - 1;
    CAPTURE(err12);
    CAPTURE(err24);
    CHECK(std::abs(err24) < 0.6 * std::abs(err12));  // 1/N predicts 0.5
    // what is left after extrapolation is the O(1/N^2) term: below half the O(1/N) error at 24
    CHECK(std::abs((2 * fine.at(key) - coarse.at(key)) / exact - 1) < 0.5 * std::abs(err24) + 0.01);
  }
}

TEST_CASE("study 2 (fast): a negative increment (unloading) reads a bonded lattice's E and nu as loading does") {
  // A linear spring network answers a pull as it answers a push: the two differ only by the
  // strain's own nonlinearity, O(strain) each way with opposite signs, so by at most 4 |strain|
  // (as the periodic lattice's 2 |strain|, twice). The sign convention: force < 0 takes load off.
  // The affine fit is linear in the displacements; the extents are not (the widest row of a
  // squeezed patch is not the widest of a pulled one), so they are not compared.
  const auto push = run_study("experiments/elastic/hexagonal_fast.yaml");
  std::ifstream in(std::string(DSSI_SOURCE_DIR) + "/experiments/elastic/hexagonal_fast.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("to: -200}"), 9, "to: 200}");
  text.replace(text.find("force: 200,"), 11, "force: -200,");
  const auto dir = dssi::test::fresh_dir("unloading");
  std::ofstream(dir / "pull.yaml") << text;
  const RunSpec spec = load_scene_file((dir / "pull.yaml").string());
  RunOptions opt;
  opt.out = dir / "out";
  opt.progress_seconds = 1e9;
  const RunOutcome o = run_scene(spec, opt);
  REQUIRE(o.ok);
  std::map<std::string, double> pull;
  for (const auto& r : o.results) pull[r.name] = r.value;
  const double strain = 200 / (0.24 * push.at("young_modulus_affine"));
  for (const char* key : {"young_modulus_affine", "poisson_ratio_affine"}) {
    CAPTURE(key);
    CHECK(pull.at(key) == doctest::Approx(push.at(key)).epsilon(4 * strain));
  }
  // no increment at all measures nothing
  text.replace(text.find("force: -200,"), 12, "force: 0,");
  std::ofstream(dir / "none.yaml") << text;
  std::string msg;
  try {
    load_scene_file((dir / "none.yaml").string());
  } catch (const InputError& e) {
    msg = e.what();
  }
  CHECK(msg.find("analysis.elastic.force: must not be zero") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("study 2 (fast): a hexagonal lattice in a periodic cell has the lattice's E and nu") {
  // No surface layer: the constants are the formulas' at any size, up to the strain's own
  // nonlinearity, O(strain) = 7.5e-4 at the 1 kPa increment: bounded by 2 |strain|.
  const auto r = run_study("experiments/elastic/hexagonal_periodic.yaml");
  const double kn = 1e6, kt = 2.5e5;
  const double nu = (kn - kt) / (3 * kn + kt), e = 2 * std::sqrt(3.0) * kn * (kn + kt) / (3 * kn + kt);
  const double tol = 2 * std::abs(r.at("cell_strain_y"));
  CHECK(std::abs(r.at("cell_strain_y")) == doctest::Approx(1000 / e).epsilon(0.01));
  CHECK(r.at("poisson_ratio") == doctest::Approx(nu).epsilon(tol));
  CHECK(r.at("young_modulus") == doctest::Approx(e).epsilon(tol));
  CHECK(r.at("cell_stress_change_y") == doctest::Approx(1000).epsilon(1e-6));  // the servo held it
}

TEST_CASE("the periodic-cell example squeezes its grains to 20 kPa and stops once they rest") {
  const RunSpec spec = load_scene_file(std::string(DSSI_SOURCE_DIR) + "/experiments/examples/periodic_cell.yaml");
  RunOptions opt;
  opt.out = dssi::test::fresh_dir("example_periodic");
  opt.progress_seconds = 1e9;
  const RunOutcome o = run_scene(spec, opt);
  REQUIRE(o.ok);
  CHECK(o.steps < spec.steps);  // stopped by the rest criterion
  // the last recorded row: the servo holds both axes at its target, to well under its steps
  const std::string series = dssi::test::read_file(opt.out / "series.csv");
  const std::string last = series.substr(series.rfind('\n', series.size() - 2) + 1);
  double t, ke, rattlers, contacts, lx, ly, sxx, syy;
  REQUIRE(std::sscanf(last.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &t, &ke, &rattlers, &contacts, &lx, &ly, &sxx, &syy) == 8);
  CHECK(sxx == doctest::Approx(2e4).epsilon(1e-3));
  CHECK(syy == doctest::Approx(2e4).epsilon(1e-3));
  CHECK(ke - rattlers < 1e-6);
  CHECK(lx < 0.2);  // squeezed
  fs::remove_all(opt.out);
}
