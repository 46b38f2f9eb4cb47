#!/usr/bin/env python3
"""Runs every study chain under experiments/ from nothing and checks its headline numbers.

    tools/reproduce.py [--fast] [--only CHAIN ...] [--out DIR] [--dssi PATH] [--jobs J]
                       [--record [--record-with DIR ...]] [--write-docs FILE]

Each chain is a `dssi matrix` file whose prerequisites settle the beds first (three bed seeds
for every granular study), then the studies that use them. The headline numbers are collected
from the matrices' results.csv as a mean and a sample standard deviation over the seeds, and
compared with the values recorded in experiments/reproduce_expected.json:

    band = recorded mean +- t(0.995, n0 - 1) * sd0 * sqrt(1 / n0 + 1 / n)      (at least `floor`)

the 99 % prediction interval of a new mean of n seeds, given a recorded mean and sd of n0
seeds (normal scatter, sd estimated: Student's t). A granular bed is a chaotic realisation: a
change in the order of floating-point sums gives other beds, whose mean should fall in that
band; the same build gives the same numbers bit for bit. A number with one realisation (a
lattice, an analytic check) has sd0 = 0 and is held to its `floor`.

--fast runs each chain's small variant (seeds_fast.yaml and the like: smaller beds, faster
pistons), compared with that variant's own recorded numbers. --record writes the numbers of
this run into the expected file as the new reference (after a change that moves results on
purpose: say so in the commit). --record-with DIR adds the beds of an earlier run's output
directory (its matrices' results.csv, read as this run's) to the reference: a reference over
more beds, for instance those of both particle orders after a change of the default order.

--write-docs FILE replaces FILE's reproduction table, and from a full run also its per-seed and
matrix tables: `<!-- seeds CHAIN [AXIS=VALUE ...] COLUMN[*SCALE][:UNIT][@AXIS=VALUE] ... -->`
blocks (a row per results.csv column, a column per seed) and `<!-- matrix CHAIN TABLE -->` blocks (the
matrix's own summary table), each closed by `<!-- /seeds -->` or `<!-- /matrix -->`. With --only,
only the rows and blocks of those chains change (after a change that moves those chains alone),
and the table says which were refreshed.

Writes DIR/reproduction.md and DIR/reproduction.csv; exits 0 when every number is in its band
and every run finished, 1 otherwise, 2 on bad usage.
Matrices resume: finished jobs in DIR are not run again (delete DIR for a run from nothing).
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXPECTED = ROOT / "experiments" / "reproduce_expected.json"

# Student's t, two-sided 99 % (0.995 quantile), by degrees of freedom
T995 = {1: 63.657, 2: 9.925, 3: 5.841, 4: 4.604, 5: 4.032, 6: 3.707, 7: 3.499, 8: 3.355, 9: 3.250,
        10: 3.169, 15: 2.947, 20: 2.845, 30: 2.750}


def t995(df):
    if df in T995:
        return T995[df]
    below = max(k for k in T995 if k <= df)
    return T995[below]


# --- what a metric reads from a matrix's results.csv ---------------------------------------

def at_largest(name):
    """The column's value in the row with the most particles (one realisation: a lattice)."""
    return lambda rows: [float(max(rows, key=lambda r: float(r["particles"]))[name])]


def column(name, **where):
    """The column's value of every ok row matching `where` (axis = value), one per seed."""
    def read(rows):
        out = []
        for r in rows:
            if all(float(r[k]) == float(v) for k, v in where.items()):
                out.append(float(r[name]))
        return out
    return read


def per_seed(fn):
    """fn(rows of one seed) -> one value; applied to each seed's rows."""
    def read(rows):
        seeds = sorted({r["seed"] for r in rows}, key=float)
        return [fn([r for r in rows if r["seed"] == s]) for s in seeds]
    return read


def peak_ratio(rows):
    """x of the largest steady amplitude, refined by the parabola through it and its neighbours
    (in the ratio axis, as the matrix's own `peak:` table does)."""
    pts = sorted((float(r["ratio"]), float(r["steady_amplitude"])) for r in rows)
    k = max(range(len(pts)), key=lambda i: pts[i][1])
    if 0 < k < len(pts) - 1:
        (x0, y0), (x1, y1), (x2, y2) = pts[k - 1], pts[k], pts[k + 1]
        d = (x0 - x1) * (x0 - x2) * (x1 - x2)
        a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d
        b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d
        if a < 0:
            return -b / (2 * a)
    return pts[k][0]


