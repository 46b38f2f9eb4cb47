#!/usr/bin/env bash
# The runner's overhead per job against the jobs' own stepping (issue 14, part 4): a matrix of
# JOBS jobs of 100 disks and 1,000 steps each (a random packing settling in a box of flat walls,
# one seed per job), run with `dssi matrix run`. Prints the matrix's wall time, the jobs' summed
# stepping time (their phase times) and wall time (summary.json's, from the lock to the end),
# and the overhead per job: wall x jobs at once, less stepping, over the jobs.
#   tools/bench_small_jobs.sh [jobs=100] [dssi=build/release/dssi]
set -euo pipefail
jobs=${1:-100}
dssi=$(realpath "${2:-build/release/dssi}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/s.yaml" <<'YAML'
dt: 2.0e-5
steps: 1000
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4}
particles:
  - random: {material: sand, lower: [0.002, 0.002], upper: [0.098, 0.2], count: 100, diameter: [0.006, 0.009], seed: 1}
walls:
  - {name: floor, material: sand, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: sand, plane: {point: [0, 0], normal: [1, 0]}}
  - {name: right, material: sand, plane: {point: [0.1, 0], normal: [-1, 0]}}
record: {every: 1.0e-3, quantities: [kinetic_energy]}
YAML
printf 'name: small\nscene: s.yaml\naxes:\n  seed: {path: "particles[0].random.seed", range: {from: 1, to: %d, step: 1}}\n' "$jobs" >"$work/m.yaml"
start=$(date +%s.%N)
"$dssi" matrix run "$work/m.yaml" -o "$work/out" >/dev/null 2>&1
end=$(date +%s.%N)
python3 - "$work/out" "$start" "$end" "$(nproc)" <<'PY'
import json, os, sys
out, start, end, cores = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
stepping = wall = 0.0
n = 0
for j in os.listdir(os.path.join(out, "jobs")):
    s = json.load(open(os.path.join(out, "jobs", j, "summary.json")))
    stepping += sum(s["phase_time_s"].values())
    wall += s["wall_time_s"]
    n += 1
elapsed = end - start
print(f"{n} jobs on {cores} cores: matrix wall {elapsed:.2f} s")
print(f"  per job: stepping {stepping / n * 1e3:.2f} ms, run wall (lock to end) {wall / n * 1e3:.2f} ms, "
      f"everything else (process start, scene reading, planning, collecting) {(elapsed * cores - stepping) / n * 1e3:.2f} ms")
PY
