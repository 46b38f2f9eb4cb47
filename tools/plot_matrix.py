#!/usr/bin/python3
"""Plot a summary table of a dssi matrix (DIR/tables/NAME.csv) as a PNG: each y column's mean
against x, with the replicates' standard deviation as error bars, one line per `by` group.

    tools/plot_matrix.py out/poisson_random convergence poisson_ratio -o docs/figures/fig6.png \
        --logx --hline 0.305 "paper" --ylabel "Poisson ratio"
    tools/plot_matrix.py out/frequency_sweep response steady_amplitude --scale 1e6 --ylabel "um"

Uses Debian's python3-matplotlib (/usr/bin/python3).
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(s):
    try:
        return float(s)
    except ValueError:
        return math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="output directory of dssi matrix run")
    ap.add_argument("table", help="table name (DIR/tables/NAME.csv)")
    ap.add_argument("columns", nargs="+", help="y columns (without _mean)")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--xlabel", default="")
    ap.add_argument("--ylabel", default="")
    ap.add_argument("--scale", type=float, default=1.0, help="multiply y values (e.g. 1e6 for um)")
    ap.add_argument("--logx", action="store_true")
    ap.add_argument("--logy", action="store_true")
    ap.add_argument("--hline", nargs=2, action="append", default=[], metavar=("Y", "LABEL"),
                    help="a horizontal reference line (in scaled units)")
    a = ap.parse_args()

    with open(os.path.join(a.dir, "tables", a.table + ".csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{a.dir}/tables/{a.table}.csv has no rows")
    header = list(rows[0].keys())
    x = header[header.index("n") - 1]
    by = header[: header.index("n") - 1]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[b] for b in by), []).append(r)

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for key, rs in groups.items():
        for col in a.columns:
            xs = [number(r[x]) for r in rs]
            ys = [number(r[col + "_mean"]) * a.scale for r in rs]
            es = [number(r[col + "_sd"]) * a.scale for r in rs]
            label = col + ("" if not by else " (" + ", ".join(f"{b}={v}" for b, v in zip(by, key)) + ")")
            if any(not math.isnan(e) for e in es):
                ax.errorbar(xs, ys, yerr=[0 if math.isnan(e) else e for e in es], marker="o", capsize=3, label=label)
            else:
                ax.plot(xs, ys, marker="o", label=label)
    for y, label in a.hline:
        ax.axhline(float(y), color="k", linestyle="--", linewidth=1, label=label)
    if a.logx:
        ax.set_xscale("log")
    if a.logy:
        ax.set_yscale("log")
    ax.set_xlabel(a.xlabel or x)
    ax.set_ylabel(a.ylabel)
    ax.set_title(a.title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
