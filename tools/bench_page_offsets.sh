#!/usr/bin/env bash
# Does it matter where in its page each array starts? A loop that updates 12 arrays from 12 others
# (w_k += r_k c: 24 streams of ELEMENTS doubles, as the leapfrog update streams a particle's
# arrays), with every array at one offset in its page (what glibc's mmap gives every block of
# 1 MiB or more) or each a cache line further in (engine/staggered_allocator.hpp), in one loop
# or split into two loops of 12 streams. The four variants interleaved, medians of REPS runs
# (each the best of 7 passes), in GB/s (24 bytes an element and array pair: two reads, a write).
#   tools/bench_page_offsets.sh [REPS] [ELEMENTS]      (default 5 runs, 1e6 elements: 192 MB)
set -euo pipefail
reps=${1:-5}
n=${2:-1000000}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/offsets.c" <<'C'
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#define P 12
int main(int argc, char** argv) {
  const long n = atol(argv[1]);
  const int split = atoi(argv[2]), stagger = atoi(argv[3]);
  double *w[P], *r[P];
  for (int k = 0; k < P; ++k) {
    /* aligned_alloc: each block page-aligned, then an offset of 0 or a line per array */
    char* a = aligned_alloc(4096, n * 8 + 8192);
    char* b = aligned_alloc(4096, n * 8 + 8192);
    if (!a || !b) return 1;
    w[k] = (double*)(a + (stagger ? 64 * (2 * k + 1) : 16));
    r[k] = (double*)(b + (stagger ? 64 * (2 * k + 2) : 16));
    for (long i = 0; i < n; ++i) w[k][i] = 1, r[k][i] = 2;
  }
  double best = 1e30;
  for (int pass = 0; pass < 7; ++pass) {
    const double t0 = omp_get_wtime();
    if (!split) {
      for (long i = 0; i < n; ++i) {
#pragma GCC unroll 12
        for (int k = 0; k < P; ++k) w[k][i] += r[k][i] * 1e-9;
      }
    } else {
      for (int half = 0; half < 2; ++half)
        for (long i = 0; i < n; ++i) {
#pragma GCC unroll 6
          for (int k = half * P / 2; k < (half + 1) * P / 2; ++k) w[k][i] += r[k][i] * 1e-9;
        }
    }
    const double t = omp_get_wtime() - t0;
    if (t < best) best = t;
  }
  double s = 0;
  for (int k = 0; k < P; ++k) s += w[k][n / 2];
  printf("%.2f\n", 24.0 * P * n / best / 1e9 + 0 * s);
  return 0;
}
C
gcc -O2 -fopenmp "$dir/offsets.c" -o "$dir/offsets"
for r in $(seq "$reps"); do
  for v in "0 0" "1 0" "0 1" "1 1"; do
    # shellcheck disable=SC2086
    echo "$v $(OMP_NUM_THREADS=1 "$dir/offsets" "$n" $v)" >>"$dir/rates"
  done
done
python3 - "$dir/rates" <<'PY'
import statistics, sys
rates = {}
for line in open(sys.argv[1]):
    split, stagger, gbs = line.split()
    rates.setdefault((split, stagger), []).append(float(gbs))
names = {("0", "0"): "one loop, one offset", ("1", "0"): "two loops, one offset",
         ("0", "1"): "one loop, staggered", ("1", "1"): "two loops, staggered"}
base = statistics.median(rates[("0", "0")])
for key, name in names.items():
    m = statistics.median(rates[key])
    print(f"{name:24s} {m:6.1f} GB/s  {m / base:4.1f}x   runs: " + " ".join(f"{v:.1f}" for v in rates[key]))
PY
