#!/usr/bin/python3
"""Plot a settlement profile (profile.csv of a scene with a `settlement` analysis): the measured
settlement of the soil's top layer against the elastic flexible-strip solution.

    tools/plot_profile.py out/flexible_footing/1650/profile.csv -o docs/figures/fig8d.png \
        --title "1650 N" [--half-width 0.05]

Uses Debian's python3-matplotlib (/usr/bin/python3).
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("profile")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--half-width", type=float, default=None, help="mark the strip's edges")
    a = ap.parse_args()
    with open(a.profile, newline="") as f:
        rows = sorted(csv.DictReader(f), key=lambda r: float(r["x_relative"]))
    x = [float(r["x_relative"]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 3.6), dpi=120)
    ax.plot(x, [1000 * float(r["settlement"]) for r in rows], "o-", ms=3, lw=0.8, label="dssi, top layer")
    ax.plot(x, [1000 * float(r["elastic"]) for r in rows], "-", lw=1.5, label="elastic flexible strip")
    if a.half_width:
        for e in (-a.half_width, a.half_width):
            ax.axvline(e, color="0.5", ls="--", lw=0.8)
    ax.invert_yaxis()  # settlement downward, as in the paper's figures
    ax.set_xlabel("x from the strip centre (m)")
    ax.set_ylabel("settlement (mm, zero at |x| = D)")
    ax.set_title(a.title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
