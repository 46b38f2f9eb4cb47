#!/usr/bin/env bash
# Two threads against one, on an idle machine and beside one competing CPU-bound process (a
# shell busy loop, started before each run and killed after it), for one or more builds, every
# case interleaved within each repetition so that the machine's noise falls on all alike.
# Prints the median stepping rate of each case and the 2-thread / 1-thread ratios. Issue 14's
# target: beside the competitor, 2 threads never slower than 1; idle, a speed-up >= 1.85.
#   tools/bench.py --scenes-only /tmp/scenes
#   tools/bench_contention.sh /tmp/scenes/10k_friction.yaml 5 build/release/dssi [other/dssi ...]
# WAIT_POLICIES="default passive spin=10000" also runs each case with OMP_WAIT_POLICY=PASSIVE
# and with GOMP_SPINCOUNT=10000 (libgomp's spins before a waiting thread sleeps).
set -euo pipefail
scene=$1
reps=$2
shift 2
exes=("$@")
[ ${#exes[@]} -gt 0 ] || exes=(build/release/dssi)
policies=${WAIT_POLICIES:-default}
out=$(mktemp -d)
hog=
trap 'rm -rf "$out"; [ -n "$hog" ] && kill "$hog" 2>/dev/null || true' EXIT
for r in $(seq "$reps"); do
  for load in idle busy; do
    if [ "$load" = busy ]; then
      sh -c 'while :; do :; done' &
      hog=$!
    fi
    for e in "${!exes[@]}"; do
      for policy in $policies; do
        for threads in 1 2; do
          unset OMP_WAIT_POLICY GOMP_SPINCOUNT
          case $policy in
            passive) export OMP_WAIT_POLICY=PASSIVE ;;
            spin=*) export GOMP_SPINCOUNT=${policy#spin=} ;;
          esac
          OMP_NUM_THREADS=$threads "${exes[$e]}" run "$scene" -o "$out/run" -t "$threads" >/dev/null 2>&1
          python3 -c "
import json; s = json.load(open('$out/run/summary.json'))
work = s['particles'] * s['steps'] / 1e6
print('$e', '$policy', '$load', $threads, work / sum(s['phase_time_s'].values()), work / s['wall_time_s'])" >>"$out/rates"
        done
      done
    done
    if [ -n "$hog" ]; then kill "$hog"; wait "$hog" 2>/dev/null || true; hog=; fi
  done
done
python3 - "$out/rates" "${exes[@]}" <<'PY'
import statistics, sys
rates = {}
for line in open(sys.argv[1]):
    e, policy, load, threads, stepping, wall = line.split()
    rates.setdefault((int(e), policy, load, int(threads)), []).append((float(stepping), float(wall)))
# the stepping time leaves out what the run does between steps (output, the thread tuner's
# looks at the machine), the wall time from the first step to the end does not
print("median M particle-steps/s over", len(next(iter(rates.values()))), "interleaved runs: stepping time | wall time")
for (e, policy, load, threads) in sorted(k for k in rates if k[3] == 1):
    line = f"  {sys.argv[2 + e]}  wait {policy:11s} {load:4s}"
    for col, name in ((0, "stepping"), (1, "wall")):
        one = statistics.median(r[col] for r in rates[(e, policy, load, 1)])
        two = statistics.median(r[col] for r in rates[(e, policy, load, 2)])
        line += f"  | 1 thread {one:6.2f}  2 threads {two:6.2f}  2/1 = {two / one:.2f}x"
    print(line)
PY
