#!/usr/bin/env python3
"""Does a LAMMPS run slow the dssi run after it? tools/bench.py runs the engines back to back;
this runs dssi's 2-thread friction bed (10,000 disks) right after a 1-rank LAMMPS run, after one
and a 3 s pause, and after a 1-thread dssi run, REPS times each, and prints the medians.

    tools/bench_after_lammps.py [DSSI=build/release/dssi] [REPS=3]
"""
import importlib.util
import os
import shutil
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("bench", os.path.join(HERE, "bench.py"))
bench = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench)

exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "build", "release", "dssi")
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
work = tempfile.mkdtemp(prefix="dssi_after_lammps_")
try:
    csv = os.path.join(HERE, "..", "experiments", "bench", "settled_10k.csv")
    data = os.path.join(work, "bed_10k.data")
    bench.lammps_data(csv, 1, data)
    scene = os.path.join(work, "friction.yaml")
    with open(scene, "w") as f:
        f.write(bench.dssi_scene(1, "friction", bench.STEPS["10k"], csv))
    out = os.path.join(work, "run")

    def lammps():
        bench.run_lammps(data, "friction", bench.STEPS["10k"], 1, work)

    def dssi(threads):
        return bench.run_dssi(exe, scene, out, threads, 10000)

    runs = {"after a LAMMPS run": [], "after one and a 3 s pause": [], "after a 1-thread dssi run": []}
    for _ in range(reps):
        lammps()
        runs["after a LAMMPS run"].append(dssi(2))
        lammps()
        time.sleep(3)
        runs["after one and a 3 s pause"].append(dssi(2))
        dssi(1)
        runs["after a 1-thread dssi run"].append(dssi(2))
    for name, r in runs.items():
        print(f"{name:28s} dssi 2 threads {statistics.median(x['pss'] for x in r) / 1e6:.2f} M particle-steps/s, "
              f"forces {statistics.median(x['forces'] for x in r) * 1e6:.0f} us, "
              f"update {statistics.median(x['update'] for x in r) * 1e6:.0f} us a step")
finally:
    shutil.rmtree(work, ignore_errors=True)
