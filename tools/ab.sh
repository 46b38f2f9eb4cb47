#!/bin/bash
# Two builds of dssi on one scene, alternating run by run so that both see the same machine load;
# prints each run's stepping rate and per-step phase times, then the medians. For measuring a
# change to the kernel against the build before it:
#   git worktree add /tmp/before HEAD~1 && (cd /tmp/before && cmake --workflow --preset release)
#   tools/bench.py --scenes-only /tmp/scenes            # the benchmark beds as dssi scenes
#   tools/ab.sh /tmp/before/build/release/dssi build/release/dssi /tmp/scenes/10k_friction.yaml 1 5
set -euo pipefail
if [ $# -ne 5 ]; then
  echo "usage: $0 EXE_A EXE_B SCENE THREADS REPS" >&2
  exit 2
fi
a=$1 b=$2 scene=$3 threads=$4 reps=$5
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$reps"); do
  for exe in "$a" "$b"; do
    OMP_NUM_THREADS=$threads "$exe" run "$scene" -o "$out/run" >/dev/null 2>&1
    python3 - "$exe" "$out/run/summary.json" <<'PY' | tee -a "$out/rates"
import json, sys
s = json.load(open(sys.argv[2]))
ph = s["phase_time_s"]
steps = s["steps"]
rate = s["particles"] * steps / sum(ph.values()) / 1e6
print(f"{sys.argv[1]}\t{rate:.2f}\t" + " ".join(f"{k} {v / steps * 1e6:.0f} us" for k, v in ph.items()))
PY
  done
done
python3 - "$a" "$b" "$out/rates" <<'PY'
import statistics, sys
rates = {}
for line in open(sys.argv[3]):
    exe, rate, _ = line.split("\t")
    rates.setdefault(exe, []).append(float(rate))
ra, rb = statistics.median(rates[sys.argv[1]]), statistics.median(rates[sys.argv[2]])
print(f"medians (M particle-steps/s, every particle counted): A {ra:.2f}, B {rb:.2f}, B / A = {rb / ra:.3f}")
PY
