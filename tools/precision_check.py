#!/usr/bin/env python3
"""What single precision would cost in accuracy (issue 5, "precision" knob), measured on the
engine's own update: leapfrog Verlet of a disk resting on a contact spring under gravity, the
contact at height H above the origin (a grain H metres up a bed, or along it), in float32 and in
float64. It prints the static overlap's error against m g / k and the natural frequency's error
against sqrt(k / m) / (2 pi), for several H.

    tools/precision_check.py [--k 1e6] [--mass 0.196] [--dt-fraction 0.1]

float32 arithmetic is emulated exactly: each operation is done in double on float32 operands
and rounded to float32 (double has more than the 2 x 24 + 2 bits that makes this exact for
+ - * /). Plain Python, no numpy.
"""
import argparse
import math
import statistics
import struct


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def f64(x):
    return float(x)


def ulp32(x):
    b = struct.unpack("I", struct.pack("f", x))[0]
    return struct.unpack("f", struct.pack("I", b + 1))[0] - f32(x)


def run(real, height, k, m, g, frac, periods=40):
    """Leapfrog of y'' = -g + (k / m) max(0, (height + r) - y) with every operand in `real`."""
    w = math.sqrt(k / m)
    dt = frac * 2 / w
    steps = int(periods * 2 * math.pi / w / dt)
    contact = real(height)                      # where the spring starts pushing
    y = real(height - 0.5 * m * g / k)          # start from half the static overlap: it rings
    v = real(0)
    kk, mm, gg = real(k), real(m), real(g)
    dt = real(dt)
    ys = []
    for _ in range(steps):
        overlap = real(contact - y)
        f = real(kk * overlap) if overlap > 0 else real(0)
        v = real(v + real(real(real(f / mm) - gg) * dt))
        y = real(y + real(v * dt))
        ys.append(y - height)
    mean_overlap = -statistics.fmean(ys[steps // 2:])
    # frequency from the mean spacing of upward crossings of the mean
    mean = statistics.fmean(ys)
    ups = [n for n in range(steps - 1) if ys[n] < mean <= ys[n + 1]]
    freq = (len(ups) - 1) / ((ups[-1] - ups[0]) * float(dt)) if len(ups) > 2 else float("nan")
    return mean_overlap, freq, dt


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--k", type=float, default=1e6)
    ap.add_argument("--mass", type=float, default=0.196)   # a 10 mm disk of 2500 kg/m^3, 1 m thick
    ap.add_argument("--dt-fraction", type=float, default=0.1)
    a = ap.parse_args()
    g = 9.81
    static = a.mass * g / a.k
    f_n = math.sqrt(a.k / a.mass) / (2 * math.pi)
    print(f"k = {a.k:g} N/m, m = {a.mass:g} kg: static overlap {static:.3e} m, f_n = {f_n:.4f} Hz, "
          f"dt = {a.dt_fraction} of the critical step")
    print("| height H (m) | ulp(H) float32 (m) | overlap error float32 | float64 | frequency error float32 | float64 |")
    print("|---|---|---|---|---|---|")
    for h in (0.01, 0.1, 1.25, 10.0, 125.0):
        row = [f"{h:g}", f"{ulp32(h):.1e}"]
        res = {}
        for name, real in (("f32", f32), ("f64", f64)):
            res[name] = run(real, h, a.k, a.mass, g, a.dt_fraction)
        for name in ("f32", "f64"):
            row.append(f"{res[name][0] / static - 1:+.2e}")
        for name in ("f32", "f64"):
            row.append(f"{res[name][1] / f_n - 1:+.2e}")
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