def amplification(rows):
    """largest steady amplitude over the one at the lowest ratio (quasi-static)."""
    pts = sorted((float(r["ratio"]), float(r["steady_amplitude"])) for r in rows)
    return max(y for _, y in pts) / pts[0][1]


class Metric:
    def __init__(self, key, label, unit, read, paper=None, floor=0.0, rel_floor=0.0, scale=1.0):
        self.key, self.label, self.unit, self.read = key, label, unit, read
        self.paper, self.floor, self.rel_floor, self.scale = paper, floor, rel_floor, scale


class Chain:
    """A matrix (full) and its small variant (fast), and the headline numbers read from them;
    fast_metrics where the small variant has other rows (other particle counts)."""
    def __init__(self, name, study, full, fast, metrics, fast_metrics=None):
        self.name, self.study, self.full, self.fast = name, study, full, fast
        self.metrics, self.fast_metrics = metrics, fast_metrics if fast_metrics is not None else metrics


def count_metrics(counts, key="walls", where="from the walls"):
    """nu and E at each of these grain counts (from the walls, or `where` the matrix measures)."""
    out = []
    for c in counts:
        out.append(Metric(f"nu_{key}_{c}", f"nu {where}, {c:,} grains", "-",
                          column("poisson_ratio", count=c), paper=0.305))
        out.append(Metric(f"E_{key}_{c}", f"E_2D {where}, {c:,} grains", "Pa",
                          column("young_modulus", count=c)))
    return out


def random_metrics(counts):
    return count_metrics(counts)


def cell_metrics(counts):
    return count_metrics(counts, "cell", "in a periodic cell")


# Deterministic numbers (lattices) change with the order of sums by rounding only: 1e-6.
LATTICE = 1e-6

