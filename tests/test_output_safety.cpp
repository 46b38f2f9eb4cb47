// Nothing lost, nothing mixed (issue 13): one writer per output directory, and a refused input
// that leaves an earlier result as it was. These run the dssi command itself.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

#include "runner/output_lock.hpp"
#include "tests/matrix_helpers.hpp"

namespace fs = std::filesystem;
using dssi::runner::OutputLock;
using namespace dssi::test;

namespace {

// Two disks, one dropped on the other: a run of a few milliseconds.
const std::string kScene = R"(dt: 2.0e-5
steps: 200
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 50}
particles:
  - disk: {material: sand, x: 0, y: 0, radius: 0.01, fixed: true}
  - disk: {material: sand, x: 0, y: 0.02, radius: 0.01, vy: -0.1}
record: {every: 1.0e-3, quantities: [kinetic_energy]}
)";

std::string scene_with(const std::string& from, const std::string& to) {
  std::string s = kScene;
  s.replace(s.find(from), from.size(), to);
  return s;
}

// Every regular file under dir (the lock file aside) and its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != ".dssi.lock") out[fs::relative(e.path(), dir).string()] = read_file(e.path());
  return out;
}

// Starts `dssi ARGS` in the background, its output in `log`.
pid_t spawn_dssi(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    std::vector<char*> argv;
    std::string exe = dssi_exe();
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until `file` contains `text`, for at most 20 s.
bool wait_for_text(const fs::path& file, const std::string& text) {
  for (int i = 0; i < 2000; ++i) {
    if (fs::exists(file) && read_file(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST_CASE("a run into a directory another process holds is refused - naming the holder - and touches nothing") {
  const auto d = fresh_dir("lock_run");
  write_file(d, "s.yaml", kScene);
  REQUIRE(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "first.log") == 0);
  const auto before = contents(d / "out");
  REQUIRE(before.count("summary.json"));
  {
    const OutputLock held(d / "out", OutputLock::Mode::exclusive, "the test");
    CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "second.log") == 2);
    const std::string msg = read_file(d / "second.log");
    CHECK(msg.find("dssi: " + (d / "out").string() + " is in use by pid " + std::to_string(getpid())) != std::string::npos);
    CHECK(msg.find("(the test)") != std::string::npos);
    CHECK(contents(d / "out") == before);
  }
  // released with the holder: the same command now runs
  CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "third.log") == 0);
  fs::remove_all(d);
}

TEST_CASE("two dssi run at once into one directory: the second is refused - the lock dies with the first") {
  const auto d = fresh_dir("lock_two");
  write_file(d, "long.yaml", scene_with("steps: 200", "steps: 2000000000"));
  write_file(d, "s.yaml", kScene);
  const pid_t first = spawn_dssi({"run", (d / "long.yaml").string(), "-o", (d / "out").string()}, d / "first.log");
  // the run log grows while the run runs, a line at a time
  REQUIRE(wait_for_text(d / "out" / "run.log", "2 particles"));
  CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "second.log") == 2);
  CHECK(read_file(d / "second.log").find("is in use by pid " + std::to_string(first)) != std::string::npos);
  CHECK_FALSE(fs::exists(d / "out" / "summary.json"));
  kill(first, SIGKILL);
  CHECK(wait_exit(first) == 128 + SIGKILL);
  // nothing to clean up after kill -9: the kernel released the lock, and the stale partial
  // series is removed by the next run
  REQUIRE(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "third.log") == 0);
  for (const auto& e : fs::directory_iterator(d / "out")) CHECK(e.path().extension() != ".partial");
  fs::remove_all(d);
}

