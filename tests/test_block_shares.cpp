// The force pass's and the update's blocks shared out over threads with taking from others
// (engine/block_shares.hpp): every block runs once, a slow thread's blocks go to the others, and
// the next pass's shares follow what each thread ran.
#include <doctest/doctest.h>
#include <omp.h>

#include <atomic>
#include <vector>

#include "engine/block_shares.hpp"

using namespace dssi;

TEST_CASE("block shares run every block exactly once on 2 to 5 threads over repeated passes") {
  for (int threads = 2; threads <= 5; ++threads) {
    for (std::size_t count : {1u, 2u, 7u, 41u, 300u}) {
      BlockShares shares;
      for (int pass = 0; pass < 6; ++pass) {
        std::vector<std::atomic<int>> runs(count);
        shares.run(count, threads, /*follow=*/pass % 2 == 0, [&](std::size_t b) { runs[b].fetch_add(1); });
        int wrong = 0;
        for (auto& r : runs) wrong += r.load() != 1;
        CHECK_MESSAGE(wrong == 0, threads, " threads, ", count, " blocks, pass ", pass);
        std::size_t ran = 0;
        for (int t = 0; t < threads; ++t) ran += shares.ran(t);
        CHECK(ran == count);
      }
    }
  }
}

TEST_CASE("a stalled thread's blocks are taken by the other and the next shares follow") {
  // thread 0 holds its first block until every other block has run: whatever its share, thread 1
  // must take the rest, from the tail of thread 0's share, and the two ranges stay contiguous
  const std::size_t count = 40;
  BlockShares shares;
  std::atomic<std::size_t> done{0};
  std::atomic<int> team{0};
  std::vector<int> ran_on(count, -1);
  shares.run(count, 2, /*follow=*/true, [&](std::size_t b) {
    const int t = omp_get_thread_num();
    team.store(omp_get_num_threads());
    if (t == 0 && omp_get_num_threads() == 2) {
      // a deadline, so that a scheduler that never takes from others fails instead of hanging
      const double give_up = omp_get_wtime() + 5.0;
      while (done.load() != count - 1 && omp_get_wtime() < give_up) {
      }
    }
    ran_on[b] = t;
    done.fetch_add(1);
  });
  if (team.load() < 2) {
    MESSAGE("OpenMP gave one thread: nothing to share");
    return;
  }
  // thread 0 ran block 0 at most (nothing, if thread 1 came first and took it), thread 1 the rest
  CHECK(shares.ran(0) <= 1);
  CHECK(shares.ran(0) + shares.ran(1) == count);
  if (shares.ran(0) == 1) CHECK(ran_on[0] == 0);  // thread 0's head is the front
  for (std::size_t b = 1; b < count; ++b) CHECK(ran_on[b] == 1);
  // the next pass starts from what each ran
  CHECK(shares.first(0) == 0);
  CHECK(shares.first(1) == shares.ran(0));
  CHECK(shares.first(2) == count);

  // a pass that does not follow keeps the shares, and still runs every block once
  const std::size_t split = shares.first(1);
  std::vector<int> again(count, 0);
  shares.run(count, 2, /*follow=*/false, [&](std::size_t b) { ++again[b]; });
  CHECK(shares.first(1) == split);
  for (int n : again) CHECK(n == 1);
}
