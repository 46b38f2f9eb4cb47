#!/usr/bin/python3
"""Which particles carry a run's kinetic energy: a table per VTK frame.

    /usr/bin/python3 tools/kinetic_energy_census.py OUT_DIR [--group soil] [--top 5]

OUT_DIR is a `dssi run` output with `vtk: {every: ...}` frames. For each frame the table splits
the group's kinetic energy (translational + rotational, J per unit thickness) by coordination
(touching contacts + intact bonds): z = 0 are free or caged grains that no contact damps, z = 1
hang on one contact, z >= 2 are the load-carrying skeleton. The last frame's top grains are
listed with their positions, which is how grains that escaped a box show themselves.
Needs numpy (Debian's python3-numpy, which python3-matplotlib brings).
"""
import argparse
import json
import pathlib
import re
import sys

import numpy as np


def read_frame(path):
    text = path.read_text()
    out = {}
    for m in re.finditer(r'<DataArray type="\w+" Name="(\w+)" NumberOfComponents="(\d+)"[^>]*>(.*?)</DataArray>',
                         text, re.S):
        values = np.array(m.group(3).split(), float)
        components = int(m.group(2))
        out[m.group(1)] = values.reshape(-1, components) if components > 1 else values
    return out


def group_names(out_dir):
    summary = json.loads((out_dir / "summary.json").read_text())
    return [g["name"] for g in summary["inputs"]["groups"]]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir", type=pathlib.Path)
    ap.add_argument("--group", default=None, help="the sample's group (default: every free particle)")
    ap.add_argument("--top", type=int, default=5, help="grains listed from the last frame")
    args = ap.parse_args()
    frames = sorted((args.out_dir / "vtk").glob("particles_*.vtp"))
    if not frames:
        sys.exit(f"{args.out_dir}/vtk: no particle frames (run the scene with vtk: {{every: ...}})")
    names = group_names(args.out_dir)
    times = [float(t) for t in re.findall(r'timestep="([^"]+)"', (args.out_dir / "particles.pvd").read_text())]
    print(f"{'time':>8} {'total':>10} {'z=0':>10} {'z=1':>10} {'z>=2':>10} {'z>=2 rot':>10} {'top 1%':>7} {'n z=0':>6}")
    for k, path in enumerate(frames):
        a = read_frame(path)
        if "coordination" not in a:
            sys.exit(f"{path}: no coordination array (written by dssi from this version on)")
        group = a["group"].astype(int)
        sample = a["fixed"] == 0
        if args.group is not None:
            if args.group not in names:
                sys.exit(f"--group {args.group}: not a group of this run ({', '.join(names)})")
            sample &= group == names.index(args.group)
        z = a["coordination"].astype(int)
        et, er = a["kinetic_energy_translational"], a["kinetic_energy_rotational"]
        e = (et + er) * sample
        total = e.sum()
        ranked = np.sort(e)[::-1]
        top = ranked[: max(1, sample.sum() // 100)].sum() / total if total > 0 else 0.0
        skeleton = sample & (z >= 2)
        t = times[k] if k < len(times) else float("nan")
        print(f"{t:8.4f} {total:10.3e} {e[z == 0].sum():10.3e} {e[z == 1].sum():10.3e} {e[skeleton].sum():10.3e} "
              f"{er[skeleton].sum():10.3e} {top:7.3f} {(sample & (z == 0)).sum():6d}")
    print(f"\nlast frame, the {args.top} grains with the most kinetic energy:")
    order = np.argsort(-e)[: args.top]
    x, v = a["position"], a["velocity"]
    for i in order:
        print(f"  #{i:<7d} {names[group[i]]:>10s} z={z[i]} r={a['radius'][i]:.4g} at ({x[i, 0]:.4f}, {x[i, 1]:.4f}) "
              f"v=({v[i, 0]:.3e}, {v[i, 1]:.3e}) omega={a['omega'][i]:.3e}  KE={e[i]:.3e} ({e[i] / total:.1%})")


if __name__ == "__main__":
    main()
