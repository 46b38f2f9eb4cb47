#pragma once
// The contact models and their scene keys as a Markdown table, made from the registry: printed
// by `dssi models` and kept in docs/physics.md ("Contact models and their keys"), where a test
// checks that the docs say what the code has.
#include <string>

namespace dssi::runner {

std::string contact_model_table();

}  // namespace dssi::runner
