#pragma once
// The contact kernel with several pairs at once in SIMD lanes, for the laws most scenes run: the
// linear spring-dashpot normal, frictionless or with the linear Coulomb spring, with no rolling
// resistance, the constant moment or the EPSD spring-dashpot, in open (non-periodic) scenes.
//
// Bit-identical to the scalar kernel (engine/pair_pass.hpp): each lane does the scalar pair's
// IEEE operations in the same order (no FMA: -ffp-contract=off), and every sum into a particle is
// done afterwards by the same scalar loop in the same order, so only the pair arithmetic moves
// into lanes. The touching test becomes a mask, and the Coulomb cap runs only for a group of
// lanes where some pair slips.
//
// Where they pay depends on the bed (docs/performance.md, "SIMD lanes where they pay"): every
// lane computes its pair's forces whether or not the pair touches, so they are faster than the
// scalar kernel with the Coulomb spring on a list most of whose pairs touch (a settled bed:
// 1.3x on the benchmark's), and slower where most are apart (a falling or loose bed: 0.8x).
// Worlds start scalar; World::use_pair_lanes runs them on every step, and
// World::use_pair_lanes_where_they_pay (`dssi run`'s default) on the lists where lanes_may_pay,
// and there while they time faster than the scalar kernel (engine/lane_trial.hpp): the lanes
// hide cache misses, so they lose where the scene fits in a core's cache.
//
// The lanes are compiled three times, for x86-64 (SSE2, 2 lanes), x86-64-v3 (AVX2, 4) and
// x86-64-v4 (AVX-512, 8), and chosen at run time from what the CPU has; the rest of the
// program stays at the build's baseline.
#include <cstdint>
#include <optional>
#include <string_view>

#include "engine/contact/law.hpp"
#include "engine/forces.hpp"

namespace dssi {

enum class PairLanes : std::uint8_t {
  scalar,  // the scalar kernel of engine/pair_pass.hpp
  sse2,    // 2 doubles per lane group
  avx2,    // 4
  avx512,  // 8
};

const char* pair_lanes_name(PairLanes lanes);
// The lanes of that name (scalar, sse2, avx2, avx512), or none.
std::optional<PairLanes> pair_lanes_named(std::string_view name);
// The widest lanes this CPU runs.
PairLanes widest_pair_lanes();
// Whether this CPU runs `lanes` (scalar always).
bool cpu_has_pair_lanes(PairLanes lanes);

// The lane kernel for the given physics, or null where the lanes do not cover it (other models,
// a Mixed slot, periodic cells) or the CPU lacks them; the caller then keeps the scalar kernel.
ContactForceFn select_lane_kernel(const contact::Features& f, bool periodic, PairLanes lanes);

// Below this share of touching pairs in a list the lanes were slower than the scalar kernel in
// every law and on every machine measured (0.64-0.84x at 0.19-0.23; at 0.29 0.70-0.92x, at 0.52
// 0.85-1.50x: docs/performance.md), so no trial is run there; above it the trial decides.
inline constexpr double kLaneTouchingShare = 0.25;
// Whether the lanes may pay on a list of which `touching_share` of the pairs touch, for any law
// they cover; whether they do depends on the caches, and World times it (engine/lane_trial.hpp).
bool lanes_may_pay(double touching_share);
// The share of the list's pairs whose disks touch now, 0 for no pairs (for_each_touching's
// test; a count, so the same on any number of threads).
double touching_share(const Particles& p, const ContactList& list, int threads = 1);

}  // namespace dssi
