// The particle arrays' allocator (engine/staggered_allocator.hpp): arrays far larger than a page
// start at distinct offsets within their pages, so that x[i], y[i], ... of one particle fall in
// different L1 sets; and they behave as std::vector does.
#include <doctest/doctest.h>

#include <cstdint>
#include <set>

#include "engine/particles.hpp"

using namespace dssi;

TEST_CASE("large particle arrays start at distinct offsets within their pages - and keep their contents") {
  Particles p;
  const std::size_t n = 200000;  // 1.6 MB a double array: past glibc's mmap threshold here
  p.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    ParticleSpec s;
    s.x = static_cast<double>(i);
    s.radius = 1;
    s.mass = s.inertia = 1;
    p.add(s);
  }
  std::set<std::uintptr_t> offsets;
  int arrays = 0;
  for (const auto* v : {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque, &p.radius, &p.inv_mass,
                        &p.inv_inertia, &p.mass}) {
    const auto address = reinterpret_cast<std::uintptr_t>(v->data());
    CHECK(address % alignof(double) == 0);
    offsets.insert(address % 4096);
    ++arrays;
  }
  CHECK(offsets.size() == static_cast<std::size_t>(arrays));  // no two hot arrays share a page offset
  // copies and growth keep the values (the allocator only moves addresses)
  ParticleArray<double> copy = p.x;
  copy.push_back(-1);
  CHECK(copy[n - 1] == static_cast<double>(n - 1));
  CHECK(copy.back() == -1);
  CHECK(p.x[12345] == 12345.0);
}
