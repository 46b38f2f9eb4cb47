#!/bin/bash
# Two builds of dssi on one scene, alternating run by run so that both see the same machine load;
# prints each run's stepping rate and per-step phase times, then the medians. For measuring a
# change to the kernel against the build before it:
#   git worktree add /tmp/before HEAD~1 && (cd /tmp/before && cmake --workflow --preset release)
#   tools/bench.py --scenes-only /tmp/scenes            # the benchmark beds as dssi scenes
#   tools/ab.sh /tmp/before/build/release/dssi build/release/dssi /tmp/scenes/10k_friction.yaml 1 5
# ARGS adds to each run's arguments: ARGS="-t 2 --fixed-threads" keeps the thread tuner from
# running steps on 1 thread (each run's line says how many steps ran on each count).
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
    # shellcheck disable=SC2086
    OMP_NUM_THREADS=$threads "$exe" run "$scene" -o "$out/run" ${ARGS:-} >/dev/null 2>&1
    python3 - "$exe" "$out/run/summary.json" <<'PY' | tee -a "$out/rates"
import json, sys
s = json.load(open(sys.argv[2]))
ph = s["phase_time_s"]
steps = s["steps"]
rate = s["particles"] * steps / sum(ph.values()) / 1e6
# the thread tuner may run some steps on fewer threads than asked: say how many ran on each count
counts = ",".join(f"{k}:{v}" for k, v in sorted(s.get("steps_at_threads", {}).items()))
print(f"{sys.argv[1]}\t{rate:.2f}\t" + " ".join(f"{k} {v / steps * 1e6:.0f} us" for k, v in ph.items())
      + f"\tsteps at threads {counts}")
PY
  done
done
python3 - "$a" "$b" "$out/rates" <<'PY'
import statistics, sys
rates, phases = {}, {}
for line in open(sys.argv[3]):
    exe, rate, times, _ = line.split("\t")
    rates.setdefault(exe, []).append(float(rate))
    words = times.split()  # "search 27 us forces 242 us update 78 us"
    for k in range(0, len(words), 3):
        phases.setdefault(exe, {}).setdefault(words[k], []).append(float(words[k + 1]))
ra, rb = statistics.median(rates[sys.argv[1]]), statistics.median(rates[sys.argv[2]])
for label, exe in (("A", sys.argv[1]), ("B", sys.argv[2])):
    print(f"median phases {label}: " + " ".join(f"{k} {statistics.median(v):.0f} us" for k, v in phases[exe].items()))
print(f"medians (M particle-steps/s, every particle counted): A {ra:.2f}, B {rb:.2f}, B / A = {rb / ra:.3f}")
PY
