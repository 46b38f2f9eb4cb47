#!/usr/bin/python3
"""Speed against accuracy (issue 5): one plot per knob, from the tables of the matrices that
measure it, written to docs/figures/tradeoff_*.png. Each plot is the headline error against its
cost, each point labelled with the knob's value.

    dssi matrix run experiments/accuracy/dt.yaml -o out/accuracy_dt
    dssi matrix run experiments/accuracy/dt_frequency.yaml -o out/accuracy_dt_frequency
    dssi matrix run experiments/poisson_convergence/hexagonal.yaml -o out/poisson_hexagonal
    dssi matrix run experiments/bench/skin.yaml -o out/bench_skin --jobs 1 --threads 1
    dssi matrix run experiments/flexible_footing/count.yaml -o out/footing_count
    tools/plot_tradeoffs.py [--out out] [--figures docs/figures]

A matrix whose results are missing is skipped, saying so. Uses Debian's python3-matplotlib.
"""
import argparse
import csv
import os
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(out, name):
    path = os.path.join(out, name, "results.csv")
    if not os.path.exists(path):
        print(f"skipped: {path} not found")
        return None
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r["status"] == "ok"]


def labelled(ax, xs, ys, labels, **kw):
    ax.plot(xs, ys, "o-", **kw)
    for x, y, t in zip(xs, ys, labels):
        ax.annotate(t, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)


def plot_dt(out, figures):
    impact, freq = rows(out, "accuracy_dt"), rows(out, "accuracy_dt_frequency")
    if not impact or not freq:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for data, err, label in (
            (impact, lambda r: abs(float(r["kinetic_energy_after"]) / float(r["kinetic_energy_after_analytic"]) - 1),
             "impact: |energy returned - 1|"),
            (freq, lambda r: abs(float(r["natural_frequency_fft"]) / float(r["natural_frequency_fft_analytic"]) - 1),
             "disk on a spring: |f / f_n - 1|")):
        data = sorted(data, key=lambda r: float(r["fraction"]))
        steps = [float(r["steps"]) / float(data[-1]["steps"]) for r in data]
        labelled(ax, steps, [max(err(r), 1e-6) for r in data], [r["fraction"] for r in data], label=label)
    finish(fig, ax, "cost: steps, relative to dt = 0.9 dt_c", "relative error",
           "dt as a fraction of the critical step (labels)", figures, "tradeoff_dt.png")


def plot_count(out, figures):
    data = rows(out, "poisson_hexagonal")
    if not data:
        return
    data = sorted(data, key=lambda r: float(r["particles"]))
    wall = [float(r["wall_time_s"]) for r in data]
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, label in (("poisson_ratio_affine", "Poisson ratio"), ("young_modulus_affine", "Young's modulus")):
        err = [abs(float(r[key]) / float(r[key + "_analytic"]) - 1) for r in data]
        labelled(ax, wall, err, [r["particles"] for r in data], label=label)
    finish(fig, ax, "wall time of one run, one thread (s)", "|error| against the hexagonal formula",
           "particle count of the study-2 sample (labels: disks)", figures, "tradeoff_count.png")


def plot_skin(out, figures):
    data = rows(out, "bench_skin")
    if not data:
        return
    data = sorted(data, key=lambda r: float(r["skin"]))
    fig, ax = plt.subplots(figsize=(6, 4))
    xs = [float(r["skin"]) * 1e3 for r in data]
    for key, label in (("search_time_s", "search"), ("forces_time_s", "forces"), ("update_time_s", "update")):
        ax.plot(xs, [float(r[key]) / float(r["steps"]) * 1e3 for r in data], "o-", label=label)
    ax.plot(xs, [sum(float(r[k]) for k in ("search_time_s", "forces_time_s", "update_time_s")) / float(r["steps"]) * 1e3
                 for r in data], "ko-", label="total")
    ax.set_yscale("log")
    ax.set_xlabel("skin (mm); results identical to the last digit at every skin")
    ax.set_ylabel("time per step (ms)")
    ax.set_title("contact-search skin, 10,325-disk bed, one thread")
    ax.legend(fontsize=8)
    save(fig, figures, "tradeoff_skin.png")


def plot_settlement(out, figures):
    data = rows(out, "footing_count")
    if not data:
        return
    by = {}
    for r in data:
        by.setdefault(int(r["count"]), []).append(r)
    counts = sorted(by)
    fig, ax = plt.subplots(figsize=(6, 4))
    for c in counts:
        ax.plot([float(r["wall_time_s"]) for r in by[c]], [float(r["settlement_relative_error"]) for r in by[c]],
                "o", color="0.6", ms=4)
    med_t = [statistics.median(float(r["wall_time_s"]) for r in by[c]) for c in counts]
    med_e = [statistics.median(float(r["settlement_relative_error"]) for r in by[c]) for c in counts]
    labelled(ax, med_t, med_e, [str(c) for c in counts], label="median of 3 beds (grey: each bed)")
    finish(fig, ax, "wall time of one footing run, one thread (s)", "RMS(DEM - elastic) / elastic peak",
           "strip footing increment: grains in the bed (labels)", figures, "tradeoff_settlement.png")


def finish(fig, ax, xlabel, ylabel, title, figures, name):
    """Log-log axes, labels, legend, and the PNG."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    save(fig, figures, name)


def save(fig, figures, name):
    fig.tight_layout()
    path = os.path.join(figures, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="out", help="where the matrices' output directories are")
    ap.add_argument("--figures", default=os.path.join("docs", "figures"))
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)
    plot_dt(a.out, a.figures)
    plot_count(a.out, a.figures)
    plot_skin(a.out, a.figures)
    plot_settlement(a.out, a.figures)


if __name__ == "__main__":
    main()
