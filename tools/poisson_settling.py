#!/usr/bin/python3
"""Reruns one biaxial test of the Poisson-convergence matrix to the increment's start (0.4 s) and
tells where its kinetic energy sits: the measurement behind the "why the fine random samples never
settle" table of experiments/poisson_convergence/README.md.

    /usr/bin/python3 tools/poisson_settling.py out/poisson_random --count 10000 --seed 1 \\
        [--variant bundled|closed|closed_dt06] [--spectrum] [--dssi build/release/dssi] [--out DIR]

MATRIX_OUT is the output of `dssi matrix run experiments/poisson_convergence/random.yaml` (or of
tools/reproduce.py, under poisson_random/). The job's own scene.yaml is rerun with VTK frames
every 0.02 s, then tools/kinetic_energy_census.py splits the soil's energy by coordination.
Variants: `closed` replaces the platen by 28 disks of radius 4.9852 mm spanning the box to within
0.4 mm of each wall (no grain can pass); `closed_dt06` also takes 0.6 of the job's dt.
`--spectrum` records every step and prints the strongest frequencies of the kinetic energy and of
the walls' and the platen's motion over 0.2-0.4 s (needs numpy).
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BUNDLED_PLATEN = "origin: [0.01, 0.31], columns: 27, rows: 1, radius: 0.005, spacing: 0.01,"
CLOSED_PLATEN = "origin: [0.0053996, 0.31], columns: 28, rows: 1, radius: 0.0049852, spacing: 0.0099704,"


def find_job(jobs, count, seed):
    for job in sorted(jobs.glob("*/job.json")):
        j = json.loads(job.read_text())
        if not j.get("need") and j["params"].get("count") == str(count) and j["params"].get("seed") == str(seed):
            return job.parent
    sys.exit(f"{jobs}: no test job with count {count} and seed {seed}")


def scene_text(job, variant, spectrum):
    text = (job / "scene.yaml").read_text()
    # the sample's state file, relative to the job directory
    text = re.sub(r"file: (\.\./[^,}]+)", lambda m: f"file: {(job / m.group(1)).resolve()}", text)
    text = re.sub(r"^duration: .*$", "duration: 0.4\nsave_state: true\nvtk: {every: 0.02}", text, flags=re.M)
    text = re.sub(r"^analysis:\n(  .*\n)+", "", text, flags=re.M)
    if variant != "bundled":
        if BUNDLED_PLATEN not in text:
            sys.exit(f"{job}/scene.yaml: the platen is not the bundled one; cannot close the gap")
        text = text.replace(BUNDLED_PLATEN, CLOSED_PLATEN)
    if variant == "closed_dt06":
        text = re.sub(r"^dt: (.*)$", lambda m: f"dt: {float(m.group(1)) * 0.6!r}", text, flags=re.M)
    if spectrum:
        text = re.sub(r"^  every: .*$", "  every: 1.0e-9", text, count=1, flags=re.M)  # every step
    return text


def print_escaped(run):
    """The soil grains above the platen in the last frame: they left the box."""
    sys.path.insert(0, str(ROOT / "tools"))
    from kinetic_energy_census import group_names, read_frame
    names = group_names(run)
    frame = read_frame(sorted((run / "vtk").glob("particles_*.vtp"))[-1])
    group, y = frame["group"].astype(int), frame["position"][:, 1]
    soil, platen = group == names.index("soil"), group == names.index("platen")
    e = frame["kinetic_energy_translational"] + frame["kinetic_energy_rotational"]
    out = soil & (y > y[platen].mean())
    print(f"escaped above the platen: {out.sum()} grains, {e[out].sum():.3e} J of the soil's {e[soil].sum():.3e} J")
    # the grains on the floor of fixed disks (its top at y = 0): their spin, against the others'
    import numpy as np
    r, w = frame["radius"], np.abs(frame["omega"])
    floor = soil & (y - r < 0.0)
    print(f"on the floor: {floor.sum()} grains, rotational {frame['kinetic_energy_rotational'][floor].sum():.3e} J, "
          f"median |omega| {np.median(w[floor]):.3g} rad/s against {np.median(w[soil & ~floor]):.3g} elsewhere")


def print_spectrum(out):
    import numpy as np
    d = np.genfromtxt(out / "series.csv", delimiter=",", names=True)
    t = d["time"]
    sel = (t > 0.2) & (t < 0.4)
    for name in ("kinetic_energy", "groupleft_wallux", "groupright_wallux", "groupplatenuy"):
        y = d[name][sel] - d[name][sel].mean()
        f = np.fft.rfftfreq(len(y), np.median(np.diff(t[sel])))
        a = np.abs(np.fft.rfft(y * np.hanning(len(y))))
        peaks = f[np.argsort(-a[1:])[:3] + 1]
        print(f"spectrum {name:>18s}: strongest at {', '.join(f'{p:.0f}' for p in peaks)} Hz (resolution {f[1]:.0f} Hz)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("matrix_out", type=pathlib.Path)
    ap.add_argument("--count", type=int, default=10000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--variant", choices=["bundled", "closed", "closed_dt06"], default="bundled")
    ap.add_argument("--spectrum", action="store_true")
    ap.add_argument("--dssi", type=pathlib.Path, default=ROOT / "build/release/dssi")
    ap.add_argument("--out", type=pathlib.Path, default=None)
    a = ap.parse_args()
    job = find_job(a.matrix_out / "jobs", a.count, a.seed)
    out = a.out or pathlib.Path(f"out/poisson_settling/{a.count}_{a.seed}_{a.variant}")
    out.mkdir(parents=True, exist_ok=True)
    scene = out / "scene.yaml"
    scene.write_text(scene_text(job, a.variant, a.spectrum))
    print(f"poisson_settling: {job.name} ({a.count} grains, seed {a.seed}), variant {a.variant} -> {out}")
    with open(out / "dssi.log", "w") as log:
        subprocess.run([str(a.dssi), "run", str(scene), "-o", str(out / "run")], check=True, stdout=log, stderr=log)
    subprocess.run([sys.executable, str(ROOT / "tools/kinetic_energy_census.py"), str(out / "run"), "--group", "soil"],
                   check=True)
    print_escaped(out / "run")
    if a.spectrum:
        print_spectrum(out / "run")


if __name__ == "__main__":
    main()
