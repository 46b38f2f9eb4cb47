#!/usr/bin/env bash
# What does the energy ledger cost? Runs the README's footing example (1,850 disks: friction,
# constant rolling, bonds, gravity, a load) cut to 10,000 steps, as it is and with the ledger's
# columns recorded (which turns the ledger on), alternating the two so that machine noise hits
# them alike; prints the median particle-steps per second of each and their ratio.
#   tools/bench_energy.sh [repeats=5] [threads=2]
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
threads=${2:-2}
dssi=./build/release/dssi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e 's/^duration: .*/duration: 0.2/' -e '/^vtk:/d' experiments/examples/footing.yaml >"$work/plain.yaml"
sed -e 's/quantities: \[kinetic_energy,/quantities: [energy.kinetic, energy.elastic, energy.dissipated, energy.work, energy.total, kinetic_energy,/' \
  "$work/plain.yaml" >"$work/ledger.yaml"
grep -q energy.total "$work/ledger.yaml"
for r in $(seq 1 "$reps"); do
  for variant in plain ledger; do
    "$dssi" run "$work/$variant.yaml" -o "$work/out" -t "$threads" --fixed-threads >/dev/null 2>&1
    rate=$(python3 -c "import json;print(json.load(open('$work/out/summary.json'))['particle_steps_per_second'])")
    echo "$variant $rate" >>"$work/rates"
  done
done
python3 - "$work/rates" "$threads" <<'PY'
import statistics, sys
rates = {}
for line in open(sys.argv[1]):
    variant, rate = line.split()
    rates.setdefault(variant, []).append(float(rate))
med = {k: statistics.median(v) for k, v in rates.items()}
print(f"threads={sys.argv[2]}, runs per variant={len(rates['plain'])}; median M particle-steps/s")
print(f"  without the ledger {med['plain']/1e6:7.2f}")
print(f"  with the ledger    {med['ledger']/1e6:7.2f}   {med['ledger']/med['plain']:.2f}x")
PY