CHAINS = [
    Chain("barrier", "1: angle of repose", "barrier/seeds.yaml", "barrier/seeds_fast.yaml", [
        Metric("repose_angle", "angle of repose", "deg", column("repose_angle"), paper=21),
    ]),
    Chain("elastic", "2: E and nu (biaxial test)", "elastic/seeds.yaml", "elastic/seeds_fast.yaml", [
        Metric("young_modulus", "E_2D from the walls", "Pa", column("young_modulus"), paper=1.04e8),
        Metric("poisson_ratio", "nu from the walls", "-", column("poisson_ratio"), paper=0.305),
        Metric("young_modulus_affine", "E_2D affine fit", "Pa", column("young_modulus_affine")),
        Metric("poisson_ratio_affine", "nu affine fit", "-", column("poisson_ratio_affine")),
    ]),
    Chain("poisson_hexagonal", "2, fig. 6: hexagonal lattice", "poisson_convergence/hexagonal.yaml",
          "poisson_convergence/hexagonal_fast.yaml", [
        Metric("nu_affine_largest", "nu affine, largest patch", "-", at_largest("poisson_ratio_affine"),
               rel_floor=LATTICE),
        Metric("E_affine_largest", "E affine, largest patch", "Pa", at_largest("young_modulus_affine"),
               rel_floor=LATTICE),
        Metric("nu_formula", "nu, lattice formula", "-",
               lambda rows: [float(rows[0]["poisson_ratio_analytic"])], rel_floor=LATTICE),
    ]),
    Chain("poisson_random", "2, fig. 6: random Table 2 sample", "poisson_convergence/random.yaml",
          "poisson_convergence/random_fast.yaml", random_metrics([1000, 3000, 20000]),
          fast_metrics=random_metrics([60, 120])),
    Chain("poisson_hexagonal_periodic", "2, fig. 6: hexagonal lattice, periodic cell",
          "poisson_convergence/hexagonal_periodic.yaml", "poisson_convergence/hexagonal_periodic_fast.yaml", [
        Metric("nu_largest", "nu, largest cell", "-", at_largest("poisson_ratio"), rel_floor=LATTICE),
        Metric("E_largest", "E, largest cell", "Pa", at_largest("young_modulus"), rel_floor=LATTICE),
    ]),
    Chain("poisson_random_periodic", "2, fig. 6: random Table 2 sample, periodic cell",
          "poisson_convergence/random_periodic.yaml", "poisson_convergence/random_periodic_fast.yaml",
          cell_metrics([1000, 3000, 20000]), fast_metrics=cell_metrics([150, 300])),
    Chain("poisson_random_flat", "2, fig. 6: random Table 2 sample, closed box of flat walls",
          "poisson_convergence/random_flat.yaml", "poisson_convergence/random_flat_fast.yaml",
          random_metrics([1000, 3000, 20000]), fast_metrics=random_metrics([150, 300])),
    Chain("footing", "3: flexible strip, one-shot load", "flexible_footing/seeds.yaml",
          "flexible_footing/seeds_fast.yaml", [
        Metric("relative_error_825", "profile rel. RMS error, 825 N", "-",
               column("settlement_relative_error", load=825)),
        Metric("relative_error_1650", "profile rel. RMS error, 1650 N", "-",
               column("settlement_relative_error", load=1650)),
    ]),
    Chain("footing_increment", "3: 82.5 N increment after a preload", "flexible_footing/increment.yaml",
          "flexible_footing/increment_fast.yaml", [
        Metric("increment_error_0", "increment rel. RMS error, no preload", "-",
               column("settlement_relative_error", preload=0)),
        Metric("increment_error_1650", "increment rel. RMS error, after 1650 N", "-",
               column("settlement_relative_error", preload=1650)),
    ]),
    Chain("footing_unloading", "3: 82.5 N taken off a preloaded strip", "flexible_footing/unloading.yaml",
          "flexible_footing/unloading_fast.yaml", [
        Metric("unloading_error_825", "rebound rel. RMS error, from 825 N", "-",
               column("settlement_relative_error", preload=825)),
        Metric("unloading_error_1650", "rebound rel. RMS error, from 1650 N", "-",
               column("settlement_relative_error", preload=1650)),
    ]),
    Chain("footing_thickness", "3: flexible strip, one-shot load on a slab 10 m thick",
          "flexible_footing/thickness.yaml", "flexible_footing/thickness_fast.yaml", [
        Metric("thick_error_825", "profile rel. RMS error, 825 N, t = 10 m", "-",
               column("settlement_relative_error", thickness=10, load=825)),
        Metric("thick_error_1650", "profile rel. RMS error, 1650 N, t = 10 m", "-",
               column("settlement_relative_error", thickness=10, load=1650)),
    ]),
    Chain("rigid_foundation", "4: natural frequency", "rigid_foundation/seeds.yaml",
          "rigid_foundation/seeds_fast.yaml", [
        Metric("fn_fft", "natural frequency (FFT)", "Hz", column("natural_frequency_fft"), paper=9.6),
        Metric("fn_crossings", "natural frequency (zero crossings)", "Hz",
               column("natural_frequency_zero_crossings"), paper=9.6),
        Metric("damping_ratio", "damping ratio (log decrement)", "-", column("damping_ratio")),
    ]),
    Chain("large_excitation", "5: large excitation, uplift", "large_excitation/seeds.yaml",
          "large_excitation/seeds_fast.yaml", [
        Metric("lift_offs", "lift-offs", "-", column("lift_offs")),
        Metric("first_lift_off", "first lift-off", "s", column("first_lift_off")),
        Metric("time_airborne", "time airborne", "s", column("time_airborne")),
    ]),
    Chain("small_excitation", "6: small excitation, steady response", "small_excitation/seeds.yaml",
          "small_excitation/seeds_fast.yaml", [
        Metric("steady_frequency", "steady response frequency (forcing 1.92 Hz)", "Hz",
               column("steady_frequency"), paper=1.92),
        Metric("steady_amplitude", "steady amplitude", "um", column("steady_amplitude"), paper=75, scale=1e6),
        Metric("steady_phase", "phase against the force", "deg", column("steady_phase")),
    ]),
    Chain("stiffness_ratio", "matrix: foundation/soil stiffness ratio", "stiffness_ratio/matrix.yaml",
          "stiffness_ratio/seeds_fast.yaml", [
        Metric("fn_ratio_1", "f_n at ratio 1", "Hz", column("natural_frequency_fft", ratio=1)),
        Metric("fn_ratio_20", "f_n at ratio 20", "Hz", column("natural_frequency_fft", ratio=20), paper=9.6),
        Metric("fn_ratio_100", "f_n at ratio 100", "Hz", column("natural_frequency_fft", ratio=100)),
        Metric("settlement_ratio_20", "settlement at ratio 20", "mm",
               column("settlement", ratio=20), scale=-1e3),
    ]),
    Chain("frequency_sweep", "matrix: frequency sweep", "frequency_sweep/matrix.yaml",
          "frequency_sweep/seeds_fast.yaml", [
        Metric("resonance", "resonance at f / f_n", "-", per_seed(peak_ratio)),
        Metric("amplification", "peak over lowest-frequency amplitude", "-", per_seed(amplification)),
    ]),
]