TEST_CASE("a scene refused while the world is built leaves an earlier run's results byte for byte") {
  const auto d = fresh_dir("refused_keeps");
  write_file(d, "s.yaml", scene_with("steps: 200", "steps: 200\nsave_state: true"));
  REQUIRE(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "first.log") == 0);
  const auto before = contents(d / "out");
  REQUIRE(before.count("state.csv"));
  REQUIRE(before.count("run.log"));
  // dt far above the critical step: refused by the engine, not by the scene reader
  write_file(d, "bad.yaml", scene_with("dt: 2.0e-5", "dt: 2.0e-2"));
  CHECK(run_dssi("run " + (d / "bad.yaml").string() + " -o " + (d / "out").string(), d / "bad.log") == 2);
  CHECK(read_file(d / "bad.log").find("critical") != std::string::npos);
  CHECK(contents(d / "out") == before);
  fs::remove_all(d);
}

TEST_CASE("matrices: a held directory refuses a second run untouched - shards share it - a shard runs once") {
  const auto d = fresh_dir("lock_matrix");
  write_file(d, "s.yaml", kScene);
  write_file(d, "m.yaml", "name: m\nscene: s.yaml\naxes:\n  k: {path: materials.sand.k_n, values: [1.0e6, 2.0e6]}\n");
  const std::string m = (d / "m.yaml").string(), out = (d / "out").string();
  {
    const OutputLock whole(d / "out", OutputLock::Mode::exclusive, "the test");
    CHECK(run_dssi("matrix run " + m + " -o " + out, d / "a.log") == 2);
    CHECK(read_file(d / "a.log").find("is in use by pid " + std::to_string(getpid())) != std::string::npos);
    CHECK_FALSE(fs::exists(d / "out" / "jobs"));
    CHECK_FALSE(fs::exists(d / "out" / "matrix.log"));
  }
  {
    // this process as shard 0 of 2: shard 1 runs beside it, a second shard 0 and a whole run do not
    const OutputLock dir(d / "out", OutputLock::Mode::shared, "shard 0");
    const OutputLock share(d / "out", OutputLock::Mode::exclusive, "shard 0", ".dssi-all-shard-0-of-2.lock");
    CHECK(run_dssi("matrix run " + m + " -o " + out + " --shard 1/2", d / "b.log") == 0);
    CHECK(finished_jobs(d / "out") == 1);
    CHECK(run_dssi("matrix run " + m + " -o " + out + " --shard 0/2", d / "c.log") == 2);
    CHECK(run_dssi("matrix run " + m + " -o " + out, d / "d.log") == 2);
    CHECK(finished_jobs(d / "out") == 1);
  }
  CHECK(run_dssi("matrix run " + m + " -o " + out, d / "e.log") == 0);
  CHECK(finished_jobs(d / "out") == 2);
  fs::remove_all(d);
}

TEST_CASE("SIGTERM and SIGINT stop a run at the end of a step - status interrupted - the series so far in whole rows") {
  for (const int sig : {SIGTERM, SIGINT}) {
    const auto d = fresh_dir("interrupt");
    write_file(d, "long.yaml", scene_with("steps: 200", "steps: 2000000000\nvtk: {every: 0.01}"));
    const pid_t run = spawn_dssi({"run", (d / "long.yaml").string(), "-o", (d / "out").string()}, d / "run.out");
    REQUIRE(wait_for_text(d / "out" / "run.log", "2 particles"));
    REQUIRE(wait_for_text(d / "out" / "series.csv.partial", "\n0.002,"));  // a few rows in
    kill(run, sig);
    CHECK(wait_exit(run) == 128 + sig);
    const std::string summary = read_file(d / "out" / "summary.json");
    CHECK(summary.find("\"status\": \"interrupted\"") != std::string::npos);
    CHECK(summary.find(sig == SIGTERM ? "\"signal\": \"SIGTERM\"" : "\"signal\": \"SIGINT\"") != std::string::npos);
    // rows of time and kinetic energy, each whole, one every 1e-3 s from 0
    const auto rows = read_csv(d / "out" / "series.csv.partial");
    REQUIRE(rows.size() >= 3);
    const std::string text = read_file(d / "out" / "series.csv.partial");
    CHECK(text.back() == '\n');
    for (std::size_t k = 0; k < rows.size(); ++k) {
      CHECK(rows[k].size() == 3);
      CHECK(std::stod(rows[k].at("time")) == doctest::Approx(1e-3 * static_cast<double>(k)).epsilon(1e-9));
    }
    // nothing else half-written, nothing under a final name that holds part of the run
    CHECK_FALSE(fs::exists(d / "out" / "series.csv"));
    CHECK_FALSE(fs::exists(d / "out" / "particles.pvd"));
    for (const auto& e : fs::recursive_directory_iterator(d / "out"))
      if (e.path().extension() == ".partial") CHECK(e.path().filename() == "series.csv.partial");
    fs::remove_all(d);
  }
}

