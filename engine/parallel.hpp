#pragma once
// When a loop is worth spreading over threads. A parallel region costs a fork and a barrier
// (microseconds, far more when threads are oversubscribed); below a few hundred items the loop
// itself is cheaper. Results never depend on this: every element is computed the same way by
// whichever thread owns it.
#include <omp.h>

#include <cstddef>

namespace dssi {

inline constexpr std::size_t kMinParallelItems = 512;

inline bool worth_parallel(std::size_t items) { return items >= kMinParallelItems; }

// The threads a parallel loop runs on: the caller's count, or OpenMP's default for 0. The engine
// passes its count to every loop (num_threads) instead of setting the process's, so that a
// library user's other OpenMP code keeps its own.
inline int thread_count(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

}  // namespace dssi