# --- running ------------------------------------------------------------------------------

def run_chain(dssi, name, matrix, out, jobs, log):
    """Runs one matrix, its output into `log`; its progress (every 30 s) and any failed job
    also to the terminal."""
    cmd = [dssi, "matrix", "run", str(matrix), "-o", str(out)]
    if jobs:
        cmd += ["--jobs", str(jobs), "--threads", "1"]
    last = time.monotonic()
    with open(log, "a") as f:
        f.write(f"$ {' '.join(cmd)}\n")
        f.flush()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, cwd=ROOT, text=True)
        for line in p.stdout:
            f.write(line)
            progress = " jobs, " in line and " running, " in line
            if (progress and time.monotonic() - last >= 30) or " failed: " in line:
                print(f"reproduce:   {name}: {line.split('] ', 1)[-1].rstrip()}", flush=True)
                last = time.monotonic()
        return p.wait()


def read_rows(out):
    path = Path(out) / "results.csv"
    if not path.exists():
        return [], ["no results.csv"]
    rows, failed = [], []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if r.get("status") == "ok":
                rows.append(r)
            else:
                failed.append(f"job {r.get('job_id')}: {r.get('error') or r.get('status')}")
    return rows, failed


def job_seconds(out):
    """The summed wall time of every job and prerequisite run of a matrix (what the chain costs
    on one core, whether it ran now or was resumed)."""
    total = 0.0
    for summary in Path(out).glob("jobs/*/summary.json"):
        try:
            total += float(json.loads(summary.read_text()).get("wall_time_s", 0))
        except (ValueError, OSError):
            pass
    return total


def stats(values):
    n = len(values)
    if n == 0:
        return None, None, 0
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, sd, n


def band(expected, n, metric):
    mean0, sd0, n0 = expected["mean"], expected["sd"], expected["n"]
    half = t995(n0 - 1) * sd0 * math.sqrt(1 / n0 + 1 / n) if n0 > 1 else 0.0
    half = max(half, metric.floor, metric.rel_floor * abs(mean0))
    return mean0 - half, mean0 + half


