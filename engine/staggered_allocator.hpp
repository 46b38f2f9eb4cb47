#pragma once
// The allocator of the particle arrays: each array starts at its own offset within a 4 KiB page.
//
// Why: glibc maps every block of 1 MiB or more on pages of its own (runner/main.cpp fixes that
// threshold), so at 10^6 disks every particle array started 16 bytes into a page. A loop over
// particles then touches x[i], y[i], vx[i], ... at addresses that differ by multiples of 4096:
// one set of the 8-way L1 cache for a dozen or more lines, and loads the CPU takes for aliases
// of earlier stores ("4K aliasing"). The friction bed's update at 10^6 disks took 11.0 ms a step
// so, 7.8 with the arrays apart, and a loop over 24 arrays ran 7.6x faster staggered
// (tools/bench_page_offsets.sh; docs/performance.md, "SIMD lanes where they pay, and the
// particle arrays apart in the page").
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

namespace dssi {

namespace stagger {
// Arrays start 64, 128, ... 3,072 bytes into a page, one after another: 48 of the 64 L1 sets.
inline constexpr std::size_t kLine = 64, kSlots = 48, kPage = 4096;
inline std::size_t next_offset() {
  static std::atomic<std::size_t> count{0};
  return kLine * (1 + count.fetch_add(1, std::memory_order_relaxed) % kSlots);
}
}  // namespace stagger

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  StaggeredAllocator() = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) noexcept {}

  // The array starts at the next offset within its page whatever the block's own address (a
  // block from the heap lies anywhere, one mapped on its own at a page's start), with the pad
  // before it, at least a line, stored in front of it for deallocate.
  T* allocate(std::size_t n) {
    constexpr auto kMaxBytes = static_cast<std::size_t>(std::numeric_limits<std::ptrdiff_t>::max());
    if (n > (kMaxBytes - stagger::kPage) / sizeof(T)) throw std::bad_array_new_length();
    auto* base = static_cast<unsigned char*>(::operator new(n * sizeof(T) + stagger::kPage, std::align_val_t{stagger::kLine}));
    std::size_t pad = (stagger::next_offset() - reinterpret_cast<std::uintptr_t>(base)) % stagger::kPage;
    if (pad == 0) pad = stagger::kPage;  // (both are multiples of a line: pad is 0 or >= 64)
    unsigned char* data = base + pad;
    reinterpret_cast<std::size_t*>(data)[-1] = pad;
    return reinterpret_cast<T*>(data);
  }
  void deallocate(T* p, std::size_t) noexcept {
    auto* data = reinterpret_cast<unsigned char*>(p);
    ::operator delete(data - reinterpret_cast<std::size_t*>(data)[-1], std::align_val_t{stagger::kLine});
  }
  friend bool operator==(const StaggeredAllocator&, const StaggeredAllocator&) { return true; }
};

// An array of the hot particle state.
template <class T>
using ParticleArray = std::vector<T, StaggeredAllocator<T>>;

}  // namespace dssi
