// The periodic cell's contact kernels: the same templates as forces.cpp with images, streaming
// velocities and the cell's sums compiled in, in a translation unit of their own so that the two
// sets build in parallel.
#include "engine/pair_pass.hpp"

namespace dssi::pair_pass {

const std::array<ContactForceFn, kKernelCount>& periodic_kernels() {
  static constexpr auto kernels = make_kernels<true>(std::make_index_sequence<kKernelCount>{});
  return kernels;
}

}  // namespace dssi::pair_pass
