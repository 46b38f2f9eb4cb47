#!/bin/bash
# Two builds of dssi (or more) on one scene, alternating run by run so that all see the same
# machine load; prints each run's stepping rate and per-step phase times, then the medians and
# each build's ratio to the first (A). For measuring a change to the kernel against the build
# before it:
#   git worktree add /tmp/before HEAD~1 && (cd /tmp/before && cmake --workflow --preset release)
#   tools/bench.py --scenes-only /tmp/scenes            # the benchmark beds as dssi scenes
#   tools/ab.sh /tmp/before/build/release/dssi build/release/dssi /tmp/scenes/10k_friction.yaml 1 5
# ARGS adds to each run's arguments: ARGS="-t 2 --fixed-threads" keeps the thread tuner from
# running steps on 1 thread (each run's line says how many steps ran on each count).
#   tools/ab.sh A B C SCENE THREADS REPS    # three builds, interleaved A B C A B C ...
set -euo pipefail
if [ $# -lt 5 ]; then
  echo "usage: $0 EXE_A EXE_B [EXE_C ...] SCENE THREADS REPS" >&2
  exit 2
fi
args=("$@")
n=$#
scene=${args[n-3]} threads=${args[n-2]} reps=${args[n-1]}
exes=("${args[@]:0:n-3}")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$reps"); do
  for exe in "${exes[@]}"; do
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
      + f"\tsteps at threads {counts}\tin lanes {s.get('kernel', {}).get('lane_steps', 0)}")
PY
  done
done
python3 - "$out/rates" "${exes[@]}" <<'PY'
import statistics, sys
rates, phases = {}, {}
for line in open(sys.argv[1]):
    exe, rate, times = line.split("\t")[:3]
    rates.setdefault(exe, []).append(float(rate))
    words = times.split()  # "search 27 us forces 242 us update 78 us"
    for k in range(0, len(words), 3):
        phases.setdefault(exe, {}).setdefault(words[k], []).append(float(words[k + 1]))
exes = sys.argv[2:]
labels = [chr(ord("A") + k) for k in range(len(exes))]
med = [statistics.median(rates[e]) for e in exes]
for label, exe in zip(labels, exes):
    print(f"median phases {label}: " + " ".join(f"{k} {statistics.median(v):.0f} us" for k, v in phases[exe].items()))
print("medians (M particle-steps/s, every particle counted): "
      + ", ".join(f"{l} {m:.2f}" for l, m in zip(labels, med)) + ", "
      + ", ".join(f"{l} / A = {m / med[0]:.3f}" for l, m in zip(labels[1:], med[1:])))
PY
