#!/usr/bin/env bash
# Does the 2-thread rate follow the host's core-to-core latency? Every INTERVAL seconds, for
# SAMPLES samples: the core round trip (tools/core_round_trip.c), a 2-thread run of SCENE, the
# round trip again, a 1-thread run; one line a sample on stdout:
#   time  rt_before rt_after  search forces update (us a step, 2 threads)  rate_2t  rate_1t
# then the medians by state (near: both round trips under 250 ns; far: both over; mixed: left
# out). PAUSE_PGID=N stops that process group during each sample (a long job running beside,
# such as tools/reproduce.py) and continues it after.
#   tools/watch_round_trip.sh SCENE [SAMPLES] [INTERVAL] [DSSI]      (default 30, 60 s, the build)
set -euo pipefail
scene=$1
samples=${2:-30}
interval=${3:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
dssi=${4:-$root/build/release/dssi}
dir=$(mktemp -d)
trap 'rm -rf "$dir"; [ -n "${PAUSE_PGID:-}" ] && kill -CONT -"$PAUSE_PGID" 2>/dev/null || true' EXIT
cc -O2 -pthread "$root/tools/core_round_trip.c" -o "$dir/rt"
rate() {  # the run's stepping rate, and with "phases" its phases in us a step
  python3 - "$1/summary.json" "${2:-}" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
ph, n = s["phase_time_s"], s["steps"]
out = [f"{s['particles'] * n / sum(ph.values()) / 1e6:.2f}"]
if sys.argv[2] == "phases":
    out = [f"{ph[k] / n * 1e6:.1f}" for k in ("search", "forces", "update")] + out
print(" ".join(out))
PY
}
for k in $(seq "$samples"); do
  [ -n "${PAUSE_PGID:-}" ] && kill -STOP -"$PAUSE_PGID" && sleep 0.3
  before=$("$dir/rt")
  OMP_NUM_THREADS=2 "$dssi" run "$scene" -o "$dir/t2" -t 2 --fixed-threads >/dev/null 2>&1
  after=$("$dir/rt")
  OMP_NUM_THREADS=1 "$dssi" run "$scene" -o "$dir/t1" -t 1 >/dev/null 2>&1
  [ -n "${PAUSE_PGID:-}" ] && kill -CONT -"$PAUSE_PGID"
  echo "$(date +%H:%M:%S) $before $after $(rate "$dir/t2" phases) $(rate "$dir/t1")" | tee -a "$dir/samples"
  [ "$k" -lt "$samples" ] && sleep "$interval"
done
python3 - "$dir/samples" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
for state, keep in (("near", lambda a, b: a < 250 and b < 250), ("far", lambda a, b: a >= 250 and b >= 250)):
    sel = [r for r in rows if keep(float(r[1]), float(r[2]))]
    if not sel:
        continue
    med = lambda i: statistics.median(float(r[i]) for r in sel)
    print(f"{state}: {len(sel)} samples, round trip {med(1):.0f} ns; 2 threads: forces {med(4):.0f} us, "
          f"update {med(5):.0f} us, {med(6):.2f} M; 1 thread {med(7):.2f} M; 2/1 {statistics.median(float(r[6]) / float(r[7]) for r in sel):.2f}")
PY
