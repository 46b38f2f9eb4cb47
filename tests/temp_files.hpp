#pragma once
// Scratch directories and whole-file reads and writes for tests that run scenes.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace dssi::test {

// The directories fresh_dir made in this process, removed when it exits (each ctest run left
// about 20 behind in /tmp before). DSSI_TEST_KEEP=1 keeps them, to look at a failing test's files.
struct ScratchDirs {
  std::vector<std::filesystem::path> made;
  ScratchDirs() = default;
  ScratchDirs(const ScratchDirs&) = delete;
  ScratchDirs& operator=(const ScratchDirs&) = delete;
  ~ScratchDirs() {
    if (std::getenv("DSSI_TEST_KEEP")) return;
    for (const auto& d : made) {
      std::error_code ignored;
      std::filesystem::remove_all(d, ignored);
    }
  }
};
inline ScratchDirs& scratch_dirs() {
  static ScratchDirs dirs;
  return dirs;
}

// An empty directory of its own under the system's temp dir (per process, so parallel ctest
// runs do not collide), removed when the process exits.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("dssi_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  scratch_dirs().made.push_back(d);
  return d;
}

inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& text) {
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace dssi::test
