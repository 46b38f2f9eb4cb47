#include "runner/matrix/job_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "runner/matrix/matrix_file.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner::matrix {

namespace {

// summary.json's root and its status, when there is one that parses with a status
std::optional<std::pair<YAML::Node, std::string>> read_root(const std::filesystem::path& dir) {
  const auto file = dir / "summary.json";
  if (!std::filesystem::exists(file)) return std::nullopt;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());  // JSON is YAML
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  if (!root.IsMap() || !root["status"] || !root["status"].IsScalar()) return std::nullopt;
  return std::pair{root, root["status"].as<std::string>()};
}

}  // namespace

bool job_interrupted(const std::filesystem::path& dir) {
  const auto r = read_root(dir);
  return r && r->second == "interrupted";
}

std::optional<JobSummary> read_job_summary(const std::filesystem::path& dir) {
  const auto r = read_root(dir);
  if (!r || r->second == "interrupted") return std::nullopt;
  const YAML::Node& root = r->first;
  JobSummary s;
  s.status = r->second;
  if (root["error"] && root["error"].IsScalar()) s.error = root["error"].as<std::string>();
  auto number = [](const YAML::Node& n) {
    return n.IsScalar() ? parse_number(n.Scalar()).value_or(NAN) : NAN;
  };
  if (const auto results = root["results"]; results && results.IsMap())
    for (const auto& kv : results) {
      const auto name = kv.first.as<std::string>();
      s.results[name] = number(kv.second["value"]);
      if (kv.second["analytic"]) s.results[name + "_analytic"] = number(kv.second["analytic"]);
    }
  for (const auto& kv : root)
    if (kv.second.IsScalar() && is_number(kv.second.Scalar()))
      s.numbers[kv.first.as<std::string>()] = parse_number(kv.second.Scalar()).value_or(NAN);
  return s;
}

}  // namespace dssi::runner::matrix
