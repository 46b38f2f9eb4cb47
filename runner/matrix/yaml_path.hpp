#pragma once
// Scene keys addressed by a path, as a matrix names them: "materials.soil.k_n",
// "particles[3].random.count" (or "particles.3.random.count"), "loads[0].fy[1].sine.frequency".
#include <yaml-cpp/yaml.h>

#include <string>
#include <variant>
#include <vector>

namespace dssi::runner::matrix {

using PathPart = std::variant<std::string, std::size_t>;  // map key or list index
using Path = std::vector<PathPart>;

// Throws std::invalid_argument naming the problem for a malformed path.
Path parse_path(const std::string& text);
std::string to_string(const Path& p);

// The node at `p`, or an undefined node (nothing is created).
YAML::Node find(const YAML::Node& root, const Path& p);

// Replaces (or adds, for a new key of an existing map) the node at `p`; a null value removes the key. Returns an empty string
// on success, else why the path does not fit the document ("'materials.sand' does not exist").
std::string assign(YAML::Node& root, const Path& p, const YAML::Node& value);

// Formats a number in the shortest text that reads back to the same double.
std::string shortest(double v);

}  // namespace dssi::runner::matrix
