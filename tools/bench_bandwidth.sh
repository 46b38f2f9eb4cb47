#!/usr/bin/env bash
# This machine's memory bandwidth on 1 and 2 threads: a STREAM-like triad (a = b + 3 c) over
# three arrays far larger than the caches, the two counts interleaved, medians of REPS runs
# (each run the best of 7 passes). For telling whether a large bed's step is bound by memory:
# a kernel that moves bytes at a rate near these scales with threads only as far as they do.
#   tools/bench_bandwidth.sh [REPS] [ELEMENTS]      (default 5 runs, 4e7 elements: 960 MB)
set -euo pipefail
reps=${1:-5}
n=${2:-40000000}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/triad.c" <<'C'
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
int main(int argc, char** argv) {
  const long n = atol(argv[1]);
  double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b), *c = malloc(n * sizeof *c);
  if (!a || !b || !c) return 1;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) a[i] = 0, b[i] = 1, c[i] = 2;  /* each thread first-touches its part */
  double best = 1e30;
  for (int pass = 0; pass < 7; ++pass) {
    const double t0 = omp_get_wtime();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    const double t = omp_get_wtime() - t0;
    if (t < best) best = t;
  }
  /* read b and c, write a with its line fill: 32 bytes an element */
  printf("%.3f\n", 32.0 * n / best / 1e9 + 0 * a[n / 2]);
  return 0;
}
C
gcc -O2 -fopenmp "$dir/triad.c" -o "$dir/triad"
for r in $(seq "$reps"); do
  for t in 1 2; do echo "$t $(OMP_NUM_THREADS=$t "$dir/triad" "$n")" >>"$dir/rates"; done
done
python3 - "$dir/rates" <<'PY'
import statistics, sys
rates = {1: [], 2: []}
for line in open(sys.argv[1]):
    t, gbs = line.split()
    rates[int(t)].append(float(gbs))
one, two = statistics.median(rates[1]), statistics.median(rates[2])
print(f"triad bandwidth, medians of {len(rates[1])} interleaved runs: 1 thread {one:.1f} GB/s, 2 threads {two:.1f} GB/s, 2/1 = {two / one:.2f}x")
print("  each run (1 thread | 2 threads):", " ".join(f"{a:.1f}|{b:.1f}" for a, b in zip(rates[1], rates[2])))
PY
