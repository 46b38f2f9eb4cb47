#!/usr/bin/env bash
# What does a periodic cell cost against the walled box a user would use instead? Prepares
# experiments/bench/lattice_periodic.yaml (20,000 disks squeezed by a periodic cell's servo,
# saved), then runs three variants from that state for 2,000 steps: the sample in a box of four
# flat walls placed against its outer disks (the open kernels and the wall pass), the cell held
# at its size, and the cell under its servo. Alternates the variants so that machine noise hits
# them alike; prints the median particle-steps per second of each, its contacts, and the ratios
# to the walled box.
#   tools/bench_periodic.sh [repeats=5] [threads=2]
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
threads=${2:-2}
dssi=./build/release/dssi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$dssi" run experiments/bench/lattice_periodic.yaml -o "$work/prep" -t "$threads" --fixed-threads >/dev/null 2>&1
# the walled variant's state: the same disks with the cell section emptied (and counted so), and
# walls on its extent
python3 - "$work/prep/state.csv" "$work/open_state.csv" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
head, cell = text.split("\ncell\n")
columns = cell.split("\n")[0]
head = re.sub(r" cell \d+", " cell 0", head, count=1)
open(sys.argv[2], "w").write(head + "\ncell\n" + columns + "\nend\n")
PY
walls=$(python3 - "$work/open_state.csv" <<'PY'
import sys
rows = [l.split(",") for l in open(sys.argv[1]).read().split("\nparticles\n")[1].split("\ncontacts\n")[0].splitlines()[1:]]
x = [float(r[3]) for r in rows]; y = [float(r[4]) for r in rows]; rad = [float(r[9]) for r in rows]
lo_x = min(a - r for a, r in zip(x, rad)); hi_x = max(a + r for a, r in zip(x, rad))
lo_y = min(a - r for a, r in zip(y, rad)); hi_y = max(a + r for a, r in zip(y, rad))
print(f"walls:\n  - {{name: left, material: soil, plane: {{point: [{lo_x!r}, 0], normal: [1, 0]}}}}")
print(f"  - {{name: right, material: soil, plane: {{point: [{hi_x!r}, 0], normal: [-1, 0]}}}}")
print(f"  - {{name: floor, material: soil, plane: {{point: [0, {lo_y!r}], normal: [0, 1]}}}}")
print(f"  - {{name: lid, material: soil, plane: {{point: [0, {hi_y!r}], normal: [0, -1]}}}}")
PY
)
head_of() {  # a scene of 2,000 steps from state file $1
  printf 'dt: 1.0e-5\nsteps: 2000\nsearch: {skin: 0.002}\n'
  sed -n '/^materials:/,/^  soil:/p' experiments/bench/lattice_periodic.yaml
  printf 'particles:\n  - state: {file: %s}\nrecord: {every: 0.01, quantities: [contacts]}\n' "$1"
}
{ head_of open_state.csv; echo "$walls"; } >"$work/open.yaml"
{ head_of prep/state.csv; printf 'periodic:\n  x: {}\n  y: {}\n'; } >"$work/fixed.yaml"
{ head_of prep/state.csv; printf 'periodic:\n  x: {stress: 2.0e3, max_strain_rate: 0.5}\n  y: {stress: 2.0e3, max_strain_rate: 0.5}\n'; } >"$work/servo.yaml"
for r in $(seq 1 "$reps"); do
  for variant in open fixed servo; do
    "$dssi" run "$work/$variant.yaml" -o "$work/out" -t "$threads" --fixed-threads >/dev/null 2>&1
    rate=$(python3 -c "import json;print(json.load(open('$work/out/summary.json'))['particle_steps_per_second'])")
    contacts=$(tail -1 "$work/out/series.csv" | cut -d, -f2)
    echo "$variant $rate $contacts" >>"$work/rates"
  done
done
python3 - "$work/rates" "$threads" <<'PY'
import statistics, sys
rates, contacts = {}, {}
for line in open(sys.argv[1]):
    variant, rate, c = line.split()
    rates.setdefault(variant, []).append(float(rate))
    contacts[variant] = c
med = {k: statistics.median(v) for k, v in rates.items()}
print(f"threads={sys.argv[2]}, runs per variant={len(rates['open'])}; median M particle-steps/s")
names = {"open": "walled box", "fixed": "fixed cell", "servo": "servo cell"}
for v in ("open", "fixed", "servo"):
    print(f"  {names[v]:10s} {med[v]/1e6:7.2f}   {med[v]/med['open']:.2f}x of the walled box   contacts at the end {contacts[v]}")
PY
