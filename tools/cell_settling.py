#!/usr/bin/env python3
"""Were the samples of a periodic-cell biaxial matrix at rest when their increment began?

    python3 tools/cell_settling.py MATRIX_OUT [--start 0.05]

For each test job of MATRIX_OUT (a `dssi matrix run` of poisson_convergence/random_periodic.yaml
or the like, whose series record kinetic_energy, kinetic_energy_rattlers, cell.ex, cell.ey,
cell.sxx and cell.syy) prints the skeleton's kinetic energy (rattlers left out) and the
rattlers' at --start, the work the cell's stresses do on the sample from then to the end,
W = V sum sigma_a de_a (compression positive, V from the saved cell), and their ratio: the
issue's criterion is KE / W < 1e-4.
"""
import argparse
import csv
import json
import pathlib

ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
ap.add_argument("out")
ap.add_argument("--start", type=float, default=0.05)
a = ap.parse_args()
root = pathlib.Path(a.out)
rows = {}
for d in sorted((root / "jobs").iterdir()):
    if d.name.startswith("sample-") or not (d / "series.csv").exists(): continue
    job = json.loads((d / "job.json").read_text())
    count = int(job["params"]["count"]); seed = job["params"]["seed"]
    state = pathlib.Path(job["derived"]["particles[0].state.file"])
    cell = state.read_text().split("\ncell\n")[1].splitlines()[1:]
    # the axis rows, up to the state's closing `end` line (state version 2) or the file's end
    L = {l.split(",")[0]: float(l.split(",")[2]) for l in cell if l.count(",") >= 2}
    V = L["x"] * L["y"]
    s = list(csv.DictReader(open(d / "series.csv")))
    t = [float(r["time"]) for r in s]
    i0 = min(range(len(t)), key=lambda i: abs(t[i] - a.start))
    ke0 = float(s[i0]["kinetic_energy"]) - float(s[i0]["kinetic_energy_rattlers"])
    rat0 = float(s[i0]["kinetic_energy_rattlers"])
    W = 0.0
    for r0, r1 in zip(s[i0:], s[i0 + 1:]):
        for ax in ("x", "y"):
            sig = 0.5 * (float(r0["cell.s" + ax * 2]) + float(r1["cell.s" + ax * 2]))
            W += -sig * (float(r1["cell.e" + ax]) - float(r0["cell.e" + ax])) * V  # compression positive: work on the sample
    kend = float(s[-1]["kinetic_energy"]) - float(s[-1]["kinetic_energy_rattlers"])
    rows.setdefault(count, []).append((seed, ke0, rat0, W, ke0 / W, kend / W))
for c in sorted(rows):
    for seed, ke0, rat0, W, r0, r1 in rows[c]:
        print(f"{c:6d} seed {seed}: skeleton KE at {a.start} s {ke0:.2e} J, rattlers {rat0:.2e} J, increment work {W:.3e} J, KE/W {r0:.1e} (end {r1:.1e})")
