#!/usr/bin/env python3
"""tools/bench.py's 2-thread rows split by the host's state, from the runs' own round trips.

    tools/bench_by_state.py out/bench/bench.json

bench.json keeps every run's rate beside the core round trips measured just before and after it
(tools/core_round_trip.c). A 2-thread run is near when both are under 250 ns, far when both are
at or over, and left out when they disagree. For each 2-thread row and state it prints the
repetitions' medians: dssi against LAMMPS's 2 ranks (both runs of the repetition in that state),
and dssi's 2 threads against its 1 thread of the same repetition, which does not depend on the
state (docs/performance.md, "The 2-thread noise is the host's core-to-core latency").
"""
import importlib.util
import json
import os
import statistics
import sys

spec = importlib.util.spec_from_file_location("bench", os.path.join(os.path.dirname(os.path.abspath(__file__)), "bench.py"))
bench = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench)
state = bench.round_trip_state  # a run is near or far by bench.py's own line; "mixed" is left out


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    rows = json.load(open(sys.argv[1]))
    one = {(r["size"], r["physics"]): r for r in rows if r["threads"] == 1}
    print("| disks | physics | state | reps | dssi 2 threads (M) | dssi / LAMMPS, 2 | 2 threads / 1 |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        if r["threads"] == 1 or "dssi_pss_runs" not in r:
            continue
        base = one.get((r["size"], r["physics"]))
        for want in ("near", "far"):
            reps = [k for k, t in enumerate(r["dssi_round_trip_ns"]) if state(t) == want]
            if not reps:
                continue
            rate = statistics.median(r["dssi_pss_runs"][k] for k in reps) / 1e6
            lam = [k for k in reps if "lammps_pss_runs" in r and state(r["lammps_round_trip_ns"][k]) == want]
            ratio = (f"{statistics.median(r['dssi_pss_runs'][k] / r['lammps_pss_runs'][k] for k in lam):.2f}x ({len(lam)})"
                     if lam else "-")
            speedup = (f"{statistics.median(r['dssi_pss_runs'][k] / base['dssi_pss_runs'][k] for k in reps):.2f}"
                       if base and "dssi_pss_runs" in base else "-")
            print(f"| {r['particles']} | {r['physics']} | {want} | {len(reps)} | {rate:.2f} | {ratio} | {speedup} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
