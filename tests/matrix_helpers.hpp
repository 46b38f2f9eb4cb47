#pragma once
// Running the dssi command from tests, and reading the tables it writes.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/temp_files.hpp"

namespace dssi::test {

inline std::string dssi_exe() { return DSSI_EXE; }
inline std::string source_path(const std::string& relative) { return std::string(DSSI_SOURCE_DIR) + "/" + relative; }

// Runs `dssi ARGS` with its output in DIR/command.log; returns the exit code.
inline int run_dssi(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = "'" + dssi_exe() + "' " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// A CSV file as rows of named fields (no quoted commas in the files read here).
using CsvRow = std::map<std::string, std::string>;
inline std::vector<CsvRow> read_csv(const std::filesystem::path& p) {
  std::istringstream in(read_file(p));
  std::string line;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::string cur;
    for (char c : l) {
      if (c == ',') f.push_back(cur), cur.clear();
      else cur += c;
    }
    f.push_back(cur);
    return f;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    CsvRow r;
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) r[header[i]] = f[i];
    rows.push_back(r);
  }
  return rows;
}

// The table without the columns that time the run (they differ between any two runs).
inline std::vector<CsvRow> physics_columns(std::vector<CsvRow> rows) {
  for (auto& r : rows) {
    for (const char* timing : {"setup_time_s", "wall_time_s", "stepping_time_s", "search_time_s", "forces_time_s", "update_time_s", "particle_steps_per_second"})
      r.erase(timing);
  }
  return rows;
}

// Jobs whose summary says they ended. A job stopped by a signal also leaves a summary, with
// status "interrupted": it is unfinished (the runner resumes it), and counting it made the
// resume test fail whenever the signal found a job already stepping.
inline std::size_t finished_jobs(const std::filesystem::path& out) {
  std::size_t n = 0;
  if (!std::filesystem::exists(out / "jobs")) return 0;
  for (const auto& e : std::filesystem::directory_iterator(out / "jobs")) {
    const auto summary = e.path() / "summary.json";
    if (!std::filesystem::exists(summary)) continue;
    std::ifstream in(summary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    n += text.find("\"status\": \"interrupted\"") == std::string::npos;
  }
  return n;
}

}  // namespace dssi::test
