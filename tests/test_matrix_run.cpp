// Matrices run end to end through the dssi command: physics of the bundled fast matrices against
// analytic solutions, failed jobs, resume after kill -9 and Ctrl-C, shards merged by collect.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>

#include "tests/matrix_helpers.hpp"

using namespace dssi::test;
namespace fs = std::filesystem;

namespace {

double num(const CsvRow& r, const std::string& k) { return std::stod(r.at(k)); }

// Starts `dssi matrix run M -o OUT --jobs 1` as a child; returns its pid.
pid_t start_runner(const std::string& matrix, const fs::path& out) {
  std::fflush(nullptr);  // or the child flushes a copy of the parent's buffered output
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string log = (out.string() + ".log");
    freopen(log.c_str(), "w", stderr);
    freopen(log.c_str(), "a", stdout);
    const std::string exe = dssi_exe(), o = out.string();
    execl(exe.c_str(), exe.c_str(), "matrix", "run", matrix.c_str(), "-o", o.c_str(), "--jobs", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Interrupts a runner with `sig` once at least one job has finished and before all have.
bool interrupt_midway(pid_t pid, const fs::path& out, int sig, std::size_t jobs) {
  for (int i = 0; i < 20000; ++i) {
    const std::size_t n = finished_jobs(out);
    if (n >= 1) {
      kill(pid, sig);
      int status = 0;
      waitpid(pid, &status, 0);
      return n < jobs;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace

TEST_CASE("frequency sweep (fast): steady amplitudes of the linear oscillator it forces") {
  const auto d = fresh_dir("mx_sweep");
  REQUIRE(run_dssi("matrix run " + source_path("experiments/frequency_sweep/fast.yaml") + " -o " + (d / "out").string(), d / "log") == 0);
  const auto rows = read_csv(d / "out" / "results.csv");
  REQUIRE(rows.size() == 5);
  for (const auto& r : rows) {
    CAPTURE(r.at("ratio"));
    CHECK(r.at("status") == "ok");
    // the only error larger than 1e-4 is the start transient left in the window:
    // exp(-zeta w_n t0) = exp(-0.1 * 100 * 0.6) = 0.25 % of an amplitude comparable to the steady one
    CHECK(num(r, "steady_amplitude") == doctest::Approx(num(r, "steady_amplitude_analytic")).epsilon(0.01));
    // the window holds 8 forcing periods, zero-padded 8x: half a bin is 1/128 of f
    CHECK(std::abs(num(r, "steady_frequency") / num(r, "frequency") - 1) <= 1.0 / 128);
  }
  // the prerequisite measured the damped natural frequency w_n sqrt(1 - zeta^2), from 2,001
  // samples at 5e-4 s zero-padded to 8 x 2048: within half a bin plus the zeta^2 f pull of the
  // negative-frequency image on a decaying signal's peak (as in the stiffness test below)
  const double zeta = 0.1, fd = std::sqrt(1e4) * std::sqrt(1 - zeta * zeta) / (2 * std::numbers::pi);
  CHECK(std::abs(num(rows[2], "frequency") - fd) <= 0.5 / (8 * 2048 * 5e-4) + zeta * zeta * fd);
}

TEST_CASE("stiffness ratio (fast): frequency and settlement of the 3-disk chain") {
  const auto d = fresh_dir("mx_stiff");
  REQUIRE(run_dssi("matrix run " + source_path("experiments/stiffness_ratio/fast.yaml") + " -o " + (d / "out").string(), d / "log") == 0);
  const auto rows = read_csv(d / "out" / "results.csv");
  REQUIRE(rows.size() == 7);
  const double k = 1e4, c = 20, m = 1, g = 9.81;
  for (const auto& r : rows) {
    const double ratio = num(r, "ratio");
    CAPTURE(ratio);
    // chain: base -k1- soil -k2- foundation 1 -k3- foundation 2; dashpots beside each spring
    const double k1 = k, k2 = k, k3 = ratio * k;
    Eigen::Matrix3d K, C;
    K << k1 + k2, -k2, 0, -k2, k2 + k3, -k3, 0, -k3, k3;
    C << 2 * c, -c, 0, -c, 2 * c, -c, 0, -c, c;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);  // x' = A x, x = (u, v), M = m I
    A.topRightCorner(3, 3) = Eigen::Matrix3d::Identity();
    A.bottomLeftCorner(3, 3) = -K / m;
    A.bottomRightCorner(3, 3) = -C / m;
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    double wd = 1e300, decay = 0;
    for (int i = 0; i < 6; ++i)
      if (lambda[i].imag() > 0 && lambda[i].imag() < wd) wd = lambda[i].imag(), decay = -lambda[i].real();
    const double fd = wd / (2 * std::numbers::pi), zeta = decay / std::abs(std::complex<double>(decay, wd));
    // FFT of 8000 samples at 5e-4 s, zero-padded to 8 x 8192: half a bin, plus the O(zeta^2)
    // pull of the negative-frequency image on the peak of a decaying signal
    const double tol_f = 0.5 / (8 * 8192 * 5e-4) + zeta * zeta * fd;
    CHECK(std::abs(num(r, "natural_frequency_fft") - fd) <= tol_f);
    // static settlement of the foundation's mean: each spring carries the weight above it
    const double u_soil = -3 * m * g / k1, u_f1 = u_soil - 2 * m * g / k2, u_f2 = u_f1 - m * g / k3;
    const double settle = 0.5 * (u_f1 + u_f2);
    // what is left of the oscillation averages out over the window [2, 4] s: at most
    // A e^{-a t0} 2 / (w (t1 - t0)) with A <= |settlement|
    const double tol_u = std::abs(settle) * std::exp(-decay * 2.0) * 2 / (wd * 2.0);
    CHECK(std::abs(num(r, "settlement") - settle) <= tol_u);
  }
  // a stiffer foundation: higher frequency, less settlement
  CHECK(num(rows.back(), "natural_frequency_fft") > num(rows.front(), "natural_frequency_fft"));
  CHECK(num(rows.back(), "settlement") > num(rows.front(), "settlement"));
}

TEST_CASE("foundation column (fast): the rod with a tip mass rings at its lowest eigenfrequency for every mass") {
  const auto d = fresh_dir("mx_column");
  const std::string matrix = source_path("experiments/rigid_foundation/parameters/column_fast.yaml");
  REQUIRE(run_dssi("matrix run " + matrix + " -o " + (d / "out").string(), d / "log") == 0);
  const auto rows = read_csv(d / "out" / "results.csv");
  REQUIRE(rows.size() == 5);
  const int n = 12;
  const double k = 1e4, m = 1;
  double last = 1e300;
  for (const auto& r : rows) {
    const double tip = num(r, "foundation_mass");
    CAPTURE(tip);
    CHECK(r.at("status") == "ok");
    // the chain base -k- m -k- ... -k- m -k- tip: 13 springs, 12 soil masses and the tip's
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 1, n + 1);
    for (int i = 0; i <= n; ++i) {
      K(i, i) += k;  // the spring below disk i
      if (i < n) {
        K(i, i) += k;
        K(i, i + 1) -= k;
        K(i + 1, i) -= k;
      }
    }
    K(n, n) = k;
    Eigen::VectorXd inv_mass = Eigen::VectorXd::Constant(n + 1, 1 / m);
    inv_mass(n) = 1 / tip;
    const Eigen::MatrixXd A = inv_mass.asDiagonal() * K;
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    double w2 = 1e300;
    for (int i = 0; i <= n; ++i) w2 = std::min(w2, lambda[i].real());
    const double f1 = std::sqrt(w2) / (2 * std::numbers::pi);
    // undamped: within half a bin of 20,001 samples at 5e-4 s zero-padded to 8 x 32768
    CHECK(std::abs(num(r, "natural_frequency_fft") - f1) <= 0.5 / (8 * 32768 * 5e-4));
    // a heavier foundation rings lower, as the closed form of mass.yaml has it
    CHECK(num(r, "natural_frequency_fft") < last);
    last = num(r, "natural_frequency_fft");
  }
}

namespace {

// Runs a two-job matrix on `scene` (`rest`: its set and axes) whose second job fails; returns
// the table after checking that the runner exits 1 and that the first job still ran.
std::vector<CsvRow> run_matrix_with_failure(const std::string& name, const std::string& scene,
                                            const std::string& rest) {
  const auto d = fresh_dir("mx_" + name);
  write_file(d, "m.yaml", "name: " + name + "\nscene: " + source_path(scene) + "\n" + rest);
  CHECK(run_dssi("matrix run " + (d / "m.yaml").string() + " -o " + (d / "out").string(), d / "log") == 1);
  auto rows = read_csv(d / "out" / "results.csv");
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].at("status") == "ok");
  CHECK(rows[1].at("status") == "failed");
  CHECK(read_file(d / "out" / "tables.md").find("1 ok, 1 failed") != std::string::npos);
  return rows;
}

}  // namespace

TEST_CASE("a failed job is recorded with its error and the others still run") {
  const auto rows = run_matrix_with_failure("fail", "experiments/stiffness_ratio/column.yaml", R"(
set: {duration: 0.2, analysis.mean.from: 0.1, analysis.mean.to: 0.2, analysis.natural_frequency.to: 0.2}
axes:
  dt: {path: dt, values: [1.0e-4, 0.05]}
)");
  CHECK(rows[1].at("error").find("critical") != std::string::npos);
}

TEST_CASE("a job that blows up mid-run is marked failed in the table with the watch's message") {
  // the undamped lattice of the dt sweep at 1.2 of its critical step: it starts (the scene asks
  // for an unstable dt) and the blow-up watch stops it; at 0.5 it runs to the end
  const auto rows = run_matrix_with_failure("blowup", "experiments/accuracy/lattice.yaml", R"(
set: {duration: 0.05, analysis: null}
axes:
  fraction: {path: accuracy, values: [0.5, 1.2]}
)");
  CHECK(rows[1].at("error").find("blow-up at step") != std::string::npos);
  CHECK(rows[1].at("error").find("dt / critical = 1.200") != std::string::npos);
  // stopped early: a full run at 1.2 would take 0.5 / 1.2 of the steps of the run at 0.5
  CHECK(std::stod(rows[1].at("steps")) < std::stod(rows[0].at("steps")) * 0.5 / 1.2);
}

TEST_CASE("resume: after kill -9 or Ctrl-C - a rerun finishes with the tables of an uninterrupted run") {
  const std::string m = source_path("experiments/stiffness_ratio/fast.yaml");
  const auto d = fresh_dir("mx_resume");
  REQUIRE(run_dssi("matrix run " + m + " -o " + (d / "clean").string(), d / "clean.log") == 0);
  const auto clean = physics_columns(read_csv(d / "clean" / "results.csv"));
  for (int sig : {SIGKILL, SIGINT}) {
    CAPTURE(sig);
    const fs::path out = d / ("cut" + std::to_string(sig));
    const pid_t pid = start_runner(m, out);
    CHECK(interrupt_midway(pid, out, sig, 7));
    CHECK_FALSE(fs::exists(out / "results.csv"));
    // the killed runner's jobs die with it (no orphan goes on writing into the directory)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const std::size_t done = finished_jobs(out);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    CHECK(finished_jobs(out) == done);
    REQUIRE(run_dssi("matrix run " + m + " -o " + out.string(), out.string() + ".resume.log") == 0);
    CHECK(read_file(out.string() + ".resume.log").find(std::to_string(done) + " already finished") != std::string::npos);
    CHECK(physics_columns(read_csv(out / "results.csv")) == clean);
  }
}

TEST_CASE("shards: two runners with --shard 0/2 and 1/2 fill one directory - collect merges them") {
  const std::string m = source_path("experiments/frequency_sweep/fast.yaml");
  const auto d = fresh_dir("mx_shard");
  REQUIRE(run_dssi("matrix run " + m + " -o " + (d / "local").string(), d / "local.log") == 0);
  // shard 1 waits for the prerequisite that shard 0 runs
  const std::string base = "'" + dssi_exe() + "' matrix run " + m + " -o " + (d / "sharded").string() + " --jobs 1";
  const std::string both = "(" + base + " --shard 1/2 > " + (d / "s1.log").string() + " 2>&1 & " + base +
                           " --shard 0/2 > " + (d / "s0.log").string() + " 2>&1; wait)";
  REQUIRE(std::system(both.c_str()) == 0);
  REQUIRE(run_dssi("matrix collect " + (d / "sharded").string(), d / "collect.log") == 0);
  CHECK(physics_columns(read_csv(d / "sharded" / "results.csv")) == physics_columns(read_csv(d / "local" / "results.csv")));
  REQUIRE(run_dssi("matrix status " + (d / "sharded").string(), d / "status.log") == 0);
  CHECK(read_file(d / "status.log").find("jobs: 5 of 5 ok") != std::string::npos);
}
