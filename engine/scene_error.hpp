#pragma once
#include <stdexcept>
#include <string>

namespace dssi {

// Raised when the scene cannot run as given (dt above the critical step, models that cannot
// meet). `key` names the scene key it concerns, where one does ("dt", "materials.soil.normal"),
// so that the runner can point at its line.
struct SceneError : std::runtime_error {
  SceneError(const std::string& what, std::string key_ = {}) : std::runtime_error(what), key(std::move(key_)) {}
  std::string key;
};

}  // namespace dssi
