#!/usr/bin/env python3
"""Study 4's natural frequency in closed form, against the runs of the parameter matrices.

The model (experiments/rigid_foundation/parameters/README.md): the soil under the foundation is
a column of height H on the rigid floor, a rod of 1D-strain modulus M = E_2D / (1 - nu^2) and
bulk density rho_b, carrying the foundation's mass m_f on its free top. Its first mode solves

    beta tan(beta) = m_col / m_f,    f = beta c / (2 pi H),    c = sqrt(M / rho_b),

with m_col = rho_b B_col H the column's mass. As m_f -> 0, f rises to the layer's quarter-wave
frequency c / (4 H), which no foundation mass can exceed; for a heavy foundation it falls to
the spring-mass sqrt(K / (m_f + m_col / 3)) / (2 pi), K = M B_col / H. The column's width is
that of the soil the load reaches: the foundation's B plus H, the 2:1 spread of the load
averaged over the depth, capped at the bed's width. E_2D = 6.9e5 Pa and nu = 0.30 are the Table 3
soil's, measured by study 2's biaxial test at its stiffness
(experiments/elastic/stiffness_scaling.yaml), and E_2D scales with the contact stiffness.
Nothing is fitted to the frequencies.

A run counts as ringing when its two estimators (FFT peak, zero crossings) agree within 5 %, as
the study asks them to; one that punches or slips in its window reads a frequency that is not
the foundation's (marked *, and left out of the ratio to the model).

    tools/foundation_frequency.py DIR...     # the output directories of the matrices
"""
import csv
import math
import statistics
import sys
from pathlib import Path

E_2D, NU = 6.9e5, 0.30
RHO_GRAIN = 12105.0
MEAN_GRAIN_AREA = math.pi / 4 * (0.009**3 - 0.006**3) / (3 * 0.003)  # d uniform in [6, 9] mm


def beta_of(mass_ratio):
    """The root in (0, pi/2) of beta tan(beta) = mass_ratio, by bisection."""
    lo, hi = 0.0, math.pi / 2
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if mid * math.tan(mid) < mass_ratio:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def model(height, bed_width, count, stiffness_factor, foundation_width, foundation_mass):
    rho_b = RHO_GRAIN * count * MEAN_GRAIN_AREA / (bed_width * height)
    c = math.sqrt(E_2D * stiffness_factor / (1 - NU * NU) / rho_b)
    column = min(bed_width, foundation_width + height)
    beta = beta_of(rho_b * column * height / foundation_mass)
    return beta * c / (2 * math.pi * height), c / (4 * height)


def ringing_run(row):
    fft, crossings = float(row["natural_frequency_fft"]), float(row["natural_frequency_zero_crossings"])
    return abs(fft - crossings) <= 0.05 * fft


def job_parameters(row):
    """The parameters of one matrix job from its row of results.csv."""
    mass_factor = float(row.get("mass_factor") or 1)
    columns = float(row.get("columns") or 10)
    width_factor = float(row.get("width_factor") or 1)
    count = float(row.get("count") or round(3000 * width_factor))
    factor = float(row.get("factor") or 1)
    foundation_mass = RHO_GRAIN * mass_factor * columns * 3 * math.pi * 0.005**2
    return dict(height=float(row["soil_height"]), bed_width=0.6 * width_factor, count=count,
                stiffness_factor=factor, foundation_width=0.01 * columns, foundation_mass=foundation_mass)


def main(dirs):
    for d in map(Path, dirs):
        rows = list(csv.DictReader(open(d / "results.csv")))
        axis = next(k for k in ("mass_factor", "columns", "count", "width_factor", "factor") if rows and rows[0].get(k))
        by_value = {}
        for row in rows:
            if row.get("status") != "ok" or not row.get("soil_height"):
                continue
            by_value.setdefault(float(row[axis]), []).append(row)
        print(f"{d.name}: {axis}")
        print(f"  {axis:>12} {'H (m)':>7} {'m_f (kg)':>9} {'runs, FFT (Hz)':>22} {'model (Hz)':>10} {'c/4H (Hz)':>9} {'run/model':>9}")
        for value in sorted(by_value):
            runs = by_value[value]
            fft = [float(r["natural_frequency_fft"]) for r in runs]
            ringing = [ringing_run(r) for r in runs]
            params = [job_parameters(r) for r in runs]
            predicted = [model(**p) for p in params]
            f_model = statistics.mean(p[0] for p in predicted)
            quarter = statistics.mean(p[1] for p in predicted)
            height = statistics.mean(p["height"] for p in params)
            shown = " / ".join(f"{f:.2f}" + ("" if ok else "*") for f, ok in zip(fft, ringing))
            kept = [f / p[0] for f, p, ok in zip(fft, predicted, ringing) if ok]
            ratio = f"{statistics.mean(kept):9.2f}" if kept else f"{'-':>9}"
            print(f"  {value:>12g} {height:7.3f} {params[0]['foundation_mass']:9.1f} {shown:>22} {f_model:10.2f} {quarter:9.2f} {ratio}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