def fmt(v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    a = abs(v)
    s = f"{v:.3e}" if a != 0 and (a >= 1e5 or a < 1e-3) else f"{v:.4g}"
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fast", action="store_true", help="each chain's small variant (minutes)")
    ap.add_argument("--only", nargs="+", metavar="CHAIN", help="run these chains only")
    ap.add_argument("--out", help="output directory (default out/reproduce/full or .../fast)")
    ap.add_argument("--dssi", default=str(ROOT / "build" / "release" / "dssi"), help="the dssi binary")
    ap.add_argument("--jobs", type=int, default=0, help="jobs at once per matrix (default: dssi's, one per core)")
    ap.add_argument("--record", action="store_true", help="write this run's numbers as the reference")
    ap.add_argument("--record-with", nargs="+", metavar="DIR", default=[],
                    help="with --record: also the beds of these earlier output directories")
    ap.add_argument("--expected", default=str(EXPECTED), help="the recorded numbers (default %(default)s)")
    ap.add_argument("--write-docs", metavar="FILE",
                    help="replace the block between the reproduce markers in FILE by the table")
    a = ap.parse_args()
    mode = "fast" if a.fast else "full"
    names = [c.name for c in CHAINS]
    if a.record_with and not a.record:
        print("reproduce: --record-with needs --record", file=sys.stderr)
        return 2
    for d in a.record_with:
        if not Path(d).is_dir():
            print(f"reproduce: --record-with: no directory {d}", file=sys.stderr)
            return 2
    if a.only:
        bad = [n for n in a.only if n not in names]
        if bad:
            print(f"reproduce: unknown chain {', '.join(bad)} (chains: {', '.join(names)})", file=sys.stderr)
            return 2
    if not os.access(a.dssi, os.X_OK):
        print(f"reproduce: no dssi binary at {a.dssi} (build first: cmake --workflow --preset release)",
              file=sys.stderr)
        return 2
    out_root = Path(a.out) if a.out else ROOT / "out" / "reproduce" / mode
    out_root.mkdir(parents=True, exist_ok=True)
    log = out_root / "reproduce.log"
    expected_path = Path(a.expected)
    expected_all = json.loads(expected_path.read_text()) if expected_path.exists() else {}
    expected = expected_all.get(mode, {})

    table, problems = [], 0
    job_total = 0.0
    t_start = time.monotonic()
    for chain in CHAINS:
        if a.only and chain.name not in a.only:
            continue
        matrix = Path("experiments") / (chain.fast if a.fast else chain.full)
        out = out_root / chain.name
        print(f"reproduce: {chain.name}: dssi matrix run {matrix} -o {out}", flush=True)
        rc = run_chain(a.dssi, chain.name, matrix, out, a.jobs, log)
        rows, failed = read_rows(out)
        cost = job_seconds(out)
        job_total += cost
        if rc != 0 and not failed:
            failed = [f"dssi matrix run exited {rc} (see {log})"]
        for f in failed:
            print(f"reproduce: {chain.name}: FAILED {f}", flush=True)
        problems += len(failed)
        metrics = chain.fast_metrics if a.fast else chain.metrics
        for m in metrics:
            try:
                values = [v * m.scale for v in m.read(rows)]
            except (KeyError, ValueError) as e:
                values = []
                failed.append(f"{m.key}: {e}")
            mean, sd, n = stats(values)
            key = f"{chain.name}.{m.key}"
            exp = expected.get(key)
            if mean is None:
                verdict, lo, hi = "no value", None, None
            elif exp is None:
                verdict, lo, hi = "no reference", None, None
            else:
                lo, hi = band(exp, n, m)
                verdict = "ok" if lo <= mean <= hi else "OUT OF BAND"
            if verdict != "ok" and not a.record:
                problems += 1
            table.append({
                "chain": chain.name, "study": chain.study, "key": key, "quantity": m.label, "unit": m.unit,
                "n": n, "mean": mean, "sd": sd if n > 1 else None, "values": values,
                "recorded_mean": exp["mean"] if exp else None, "recorded_sd": exp["sd"] if exp else None,
                "band_low": lo, "band_high": hi, "paper": m.paper, "verdict": verdict,
                "matrix": str(matrix), "job_s": cost,
            })
            print(f"reproduce:   {m.label}: {fmt(mean)} +- {fmt(sd)} {m.unit} (n = {n}) "
                  f"band [{fmt(lo)}, {fmt(hi)}]: {verdict}", flush=True)
        if a.record:
            for row, m in zip([r for r in table if r["chain"] == chain.name], metrics):
                if row["mean"] is None:
                    continue
                values = list(row["values"])
                for d in a.record_with:
                    other, other_failed = read_rows(Path(d) / chain.name)
                    if other_failed or not other:
                        print(f"reproduce: --record-with {d}: {chain.name}: "
                              f"{'; '.join(other_failed) or 'no rows'}", file=sys.stderr)
                        return 1
                    values += [v * m.scale for v in m.read(other)]
                mean, sd, n = stats(values)
                rec = {"mean": mean, "sd": sd if n > 1 else 0.0, "n": n, "values": values}
                expected[row["key"]] = rec
                row["recorded_mean"], row["recorded_sd"] = rec["mean"], rec["sd"]
                row["band_low"], row["band_high"] = band(rec, row["n"], m)
                row["verdict"] = "recorded"

    elapsed = time.monotonic() - t_start
    md = render_markdown(table, mode, job_total, a)
    (out_root / "reproduction.md").write_text(md)
    with open(out_root / "reproduction.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["study", "quantity", "unit", "n", "mean", "sd", "recorded_mean", "recorded_sd",
                    "band_low", "band_high", "paper", "verdict", "matrix", "chain_job_seconds"])
        for r in table:
            w.writerow([r["study"], r["quantity"], r["unit"], r["n"], r["mean"], r["sd"], r["recorded_mean"],
                        r["recorded_sd"], r["band_low"], r["band_high"], r["paper"], r["verdict"], r["matrix"],
                        r["job_s"]])
    if a.record:
        expected_all[mode] = dict(sorted(expected.items()))
        tmp = expected_path.with_suffix(f".{os.getpid()}.partial")
        tmp.write_text(json.dumps(expected_all, indent=1) + "\n")
        tmp.replace(expected_path)
        print(f"reproduce: recorded {len(expected)} numbers as the {mode} reference in {expected_path}")
    if a.write_docs:
        write_docs(Path(a.write_docs), mode, md, out_root, a.only)
    print(f"reproduce: {out_root / 'reproduction.md'} ({elapsed / 60:.1f} min)")
    bad = sum(1 for r in table if r["verdict"] != "ok")
    if not a.record:
        # the closing line CI reads: numbers in their bands, and those out (or failed runs)
        print(f"reproduce: {len(table) - bad} passed, {max(bad, problems)} failed")
    if problems:
        print(f"reproduce: {problems} problem(s): a run failed or a number left its band", file=sys.stderr)
        return 1
    print(f"reproduce: all {len(table)} numbers {'recorded' if a.record else 'in their bands'}")
    return 0


