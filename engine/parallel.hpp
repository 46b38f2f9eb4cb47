#pragma once
// When a loop is worth spreading over threads. A parallel region costs a fork and a barrier
// (microseconds, far more when threads are oversubscribed); below a few hundred items the loop
// itself is cheaper. Results never depend on this: every element is computed the same way by
// whichever thread owns it.
#include <omp.h>

#include <cstddef>
#include <cstdint>

namespace dssi {

inline constexpr std::size_t kMinParallelItems = 512;

inline bool worth_parallel(std::size_t items) { return items >= kMinParallelItems; }

// The threads a parallel loop runs on: the caller's count, or OpenMP's default for 0. The engine
// passes its count to every loop (num_threads) instead of setting the process's, so that a
// library user's other OpenMP code keeps its own.
inline int thread_count(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

// Whether a loop over `items` runs in a parallel region: enough items, and more than one thread.
// Otherwise it must run with no OpenMP construct at all: libgomp enters a region even for a false
// if() clause or a team of one, at about 1.4 us and a futex call each. That was most of the step
// of a 100-disk scene (docs/performance.md, "Small jobs"). Serial and parallel give the same
// bits: each element is computed alike, and the reductions used (min, max, or) are exact.
inline bool run_parallel(std::size_t items, int threads) { return worth_parallel(items) && thread_count(threads) > 1; }

// body(k) for k in [0, count), statically split over the threads where run_parallel(work).
template <class Body>
inline void parallel_for(std::size_t count, int threads, Body&& body, std::size_t work) {
  const auto n = static_cast<std::int64_t>(count);
  if (!run_parallel(work, threads)) {
    for (std::int64_t k = 0; k < n; ++k) body(static_cast<std::size_t>(k));
    return;
  }
#pragma omp parallel for schedule(static) num_threads(thread_count(threads))
  for (std::int64_t k = 0; k < n; ++k) body(static_cast<std::size_t>(k));
}
template <class Body>
inline void parallel_for(std::size_t count, int threads, Body&& body) {
  parallel_for(count, threads, static_cast<Body&&>(body), count);
}

}  // namespace dssi
