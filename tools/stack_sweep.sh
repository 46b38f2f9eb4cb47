#!/bin/bash
# How much one build's phase times depend on where its stack starts. Each run has address space
# randomisation turned off (setarch -R: otherwise the kernel moves the stack by a random multiple
# of 16 bytes each run), and an environment variable of PAD bytes moves the initial stack (the
# environment sits above it), so any hot data kept on the stack moves against the heap's particle
# arrays modulo 4 KB. Prints, per padding, the medians of REPS runs (paddings interleaved within
# each repetition), then the spread over paddings:
#   tools/stack_sweep.sh build/release/dssi /tmp/scenes/10k_frictionless.yaml 3
# KEEP=FILE keeps each run's line (padding, forces and update in us per step): compare the spread
# over paddings with the spread of one padding's repeats. At 11dd07f they were the same size, so
# the stack's position did not show (docs/performance.md, "Retracted").
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 EXE SCENE REPS" >&2
  exit 2
fi
exe=$1 scene=$2 reps=$3
out=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] && cp "$out/times" "$KEEP"; rm -rf "$out"' EXIT
for r in $(seq "$reps"); do
  for pad in $(seq 0 256 3840); do
    PAD=$(head -c "$pad" /dev/zero | tr '\0' x) setarch -R "$exe" run "$scene" -o "$out/run" -t 1 --fixed-threads \
      >/dev/null 2>&1
    python3 - "$pad" "$out/run/summary.json" >>"$out/times" <<'PY'
import json, sys
s = json.load(open(sys.argv[2]))
ph, steps = s["phase_time_s"], s["steps"]
print(sys.argv[1], ph["forces"] / steps * 1e6, ph["update"] / steps * 1e6)
PY
  done
done
python3 - "$out/times" <<'PY'
import statistics, sys
by = {}
for line in open(sys.argv[1]):
    pad, f, u = line.split()
    by.setdefault(int(pad), []).append((float(f), float(u)))
print("padding (bytes)\tforces (us)\tupdate (us)")
med = {}
for pad, runs in sorted(by.items()):
    med[pad] = (statistics.median(r[0] for r in runs), statistics.median(r[1] for r in runs))
    print(f"{pad}\t{med[pad][0]:.0f}\t{med[pad][1]:.0f}")
for k, name in ((0, "forces"), (1, "update")):
    vals = [m[k] for m in med.values()]
    print(f"{name}: {min(vals):.0f}-{max(vals):.0f} us over paddings (max/min {max(vals) / min(vals):.3f})")
PY
