#pragma once
// The blocks of a pass shared out over the threads. Each thread owns a contiguous share of the
// blocks and runs it from one end, its head: the front for even threads, the back for odd ones,
// so that threads 0 and 1 run towards each other. A thread whose share is done takes blocks one
// at a time from the other end of another's share, its neighbour's first: for two threads the
// blocks each ran are then one contiguous range each, and meet where the faster caught up.
// Every block runs exactly once, and which thread runs it never changes a result: each block's
// sums are its own (ContactList), so only the time moves.
//
// Why not a static split: a split into halves waits at every barrier for the slower thread,
// and this machine's two vCPUs ran 1.23x apart on one day and alike on another
// (docs/performance.md, "the two vCPUs are not equal"); beside a competing process one thread
// may be descheduled for a whole pass. Why not schedule(dynamic): blocks dealt out one by one land on alternating
// threads, and the update then reads forces written on the other core (0.72-0.83x measured).
// Here most blocks stay on the thread that ran them last time: the force pass `follow`s, so the
// next pass's shares are as many blocks as each thread ran, and in a steady state little is
// stolen; the update runs on the same shares, so a block's particles stay in one core's cache
// from their forces to their update.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "engine/parallel.hpp"

namespace dssi {

class BlockShares {
 public:
  // Runs body(b) for every b in [0, count) on `threads` threads (at least 2: callers take the
  // serial path themselves, engine/parallel.hpp). With `follow`, the shares are then remade from
  // the blocks each thread ran.
  template <class Body>
  void run(std::size_t count, int threads, bool follow, Body&& body);

  // Thread t's share of the blocks, [first(t), first(t + 1)), for tests and diagnostics.
  [[nodiscard]] std::size_t first(int t) const { return first_[static_cast<std::size_t>(t)]; }
  // Blocks the thread ran in the last pass, its own and taken from others.
  [[nodiscard]] std::size_t ran(int t) const { return slots_[static_cast<std::size_t>(t)].ran; }

 private:
  // A share's cursor, (front << 32) | back, and what its thread ran: on a cache line of its own
  // (the owner's takes stay in its core's cache until another thread comes to take from it).
  struct alignas(64) Slot {
    std::atomic<std::uint64_t> cursor{0};
    std::size_t ran = 0;
  };

  void reset(std::size_t count, int threads);
  // The next block from the front or the back of share v, or false once it is empty.
  bool take(int v, bool front, std::size_t& block);

  std::size_t count_ = 0;
  int threads_ = 0;
  std::unique_ptr<std::size_t[]> first_;  // threads_ + 1 boundaries
  std::unique_ptr<Slot[]> slots_;
};

inline void BlockShares::reset(std::size_t count, int threads) {
  count_ = count;
  threads_ = threads;
  first_ = std::make_unique<std::size_t[]>(static_cast<std::size_t>(threads) + 1);
  slots_ = std::make_unique<Slot[]>(static_cast<std::size_t>(threads));
  for (int t = 0; t <= threads; ++t)
    first_[static_cast<std::size_t>(t)] = count * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
}

inline bool BlockShares::take(int v, bool from_front, std::size_t& block) {
  std::atomic<std::uint64_t>& cursor = slots_[static_cast<std::size_t>(v)].cursor;
  std::uint64_t seen = cursor.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t front = seen >> 32, back = seen & 0xffffffffu;
    if (front >= back) return false;
    const std::uint64_t next = from_front ? ((front + 1) << 32) | back : (front << 32) | (back - 1);
    // relaxed: the cursor only decides who runs a block; the region's barrier publishes the work
    if (cursor.compare_exchange_weak(seen, next, std::memory_order_relaxed)) {
      block = static_cast<std::size_t>(from_front ? front : back - 1);
      return true;
    }
  }
}

template <class Body>
void BlockShares::run(std::size_t count, int threads, bool follow, Body&& body) {
  const int team = thread_count(threads);
  if (count != count_ || team != threads_ || !first_) reset(count, team);
  for (int t = 0; t < team; ++t) {
    const auto k = static_cast<std::size_t>(t);
    slots_[k].cursor.store((static_cast<std::uint64_t>(first_[k]) << 32) | first_[k + 1], std::memory_order_relaxed);
    slots_[k].ran = 0;
  }
#pragma omp parallel num_threads(team)
  {
    // OpenMP may give fewer threads than asked: the missing threads' shares are taken as stolen
    const int t = omp_get_thread_num();
    const auto head_is_front = [](int v) { return v % 2 == 0; };
    std::size_t ran = 0, b = 0;
    while (take(t, head_is_front(t), b)) {
      body(b);
      ++ran;
    }
    // the partner first (1 for 0, 0 for 1, 3 for 2, ...), whose tail borders this share, then the rest
    const int partner = t ^ 1;
    if (partner < team) {
      while (take(partner, !head_is_front(partner), b)) {
        body(b);
        ++ran;
      }
    }
    for (int v = 0; v < team; ++v) {
      if (v == t || v == partner) continue;
      while (take(v, !head_is_front(v), b)) {
        body(b);
        ++ran;
      }
    }
    slots_[static_cast<std::size_t>(t)].ran = ran;
  }
  if (!follow) return;
  // a thread that ran nothing (descheduled for the pass) keeps no share, and wins blocks back by
  // taking them from the others' backs
  std::size_t at = 0;
  for (int t = 0; t < team; ++t) {
    first_[static_cast<std::size_t>(t)] = at;
    at += slots_[static_cast<std::size_t>(t)].ran;
  }
  first_[static_cast<std::size_t>(team)] = at;
}

}  // namespace dssi
