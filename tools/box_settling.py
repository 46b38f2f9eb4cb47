#!/usr/bin/env python3
"""Were the samples of a flat-walled biaxial matrix at rest when their increment began?

    python3 tools/box_settling.py MATRIX_OUT [--start 1.5] [--side-force 14850]

For each test job of MATRIX_OUT (a `dssi matrix run` of poisson_convergence/random_flat.yaml,
whose series record kinetic_energy, kinetic_energy_rattlers, wall.platen.uy, wall.platen.fy,
wall.left.ux and wall.right.ux) prints the skeleton's kinetic energy (rattlers left out) and the
rattlers' at --start, the work the walls do on the sample from then to the end, and their ratio:
the issue's criterion is KE / W < 1e-4. The platen's work is the trapezoid of its recorded
force over its displacement; the side walls' is their servo's target force (--side-force, which
they hold) times their displacement.
"""
import argparse
import csv
import json
import pathlib

ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
ap.add_argument("out")
ap.add_argument("--start", type=float, default=1.5)
ap.add_argument("--side-force", type=float, default=14850.0)
a = ap.parse_args()
rows = {}
for d in sorted((pathlib.Path(a.out) / "jobs").iterdir()):
    if d.name.startswith("sample-") or not (d / "series.csv").exists():
        continue
    job = json.loads((d / "job.json").read_text())
    count, seed = int(job["params"]["count"]), job["params"]["seed"]
    s = list(csv.DictReader(open(d / "series.csv")))
    t = [float(r["time"]) for r in s]
    i0 = min(range(len(t)), key=lambda i: abs(t[i] - a.start))
    ke0 = float(s[i0]["kinetic_energy"]) - float(s[i0]["kinetic_energy_rattlers"])
    rat0 = float(s[i0]["kinetic_energy_rattlers"])
    w = 0.0
    for r0, r1 in zip(s[i0:], s[i0 + 1:]):
        # the particles push the platen up with fy: the platen does -fy duy on them
        fy = 0.5 * (float(r0["wall.platen.fy"]) + float(r1["wall.platen.fy"]))
        w -= fy * (float(r1["wall.platen.uy"]) - float(r0["wall.platen.uy"]))
    # the left wall pushes towards +x, the right towards -x
    w += a.side_force * ((float(s[-1]["wall.left.ux"]) - float(s[i0]["wall.left.ux"]))
                         - (float(s[-1]["wall.right.ux"]) - float(s[i0]["wall.right.ux"])))
    kend = float(s[-1]["kinetic_energy"]) - float(s[-1]["kinetic_energy_rattlers"])
    rows.setdefault(count, []).append((seed, ke0, rat0, w, ke0 / abs(w), kend / abs(w)))
for c in sorted(rows):
    for seed, ke0, rat0, w, r0, r1 in rows[c]:
        print(f"{c:6d} seed {seed}: skeleton KE at {a.start} s {ke0:.2e} J, rattlers {rat0:.2e} J, "
              f"increment work {w:.3e} J, KE/|W| {r0:.1e} (end {r1:.1e})")
