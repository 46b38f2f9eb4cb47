#!/usr/bin/env bash
# Do the SIMD lanes pay? Runs the benchmark bed (experiments/bench/bed.yaml) with full physics,
# friction only and frictionless, its contact kernel in each lane width this CPU has and in the
# scalar kernel, the variants interleaved within each repetition so that machine noise hits them
# alike. Prints medians of the force pass's time and of the stepping rate, and their ratios to
# the scalar kernel's (the outputs are the same bits in every variant: tests/test_pair_lanes.cpp).
#   tools/bench_lanes.sh [repeats=5] [threads=1] [dssi=build/release/dssi]
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
threads=${2:-1}
dssi=${3:-./build/release/dssi}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp experiments/bench/bed.yaml "$work/full.yaml"
sed -e 's/mu_r: 0.1, rolling: constant/mu_r: 0/' experiments/bench/bed.yaml >"$work/friction.yaml"
sed -e 's/mu_t: 0.4, mu_r: 0.1, rolling: constant/mu_t: 0, mu_r: 0/' experiments/bench/bed.yaml >"$work/frictionless.yaml"
lanes="scalar"
# a one-step run per width: refused where the CPU lacks it
sed -e 's/^steps: .*/steps: 1/' "$work/full.yaml" >"$work/probe.yaml"
for l in sse2 avx2 avx512; do
  "$dssi" run "$work/probe.yaml" -o "$work/probe" --lanes "$l" >/dev/null 2>&1 && lanes="$lanes $l"
done
for r in $(seq 1 "$reps"); do
  for scene in full friction frictionless; do
    for l in $lanes; do
      "$dssi" run "$work/$scene.yaml" -o "$work/out" -t "$threads" --fixed-threads --lanes "$l" >/dev/null 2>&1
      python3 -c "import json;d=json.load(open('$work/out/summary.json'));assert d['kernel']['lanes']=='$l';print('$scene $l', d['forces_time_s'], d['particle_steps_per_second'])" >>"$work/rates"
    done
  done
done
python3 - "$work/rates" "$threads" "$reps" <<'PY'
import statistics, sys
forces, rates = {}, {}
for line in open(sys.argv[1]):
    scene, lanes, f, rate = line.split()
    forces.setdefault((scene, lanes), []).append(float(f))
    rates.setdefault((scene, lanes), []).append(float(rate))
print(f"threads={sys.argv[2]}, {sys.argv[3]} runs per variant; medians")
print("| physics | lanes | force pass (s) | scalar/lanes, force pass | M particle-steps/s | lanes/scalar, rate |")
print("|---|---|---|---|---|---|")
for (scene, lanes) in forces:
    f = statistics.median(forces[(scene, lanes)]); f0 = statistics.median(forces[(scene, "scalar")])
    r = statistics.median(rates[(scene, lanes)]); r0 = statistics.median(rates[(scene, "scalar")])
    print(f"| {scene} | {lanes} | {f:.3f} | {f0 / f:.2f}x | {r / 1e6:.2f} | {r / r0:.2f}x |")
PY
