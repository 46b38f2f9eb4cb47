#!/usr/bin/python3
"""Plot columns of a dssi series.csv against time, as a PNG.

    tools/plot_series.py out/rigid_foundation/series.csv group.foundation.uy -o docs/figures/fig10.png \
        --title "Foundation displacement" --scale 1000 --ylabel "uy (mm)" [--from 0 --to 1.5]

Uses Debian's python3-matplotlib (/usr/bin/python3).
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("series")
    ap.add_argument("columns", nargs="+")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--ylabel", default="")
    ap.add_argument("--scale", type=float, default=1.0, help="multiply values (e.g. 1000 for mm)")
    ap.add_argument("--from", dest="t0", type=float, default=None)
    ap.add_argument("--to", dest="t1", type=float, default=None)
    ap.add_argument("--mark", type=float, action="append", default=[], help="vertical line at this time")
    a = ap.parse_args()

    with open(a.series, newline="") as f:
        rows = list(csv.DictReader(f))
    missing = [c for c in a.columns if c not in rows[0]]
    if missing:
        raise SystemExit(f"{a.series}: no column {missing}; columns are {list(rows[0])}")
    t = [float(r["time"]) for r in rows]
    keep = [i for i, ti in enumerate(t) if (a.t0 is None or ti >= a.t0) and (a.t1 is None or ti <= a.t1)]
    fig, ax = plt.subplots(figsize=(7, 3.6), dpi=120)
    for c in a.columns:
        ax.plot([t[i] for i in keep], [float(rows[i][c]) * a.scale for i in keep], lw=1.0, label=c)
    for m in a.mark:
        ax.axvline(m, color="0.5", ls="--", lw=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(a.ylabel or ", ".join(a.columns))
    ax.set_title(a.title)
    ax.grid(alpha=0.3)
    if len(a.columns) > 1:
        ax.legend()
    fig.tight_layout()
    fig.savefig(a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
