#pragma once
// FNV-1a over the raw bits of a world's state: equal hashes mean bit-identical runs.
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/particles.hpp"

namespace dssi::test {

inline constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;

template <class A>
inline void fnv_mix(std::uint64_t& h, const std::vector<double, A>& v) {
  for (double d : v) {
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    h = (h ^ b) * 1099511628211ull;
  }
}

// Positions, velocities and the last step's forces of every particle.
inline std::uint64_t state_hash(const Particles& p) {
  std::uint64_t h = kFnvOffset;
  for (const auto* v : {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque}) fnv_mix(h, *v);
  return h;
}

}  // namespace dssi::test
