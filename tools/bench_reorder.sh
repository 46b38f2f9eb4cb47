#!/usr/bin/env bash
# What sorting again mid-run buys a flow (Scene::reorder_every, engine/world.cpp): the column
# collapse of experiments/bench/collapse.yaml at search.reorder_every 0 (never), 100, 1000 and
# 10000 steps, the variants alternating within each repetition so that machine noise hits them
# alike, with the core round trip before each run (tools/core_round_trip.c: near or far vCPUs).
# Prints each run's particle-steps per second (stepping time), the share of listed pairs that
# cross force-pass blocks at the end, the sorts and the phases (us a step).
#   tools/bench_reorder.sh [repeats=3] [threads=2] [duration=2.0]   # DSSI=path/to/dssi for another build
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
threads=${2:-2}
duration=${3:-2.0}
dssi=${DSSI:-./build/release/dssi}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc -O2 -pthread tools/core_round_trip.c -o "$work/round_trip"
for every in 0 100 1000 10000; do
  sed "s/duration: 2.0/duration: $duration/; s/search: {skin: 0.002}/search: {skin: 0.002, reorder_every: $every}/" \
    experiments/bench/collapse.yaml > "$work/every_$every.yaml"
  grep -q "reorder_every: $every" "$work/every_$every.yaml"
done
for r in $(seq 1 "$reps"); do
  for every in 0 100 1000 10000; do
    rt=$("$work/round_trip")
    OMP_NUM_THREADS=$threads "$dssi" run "$work/every_$every.yaml" -o "$work/out" -t "$threads" --fixed-threads >/dev/null 2>&1
    python3 - "$work/out/summary.json" "$every" "$rt" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); n = s['steps']
phases = ' '.join(f"{k} {v / n * 1e6:.1f}" for k, v in s['phase_time_s'].items())
print(f"reorder_every {sys.argv[2]:>5}  round trip {float(sys.argv[3]):6.1f} ns  {s['particle_steps_per_second'] / 1e6:6.2f} M/s  "
      f"crossing {s['cross_block_pairs'] / s['listed_pairs']:.3f}  builds {s['contact_list_builds']}  sorts {s['reorders']}  {phases}")
PY
  done
done
