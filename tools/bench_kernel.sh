#!/usr/bin/env bash
# Does selecting the contact physics at compile time pay? Runs the benchmark bed with and without
# friction and rolling resistance, each with the kernel specialised for the scene and with the
# generic kernel (every slot compiled in, zero parameters switched at run time), alternating the
# variants so that machine noise hits them alike. Prints the median particle-steps per second of
# each and the ratios.
#   tools/bench_kernel.sh [repeats=5] [threads=2]
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
threads=${2:-2}
dssi=./build/release/dssi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e 's/mu_t: 0.4, mu_r: 0.1, rolling: constant/mu_t: 0, mu_r: 0/' experiments/bench/bed.yaml >"$work/frictionless.yaml"
cp experiments/bench/bed.yaml "$work/full.yaml"
for r in $(seq 1 "$reps"); do
  for scene in full frictionless; do
    for kernel in specialised generic; do
      flag=""; [ "$kernel" = generic ] && flag=--generic-kernel
      "$dssi" run "$work/$scene.yaml" -o "$work/out" -t "$threads" --fixed-threads $flag >/dev/null 2>&1
      rate=$(python3 -c "import json;print(json.load(open('$work/out/summary.json'))['particle_steps_per_second'])")
      echo "$scene $kernel $rate" >>"$work/rates"
    done
  done
done
python3 - "$work/rates" "$threads" <<'PY'
import statistics, sys
rates = {}
for line in open(sys.argv[1]):
    scene, kernel, rate = line.split()
    rates.setdefault((scene, kernel), []).append(float(rate))
med = {k: statistics.median(v) for k, v in rates.items()}
print(f"threads={sys.argv[2]}, runs per variant={len(next(iter(rates.values())))}; median M particle-steps/s")
for scene in ("full", "frictionless"):
    s, g = med[(scene, "specialised")], med[(scene, "generic")]
    print(f"  {scene:13s} specialised {s/1e6:7.2f}   generic {g/1e6:7.2f}   specialised/generic {s/g:.2f}x")
print(f"  frictionless/full (specialised): {med[('frictionless','specialised')]/med[('full','specialised')]:.2f}x")
PY
