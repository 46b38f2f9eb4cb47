#!/usr/bin/env bash
# Where do the SIMD lanes pay? The settled benchmark bed (10,000 disks) with its skin widened, so
# that a smaller share of the listed pairs touches, run with the scalar kernel and with the lanes
# on every step (tools/ab.sh, one thread, REPS pairs interleaved): prints per skin the share of
# listed pairs touching at the start and the lanes' whole-step rate over the scalar kernel's.
# engine/pair_lanes.hpp's kLaneTouchingShare comes from this.
#   tools/bench_lane_share.sh [REPS=3] [PHYSICS=friction|frictionless] [LANES=avx2] [DSSI=build/release/dssi]
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
physics=${2:-friction}
lanes=${3:-avx2}
dssi=$(realpath "${4:-build/release/dssi}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 tools/bench.py --scenes-only "$work" --sizes 10k >/dev/null
for l in scalar "$lanes"; do
  printf '#!/bin/sh\nexec "%s" "$@" --lanes %s\n' "$dssi" "$l" >"$work/dssi_$l"
  chmod +x "$work/dssi_$l"
done
echo "| skin (m) | listed pairs | touching at the start | share | lanes / scalar, whole step |"
echo "|---|---|---|---|---|"
for skin in 0.002 0.007 0.010 0.012 0.016; do
  sed -e "s/skin: 0.002/skin: $skin/" -e "s/^steps: .*/steps: 2000/" "$work/10k_$physics.yaml" >"$work/bed.yaml"
  "$dssi" run "$work/bed.yaml" -o "$work/probe" -t 1 --fixed-threads --lanes scalar >/dev/null 2>&1
  listed=$(grep -o '[0-9]* contact pairs listed' "$work/probe/run.log" | cut -d' ' -f1)
  touching=$(sed -n 2p "$work/probe/series.csv" | cut -d, -f3)
  ratio=$(ARGS="-t 1 --fixed-threads" tools/ab.sh "$work/dssi_scalar" "$work/dssi_$lanes" "$work/bed.yaml" 1 "$reps" 2>&1 |
          sed -n 's/.*B \/ A = \([0-9.]*\).*/\1/p')
  python3 -c "print(f'| $skin | $listed | $touching | {$touching / $listed:.2f} | {$ratio:.2f}x |')"
done