namespace {

// Two disks, one resting on the other, with the history of their contact: a whole version 2 file.
const std::string kState = R"(# dssi state 2
# time 0 thickness 1
# counts particles 2 contacts 1 bonds 0 walls 0 cell 0
# materials sand
particles
material,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia
sand,bed,1,0,0,0,0,0,0,0.01,0.7853981633974483,3.926990816987242e-05
sand,bed,0,0,0.019999,0,0,0,0,0.01,0.7853981633974483,3.926990816987242e-05
contacts
i,j,tangential,rolling
0,1,1e-07,0
bonds
i,j,rest_gap,tangential,rolling
walls
wall,i,tangential,rolling
cell
axis,centre,length,strain_rate,servo_response
end
)";

const std::string kStateScene = R"(dt: 2.0e-5
steps: 100
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, k_t: 5.0e5, mu_t: 0.5, c_n: 50}
particles:
  - state: {file: state.csv}
record: {every: 1.0e-3, quantities: [kinetic_energy]}
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("state files prove they are whole - a cut or missing section or non-finite value or bad index is refused at file:line") {
  const auto d = fresh_dir("state_checks");
  write_file(d, "s.yaml", kStateScene);
  write_file(d, "state.csv", kState);
  const std::string cmd = "run " + (d / "s.yaml").string() + " -o " + (d / "out").string();
  REQUIRE(run_dssi(cmd, d / "good.log") == 0);
  const auto before = contents(d / "out");
  const std::string state = (d / "state.csv").string();
  struct Case {
    const char* what;
    std::string text, message;
  };
  const Case cases[] = {
      {"cut after its first particle", kState.substr(0, kState.find("sand,bed,0")), state + ":7: the 'contacts' section is missing"},
      {"cut before its closing line", replaced(kState, "end\n", ""), "no closing 'end' line: the file was cut short"},
      {"a contact row lost", replaced(kState, "0,1,1e-07,0\n", ""), "the 'contacts' section has 0 rows, the header says 1"},
      {"no contacts section", replaced(kState, "contacts\ni,j,tangential,rolling\n0,1,1e-07,0\n", ""), "the 'contacts' section is missing"},
      {"a NaN", replaced(kState, "0,1,1e-07,0", "0,1,nan,0"), state + ":11: expected a finite number, got 'nan'"},
      {"an index out of range", replaced(kState, "0,1,1e-07,0", "0,7,1e-07,0"),
       state + ":11: particle index 7 is out of range (the state has 2 particles)"},
      {"empty", "", state + ": the state file is empty"},
  };
  for (const auto& c : cases) {
    write_file(d, "state.csv", c.text);
    CHECK(run_dssi(cmd, d / "bad.log") == 2);
    const std::string msg = read_file(d / "bad.log");
    INFO(c.what, ": ", msg);
    CHECK(msg.find(c.message) != std::string::npos);
    CHECK(msg.find("particles[0].state.file") != std::string::npos);  // the scene's key, located
    CHECK(contents(d / "out") == before);
  }
  // version 1 (before 2026-12-16: no counts, no closing line) is read, with a warning
  std::string v1 = replaced(replaced(replaced(kState, "# dssi state 2", "# dssi state 1"),
                                     "# counts particles 2 contacts 1 bonds 0 walls 0 cell 0\n# materials sand\n", ""), "end\n", "");
  write_file(d, "state.csv", v1);
  CHECK(run_dssi(cmd, d / "v1.log") == 0);
  CHECK(read_file(d / "out" / "summary.json").find("a version 1 state file") != std::string::npos);
  fs::remove_all(d);
}
