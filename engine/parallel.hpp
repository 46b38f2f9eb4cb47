#pragma once
// When a loop is worth spreading over threads. A parallel region costs a fork and a barrier
// (microseconds, far more when threads are oversubscribed); below a few hundred items the loop
// itself is cheaper. Results never depend on this: every element is computed the same way by
// whichever thread owns it.
#include <cstddef>

namespace dssi {

inline constexpr std::size_t kMinParallelItems = 512;

inline bool worth_parallel(std::size_t items) { return items >= kMinParallelItems; }

}  // namespace dssi
