#pragma once
// The one number parser of every text the runner reads (YAML scalars, the disks: CSV, state
// files, matrix values): the whole text, spaces aside, must be one finite number. strtod, not
// stod: stod throws on a subnormal (a state file may hold a 1e-320 velocity), strtod returns it.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dssi::runner {

inline std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The comma-separated cells of one line (no quoting: the runner's CSVs hold names and numbers).
inline std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::size_t a = 0;;) {
    const std::size_t b = line.find(',', a);
    out.push_back(line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a));
    if (b == std::string_view::npos) break;
    a = b + 1;
  }
  return out;
}

}  // namespace dssi::runner
