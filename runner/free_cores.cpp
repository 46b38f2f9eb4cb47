#include "runner/free_cores.hpp"

#include <charconv>
#include <string>

#if defined(__linux__)
#include <sched.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#endif

namespace dssi::runner {

std::optional<int> runnable_in_loadavg(std::string_view line) {
  // skip the three load averages
  std::size_t at = 0;
  for (int field = 0; field < 3; ++field) {
    at = line.find(' ', at);
    if (at == std::string_view::npos) return std::nullopt;
    at = line.find_first_not_of(' ', at);
    if (at == std::string_view::npos) return std::nullopt;
  }
  int runnable = 0;
  const auto [end, ec] = std::from_chars(line.data() + at, line.data() + line.size(), runnable);
  if (ec != std::errc{} || end == line.data() + line.size() || *end != '/' || runnable < 0) return std::nullopt;
  return runnable;
}

bool running_in_stat(std::string_view line) {
  const auto close = line.rfind(')');
  return close != std::string_view::npos && close + 2 < line.size() && line[close + 1] == ' ' &&
         line[close + 2] == 'R';
}

#if defined(__linux__)

std::optional<int> free_cores() {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (sched_getaffinity(0, sizeof mask, &mask) != 0) return std::nullopt;
  const int usable = CPU_COUNT(&mask);
  if (usable != static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN))) return std::nullopt;
  // Own threads first: an idle OpenMP worker that stops spinning between the two reads is then
  // left out of both counts, where the other order would count it as another process's.
  std::string line;
  std::error_code ec;
  int own = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream in(task.path() / "stat");
    if (std::getline(in, line) && running_in_stat(line)) ++own;  // (a thread may end meanwhile)
  }
  if (ec) return std::nullopt;
  if (std::ifstream in("/proc/loadavg"); !std::getline(in, line)) return std::nullopt;
  const std::optional<int> runnable = runnable_in_loadavg(line);
  if (!runnable) return std::nullopt;
  const int others = *runnable > own ? *runnable - own : 0;
  return usable > others ? usable - others : 0;
}

#else

std::optional<int> free_cores() { return std::nullopt; }

#endif

}  // namespace dssi::runner