def render_markdown(table, mode, job_total, a):
    head = (f"Reproduction ({mode}): `tools/reproduce.py{' --fast' if a.fast else ''}`; its jobs took "
            f"{job_total / 60:.0f} min of one core in all (two run at once on this 2-core machine). "
            "Mean +- sample sd over the seeds (n); the band is the 99 % prediction interval of the "
            "recorded mean.\n\n")
    out = [head, "| study | quantity | dssi (mean +- sd) | n | recorded | band | paper | |",
           "|---|---|---|---|---|---|---|---|"]
    for r in table:
        sd = f" +- {fmt(r['sd'])}" if r["sd"] is not None else ""
        rec = fmt(r["recorded_mean"]) if r["recorded_mean"] is not None else "-"
        bnd = f"{fmt(r['band_low'])} - {fmt(r['band_high'])}" if r["band_low"] is not None else "-"
        unit = "" if r["unit"] == "-" else f" {r['unit']}"
        out.append(f"| {r['study']} | {r['quantity']} | {fmt(r['mean'])}{sd}{unit} | {r['n']} | {rec} | {bnd} | "
                   f"{fmt(r['paper']) if r['paper'] is not None else '-'} | {r['verdict']} |")
    return "\n".join(out) + "\n"


def seeds_block(out_root, spec):
    """A per-seed table from CHAIN/results.csv, for a `<!-- seeds SPEC -->` block:
    SPEC = CHAIN [AXIS=VALUE ...] COLUMN[*SCALE][:UNIT][@AXIS=VALUE[,AXIS=VALUE]] ...; a row per
    COLUMN, of the rows that match every AXIS=VALUE (and the row's own after @), a column per
    seed in the matrix's order, then mean +- sd."""
    def matches(r, where):
        return all(float(r[k]) == float(v) for k, v in where.items())

    def parse(where):
        return dict(w.split("=", 1) for w in where.split(",") if w)

    words = spec.split()
    chain, filters, columns = words[0], {}, []
    for w in words[1:]:
        if "=" in w and "@" not in w:
            filters.update(parse(w))
        else:
            columns.append(w)
    rows, failed = read_rows(Path(out_root) / chain)
    if failed or not rows:
        raise ValueError(f"seeds block {spec!r}: {'; '.join(failed) or 'no results'}")
    rows = [r for r in rows if matches(r, filters)]
    lines, seeds = [], None
    for c in columns:
        c, where = (c.split("@", 1) + [""])[:2]
        name, unit = (c.split(":", 1) + [""])[:2]
        name, scale = (name.split("*", 1) + ["1"])[:2]
        mine = [r for r in rows if matches(r, parse(where))]
        if not mine:
            raise ValueError(f"seeds block {spec!r}: no row matches {filters} {where}")
        these = [r.get("seed", str(i + 1)) for i, r in enumerate(mine)]
        if seeds is None:
            seeds = these
        elif these != seeds:
            raise ValueError(f"seeds block {spec!r}: rows of other seeds ({these} against {seeds})")
        values = [float(r[name]) * float(scale) for r in mine]
        mean, sd, n = stats(values)
        u = f" {unit}" if unit else ""
        label = name + (f" ({unit})" if unit else "") + (f", {where.replace(',', ', ').replace('=', ' = ')}" if where else "")
        lines.append(f"| {label} | " + " | ".join(f"{v:.5g}" for v in values) +
                     f" | {mean:.5g}{f' +- {sd:.2g}' if n > 1 else ''}{u} |")
    head = ["| quantity | " + " | ".join(f"seed {k}" for k in seeds) + " | mean +- sd |",
            "|---" * (len(seeds) + 2) + "|"]
    return "\n".join(head + lines) + "\n"


