#pragma once
// The owners' values of a lane vector in one load, where its owners sit close together: for the
// lane kernel's body (engine/pair_lanes_body.hpp; included there, compiled once per instruction
// set).
//
// A vector's owners are consecutive particles (a particle's pairs are contiguous in the list, 2.6
// a particle on the settled bed): on the 10^4 and 10^5 bench beds 99.8 % of the AVX-512 vectors'
// owners span fewer than 8 particles. There an owner's value is one unaligned load and a permute,
// against a load and an insert per lane (the generated gather), and the owners' indices need no
// general registers. The values are the same, so the kernel's bits are too. (The partners fit two
// spans of 8 in 91 % of the vectors, but loading them so ran the force pass 1.15-1.18x slower:
// docs/performance.md, "The owners in one load, and the sums one window behind".)
#include <cstddef>
#include <cstdint>

#if DSSI_LANES_WIDTH == 8
#include <immintrin.h>
#endif

namespace dssi::pair_lanes {
namespace {

#if DSSI_LANES_WIDTH == 8

// Lane l's owner is particle first + at[l]; near is false where the owners span 8 or more
// particles or the load would read past the arrays' end, and the caller then gathers.
struct NearOwners {
  __m512i at;
  std::uint32_t first;
  bool near;
};

// idx: the vector's 8 owners, 32-byte aligned (a window's, from a multiple of 8)
[[gnu::always_inline]] inline NearOwners near_owners(const std::uint32_t* idx, std::size_t n) {
  const __m512i owners = _mm512_cvtepu32_epi64(_mm256_load_si256(reinterpret_cast<const __m256i*>(idx)));
  const std::uint32_t first = idx[0];
  const __m512i at = _mm512_sub_epi64(owners, _mm512_set1_epi64(first));
  const bool span = _mm512_cmpge_epu64_mask(at, _mm512_set1_epi64(8)) == 0;
  return {at, first, span && first + 8 <= n};
}

template <class V>
[[gnu::always_inline]] inline V load_owners(const double* base, const NearOwners& o) {
  return V(_mm512_permutexvar_pd(o.at, _mm512_loadu_pd(base + o.first)));
}

#else

// Narrower vectors gather their owners: never near, so the body's branch folds to the gather
// and load_owners, there only for the body to compile, is never called.
struct NearOwners {
  bool near = false;
};
[[gnu::always_inline]] inline NearOwners near_owners(const std::uint32_t*, std::size_t) { return {}; }
template <class V>
[[gnu::always_inline]] inline V load_owners(const double*, const NearOwners&) {
  return V(0.0);
}

#endif

}  // namespace
}  // namespace dssi::pair_lanes
