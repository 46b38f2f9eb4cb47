#pragma once
// Matrix files: a base scene and the axes that vary it. The format is documented in
// docs/matrices.md. Parsing validates everything that can be checked before a job runs and
// throws InputError listing each problem with its file, line and key.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runner/matrix/yaml_path.hpp"

namespace dssi::runner::matrix {

// A scene key set to a fixed value, or derived from an expression.
struct Setting {
  Path path;
  YAML::Node value;  // for a fixed value
  std::string expr;  // for a derived one
  std::string name;  // column name in the results (derived values)
  std::string where; // "file:line:col" of the entry, for messages
};

// How one scene of the matrix is made from its base file.
struct SceneRecipe {
  std::filesystem::path base_file;  // absolute
  YAML::Node base;                  // the base scene, its state-file paths made absolute
  std::vector<Setting> set, derive;
};

// A prerequisite: a scene run once for every distinct set of values it resolves to (a settled
// soil bed, a natural-frequency run); its results and state file feed the jobs' expressions.
struct Need {
  std::string name;
  SceneRecipe recipe;
  std::vector<std::string> needs;  // other prerequisites its expressions refer to
};

struct Axis {
  std::string name;
  std::optional<Path> path;       // the scene key it sets; none for a variable used by expressions
  std::vector<YAML::Node> values;  // scalars or whole sub-trees
  std::string where;
};

// A summary table of collected results (docs/matrices.md, "Tables").
struct TableSpec {
  std::string name, x;
  std::vector<std::string> y, by;
  std::string stabilise;       // a y column whose stabilisation against x is reported
  double tolerance = 0.02;     // relative, for `stabilise`
  std::string peak;            // a y column whose peak over x is reported
};

struct MatrixSpec {
  std::filesystem::path source;  // the matrix file, absolute
  std::string name;
  SceneRecipe main;
  std::vector<Need> needs;             // ordered so that each comes after those it refers to
  std::vector<Axis> axes;              // in file order
  std::vector<std::vector<std::size_t>> blocks;  // axes varying together; the product runs over blocks
  std::vector<TableSpec> tables;
};

MatrixSpec load_matrix_file(const std::string& path);

// Is `s` a number as YAML scalars write them (what the scene reader accepts as one)?
bool is_number(const std::string& s);

}  // namespace dssi::runner::matrix
