#!/usr/bin/python3
"""Draw the disks of dssi VTK frames (vtk/particles_NNNNNN.vtp) side by side, coloured by group.

    tools/plot_snapshot.py out/barrier/vtk/particles_000004.vtp out/barrier/vtk/particles_000034.vtp \
        --labels "t = 2 s" "t = 17 s" -o docs/figures/fig4.png [--xlim -0.02 0.72 --ylim -0.3 0.5]

Reads dssi's own ASCII PolyData with the standard XML parser (no VTK needed); uses Debian's
python3-matplotlib (/usr/bin/python3).
"""
import argparse
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def read_frame(path):
    root = ET.parse(path).getroot()
    piece = root.find("PolyData/Piece")
    pos = [float(v) for v in piece.find("Points/DataArray").text.split()]
    arrays = {a.get("Name"): a.text.split() for a in piece.find("PointData")}
    x, y = pos[0::3], pos[1::3]
    return x, y, [float(r) for r in arrays["radius"]], [int(g) for g in arrays["group"]]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("frames", nargs="+")
    ap.add_argument("--labels", nargs="*", default=[])
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--xlim", type=float, nargs=2)
    ap.add_argument("--ylim", type=float, nargs=2)
    a = ap.parse_args()
    fig, axes = plt.subplots(1, len(a.frames), figsize=(4.2 * len(a.frames), 3.8), dpi=120, squeeze=False)
    cmap = plt.get_cmap("tab10")
    for k, (ax, path) in enumerate(zip(axes[0], a.frames)):
        x, y, r, g = read_frame(path)
        disks = PatchCollection([Circle((xi, yi), ri) for xi, yi, ri in zip(x, y, r)],
                                facecolors=[cmap(gi % 10) for gi in g], edgecolors="none")
        ax.add_collection(disks)
        ax.set_aspect("equal")
        if a.xlim:
            ax.set_xlim(*a.xlim)
        if a.ylim:
            ax.set_ylim(*a.ylim)
        if not a.xlim or not a.ylim:
            ax.autoscale_view()
        ax.set_title(a.labels[k] if k < len(a.labels) else path)
        ax.set_xlabel("x (m)")
    axes[0][0].set_ylabel("y (m)")
    fig.tight_layout()
    fig.savefig(a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