def matrix_block(out_root, spec):
    """The table TABLE of CHAIN's own summary (CHAIN/tables.md), for a `<!-- matrix CHAIN TABLE -->`
    block: its lines after the `### TABLE` heading, up to the next heading."""
    chain, table = spec.split()
    path = Path(out_root) / chain / "tables.md"
    if not path.exists():
        raise ValueError(f"matrix block {spec!r}: no {path}")
    lines, inside = [], False
    for line in path.read_text().splitlines():
        if line.startswith("### "):
            inside = line[4:].strip() == table
            continue
        if inside:
            lines.append(line)
    if not lines:
        raise ValueError(f"matrix block {spec!r}: no table {table} in {path}")
    return "\n".join(lines).strip() + "\n"


def fill_blocks(text, out_root, chains=None):
    """Replaces each `<!-- seeds SPEC -->...<!-- /seeds -->` and `<!-- matrix SPEC -->...<!-- /matrix -->`
    block's contents by what the reproduction in out_root gives; with `chains`, only the blocks of
    those chains (SPEC's first word), the others left as they are."""
    def refill(m, render):
        if chains is not None and m.group(2).split()[0] not in chains:
            return m.group(0)
        return m.group(1) + render(out_root, m.group(2)) + m.group(4)

    for kind, render in (("seeds", seeds_block), ("matrix", matrix_block)):
        pattern = re.compile(r"(<!-- " + kind + r" ([^>]*?) -->\n)(.*?)(<!-- /" + kind + r" -->)", re.S)
        text = pattern.sub(lambda m: refill(m, render), text)
    return text


def row_key(line):
    """A reproduction table row's study and quantity (its first two cells), or None."""
    cells = [c.strip() for c in line.split("|")]
    if not line.startswith("| ") or len(cells) < 4 or cells[1] in ("study", "---"):
        return None
    return cells[1], cells[2]


def merge_rows(old, new, chains):
    """The reproduction table `old` with the rows that `new` (a run of `chains` only) has put in
    its place, and a line naming every chain refreshed so since the full run (an earlier line's
    chains kept): the other rows stay as that run left them."""
    prefix, suffix = "Rows of ", " refreshed by `tools/reproduce.py --only`"
    fresh = {row_key(l): l for l in new.splitlines() if row_key(l)}
    old_lines = old.splitlines()
    missing = [k for k in fresh if k not in {row_key(l) for l in old_lines}]
    if missing:
        raise ValueError(f"rows not in the table, run every chain: {missing}")
    refreshed = []
    for l in old_lines:
        if l.startswith(prefix) and suffix in l:
            refreshed = l[len(prefix):l.index(suffix)].split(", ")
    refreshed += [c for c in chains if c not in refreshed]
    # the earlier line goes with the blank line after it
    kept = [l for k, l in enumerate(old_lines)
            if not l.startswith(prefix) and not (l == "" and k > 0 and old_lines[k - 1].startswith(prefix))]
    lines = [fresh.get(row_key(l), l) for l in kept]
    at = next(i for i, l in enumerate(lines) if l.startswith("| study |"))
    lines[at:at] = [f"{prefix}{', '.join(refreshed)}{suffix}; the others come from the full run the first line describes.", ""]
    return "\n".join(lines) + "\n"


def write_docs(path, mode, md, out_root, chains=None):
    """Puts this run's table between FILE's reproduce markers and (full mode) refills its
    per-seed and matrix blocks. `chains`: the run had these chains only (--only); then only their
    rows and blocks change."""
    begin, end = f"<!-- reproduce:{mode}:begin -->", f"<!-- reproduce:{mode}:end -->"
    text = path.read_text()
    if begin not in text or end not in text:
        print(f"reproduce: {path} has no {begin} ... {end} block", file=sys.stderr)
        return
    i, j = text.index(begin) + len(begin), text.index(end)
    try:
        table = md if chains is None else merge_rows(text[i:j].lstrip("\n"), md, chains)
        text = text[:i] + "\n" + table + text[j:]
        if mode == "full":
            # the studies' own tables come from the full run
            text = fill_blocks(text, out_root, chains)
    except (ValueError, KeyError) as e:
        print(f"reproduce: {path}: {e}", file=sys.stderr)
        return
    tmp = path.with_suffix(f".{os.getpid()}.partial")
    tmp.write_text(text)
    tmp.replace(path)
    print(f"reproduce: wrote the table into {path}")


if __name__ == "__main__":
    sys.exit(main())
