#!/usr/bin/env python3
"""dssi against LAMMPS on the same settled 2D bed (issue 5), side by side in one run.

    tools/bench.py [--sizes 10k 100k 1m] [--physics full friction frictionless] [--threads 1 2]
                   [--reps 3] [--no-lammps] [-o out/bench]
    tools/bench.py --check [--steps 20000]     # same physics? Z and kinetic energy, both engines
    tools/bench.py --scenes-only DIR [--sizes ...]   # just write the dssi scenes (for tools/ab.sh)

For each bed size (the settled 10,000-disk bed of experiments/bench/settled.yaml, tiled along x
for 100,000 and 1,000,000), physics (full: friction + rolling resistance + damping; friction:
no rolling resistance; frictionless: normal spring-dashpot only) and thread count, it runs
`dssi run` and, with the same bed, contact law, dt and step count, Debian's LAMMPS (`lmp`, MPI
ranks = threads). It reports particle-steps per second (stepping only: dssi's phase times,
LAMMPS's loop time), dssi's time per step split into search / forces / update, and the peak
memory (max RSS) of each process, as medians over --reps runs. Memory per particle is the
marginal cost between the two largest sizes. Results: DIR/bench.json and DIR/bench.md.
The machine is shared: quote the ratios, measured side by side, not the absolute rates.

Before and after every run on more than one thread or rank it measures how long a cache line
takes to go between the two CPUs and back (tools/core_round_trip.c, built here with `cc`), and
reports the median per row: on this VM it is about 110 ns at some minutes and 450-500 ns at
others, and 2-thread runs move with it (docs/performance.md, "The 2-thread noise is the host's
core-to-core latency"). A row whose runs saw both is flagged "mixed".
"""
import argparse
import atexit
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIZES = {"10k": 1, "100k": 10, "1m": 100, "10m": 1000}
# 4e7 particle-steps for the smaller two; 1m long enough for list rebuilds; 10m (about 3 GB,
# minutes a run: the scale table of docs/performance.md, without LAMMPS) as few as 1m
STEPS = {"10k": 4000, "100k": 600, "1m": 200, "10m": 200}
KN, GN = 1.0e6, 1375.2
LAMMPS_PSTYLE = {"full": "granular_rolling", "friction": "hooke_history", "frictionless": "hooke_nofric"}


def dssi_scene(tiles, physics, steps, csv_path):
    with open(os.path.join(ROOT, "experiments", "bench", "settled.yaml")) as f:
        s = f.read()
    s = s.replace("count: 125, radius: 0.005, fixed: true", f"count: {125 * tiles}, radius: 0.005, fixed: true")
    s = s.replace("start: [1.2605, 0.005]", f"start: [{1.25 * tiles + 0.0105}, 0.005]")
    s = s.replace("file: settled_10k.csv}", f"file: {csv_path}, tile_x: [{tiles}, 1.25]}}")
    s = s.replace("steps: 2000", f"steps: {steps}")
    s = s.replace("every: 1.0e-3", f"every: {steps * 1e-5}")
    if physics == "friction":
        s = s.replace("mu_r: 0.1, rolling: epsd", "mu_r: 0, rolling: none")
    elif physics == "frictionless":
        s = s.replace("k_t: 285714.2857142857, c_t: 67.5, mu_t: 0.4,", "k_t: 0, c_t: 0, mu_t: 0,")
        s = s.replace("mu_r: 0.1, rolling: epsd", "mu_r: 0, rolling: none")
    return s


def lammps_data(csv_path, tiles, path):
    """The bed as a LAMMPS data file (atom_style sphere: id type diameter density x y z)."""
    rows = []
    with open(csv_path) as f:
        next(f)
        for line in f:
            x, y, d = (float(v) for v in line.split(","))
            rows.append((x, y, d))
    with open(path, "w") as f:
        n = len(rows) * tiles
        f.write(f"dssi bench bed\n\n{n} atoms\n1 atom types\n\n0 {1.25 * tiles} xlo xhi\n0 1.375 ylo yhi\n"
                "-0.005 0.005 zlo zhi\n\nAtoms # sphere\n\n")
        k = 1
        for t in range(tiles):
            for x, y, d in rows:
                # LAMMPS reads density with the sphere formula: m = rho 4/3 pi r^3; we want
                # m = 2500 pi r^2 (a disk 1 m thick)
                r = d / 2
                rho = 2500 * r * r / (4.0 / 3.0 * r ** 3)
                f.write(f"{k} 1 {d!r} {rho!r} {x + 1.25 * t!r} {y!r} 0\n")
                k += 1


def lammps_data_with_walls(csv_path, path):
    """The 10,000-disk bed plus dssi's floor and walls (type 2) of experiments/bench/settled.yaml."""
    rows = []
    with open(csv_path) as f:
        next(f)
        for line in f:
            rows.append(tuple(float(v) for v in line.split(",")))
    walls = [(0.005 + 0.01 * i, -0.005) for i in range(125)]
    walls += [(-0.0105, 0.005 + 0.01 * j) for j in range(100)] + [(1.2605, 0.005 + 0.01 * j) for j in range(100)]
    with open(path, "w") as f:
        f.write(f"dssi bench bed with walls\n\n{len(rows) + len(walls)} atoms\n2 atom types\n\n-0.03 1.28 xlo xhi\n"
                "-0.02 1.4 ylo yhi\n-0.005 0.005 zlo zhi\n\nAtoms # sphere\n\n")
        k = 1
        for (x, y, d) in rows + [(x, y, 0.01) for x, y in walls]:
            r = d / 2
            rho = 2500 * r * r / (4.0 / 3.0 * r ** 3)
            f.write(f"{k} {1 if k <= len(rows) else 2} {d!r} {rho!r} {x!r} {y!r} 0\n")
            k += 1


def check_physics(exe, csv_path, physics_list, steps, work):
    """Both engines, one geometry: mean coordination number and kinetic energy over time."""
    data = os.path.join(work, "walls.data")
    lammps_data_with_walls(csv_path, data)
    print("| physics | t (s) | kinetic energy dssi (J) | LAMMPS (J) | Z dssi | Z LAMMPS |\n|---|---|---|---|---|---|")
    for physics in physics_list:
        scene = os.path.join(work, f"check_{physics}.yaml")
        with open(scene, "w") as f:
            f.write(dssi_scene(1, physics, steps, csv_path).replace(f"every: {steps * 1e-5}", "every: 0.02"))
        out = os.path.join(work, "run")
        subprocess.run([exe, "run", scene, "-o", out, "-t", "2"], capture_output=True, check=True)
        with open(os.path.join(out, "series.csv")) as f:
            lines = f.read().strip().splitlines()
        head = lines[0].split(",")
        dssi = {round(float(l.split(",")[0]), 4): (float(l.split(",")[head.index("kinetic_energy")]),
                                                   2 * float(l.split(",")[head.index("contacts")]) / 10000)
                for l in lines[1:]}
        p = subprocess.run(["mpirun", "--allow-run-as-root", "-np", "2", "lmp", "-in",
                            os.path.join(ROOT, "tools", "lammps", "same_geometry.in"), "-var", "data", data,
                            "-var", "nrun", str(steps), "-var", "pstyle", LAMMPS_PSTYLE[physics], "-log", "none",
                            "-echo", "none"], capture_output=True, text=True, cwd=work)
        if p.returncode != 0:
            raise SystemExit(f"lammps failed: {p.stdout[-1500:]}")
        rows = re.findall(r"^\s*(\d+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s*$", p.stdout, re.M)
        for step, ke, erot, z in rows:
            t = round(int(step) * 1e-5, 4)
            if t in dssi and int(step) > 0:
                d_ke, d_z = dssi[t]
                print(f"| {physics} | {t:g} | {d_ke:.4g} | {float(ke) + float(erot):.4g} | {d_z:.3f} | {float(z):.3f} |", flush=True)


def max_rss_kb(stderr):
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", stderr)
    return int(m.group(1)) if m else None


def build_round_trip(work):
    """tools/core_round_trip.c built into WORK, or None where there is no C compiler."""
    exe = os.path.join(work, "core_round_trip")
    src = os.path.join(ROOT, "tools", "core_round_trip.c")
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc or subprocess.run([cc, "-O2", "-pthread", src, "-o", exe]).returncode != 0:
        print("bench: no C compiler for tools/core_round_trip.c; the core round trip is not measured", file=sys.stderr)
        return None
    return exe


def round_trip_ns(exe):
    if exe is None:
        return None
    p = subprocess.run([exe], capture_output=True, text=True)
    return float(p.stdout) if p.returncode == 0 else None


def with_round_trip(exe, parallel, run):
    """run(), and where it is parallel the core round trip just before and just after it."""
    before = round_trip_ns(exe) if parallel else None
    r = run()
    after = round_trip_ns(exe) if parallel else None
    r["round_trip_ns"] = [x for x in (before, after) if x is not None]
    return r


# a round trip at or above this is the far state (the host put the vCPUs apart): this VM's two
# states lie near 100 and 480 ns (tools/watch_round_trip.sh uses the same line)
FAR_ROUND_TRIP_NS = 250.0


def round_trip_state(trips):
    """near, far, or mixed for round trips on both sides of the line; None for none."""
    if not trips:
        return None
    far = [x >= FAR_ROUND_TRIP_NS for x in trips]
    return "far" if all(far) else "near" if not any(far) else "mixed"


def round_trip_label(runs):
    seen = [x for r in runs for x in r.get("round_trip_ns", [])]
    return f"{statistics.median(seen):.0f} ({round_trip_state(seen)})" if seen else "-"


def run_dssi(exe, scene_path, out, threads, bed_disks):
    # pinned: a benchmark's "2 threads" is two threads, not what the runner's tuner would pick
    cmd = ["/usr/bin/time", "-v", exe, "run", scene_path, "-o", out, "-t", str(threads), "--fixed-threads"]
    p = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS=str(threads)))
    if p.returncode != 0:
        raise SystemExit(f"dssi failed: {p.stderr[-2000:]}")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    ph = s["phase_time_s"]
    stepping = ph["search"] + ph["forces"] + ph["update"]
    moving = bed_disks  # the fixed floor and wall disks are not counted (LAMMPS has none)
    with open(os.path.join(out, "series.csv")) as f:
        last = f.read().strip().splitlines()
    head, tail = last[0].split(","), last[-1].split(",")
    ke, contacts = float(tail[head.index("kinetic_energy")]), float(tail[head.index("contacts")])
    return {"Z": 2 * contacts / moving, "kinetic_energy": ke,
            "pss": moving * s["steps"] / stepping, "search": ph["search"] / s["steps"],
            "forces": ph["forces"] / s["steps"], "update": ph["update"] / s["steps"],
            "rss_kb": max_rss_kb(p.stderr), "end_rss_kb": s.get("resident_memory_bytes", 0) / 1024,
            "particles": moving, "steps": s["steps"], "builds": s["contact_list_builds"]}


def run_lammps(data, physics, steps, ranks, workdir):
    deck = os.path.join(workdir, "bench.in")
    ref = os.path.join(ROOT, "..", "shared", "reference", "lammps")
    if not os.path.exists(deck):
        for f in ("bench_settled2d.in", "physics2d.in"):
            shutil.copy(os.path.join(ref, f), workdir)
        shutil.copy(os.path.join(workdir, "bench_settled2d.in"), deck)
    cmd = ["/usr/bin/time", "-v", "mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "lmp",
           "-in", deck, "-var", "D", workdir, "-var", "data", data, "-var", "rep", "1", "-var", "nwarm", "0",
           "-var", "nrun", str(steps), "-var", "pstyle", LAMMPS_PSTYLE[physics], "-log", "none", "-echo", "none"]
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=workdir)
    if p.returncode != 0:
        raise SystemExit(f"lammps failed: {p.stdout[-1500:]} {p.stderr[-1500:]}")
    z = re.search(r"BENCH_END Z=([0-9.eE+-]+)", p.stdout)
    # the last thermo row of the measured run: step atoms ke c_erot
    rows = re.findall(r"^\s*(\d+)\s+(\d+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+)\s*$", p.stdout, re.M)
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", p.stdout)
    # the measured segment: the run of nrun steps (the deck also runs 0-step warm-up and report runs)
    t, n_steps, atoms = [l for l in loops if int(l[1]) == steps][-1]
    rss = max_rss_kb(p.stderr)  # of mpirun's largest child (one rank)
    return {"pss": int(atoms) * int(n_steps) / float(t), "rss_kb": rss, "particles": int(atoms), "steps": int(n_steps),
            "Z": float(z.group(1)) if z else None,
            "kinetic_energy": float(rows[-1][2]) + float(rows[-1][3]) if rows else None}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", default=["10k", "100k"], choices=list(SIZES))
    ap.add_argument("--physics", nargs="+", default=["full", "friction", "frictionless"], choices=list(LAMMPS_PSTYLE))
    ap.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--no-lammps", action="store_true")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "release", "dssi"))
    ap.add_argument("-o", "--out", default=os.path.join(ROOT, "out", "bench"))
    ap.add_argument("--check", action="store_true", help="compare the physics: Z and kinetic energy after --steps")
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--scenes-only", metavar="DIR", help="write the dssi scenes (SIZE_PHYSICS.yaml) to DIR and stop")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="dssi_bench_")
    # the scenes and LAMMPS's data files go with the run, however it ends (--scenes-only and
    # --check returned early and left them, as did an interrupted run)
    atexit.register(shutil.rmtree, work, ignore_errors=True)
    csv_path = os.path.join(ROOT, "experiments", "bench", "settled_10k.csv")
    rt_exe = None if a.scenes_only or a.check else build_round_trip(work)
    if a.scenes_only:
        os.makedirs(a.scenes_only, exist_ok=True)
        for size in a.sizes:
            for physics in a.physics:
                with open(os.path.join(a.scenes_only, f"{size}_{physics}.yaml"), "w") as f:
                    f.write(dssi_scene(SIZES[size], physics, STEPS[size], csv_path))
        return 0
    if a.check:
        check_physics(a.exe, csv_path, a.physics, a.steps, work)
        return 0
    results = []
    for size in a.sizes:
        tiles = SIZES[size]
        data = os.path.join(work, f"bed_{size}.data")
        if not a.no_lammps:
            lammps_data(csv_path, tiles, data)
        scenes = {}
        for physics in a.physics:
            scenes[physics] = os.path.join(work, f"{size}_{physics}.yaml")
            with open(scenes[physics], "w") as f:
                f.write(dssi_scene(tiles, physics, STEPS[size], csv_path))
        # Each repetition runs every case in turn, both engines back to back, so that every ratio
        # (dssi / LAMMPS, frictionless / full, 2 threads / 1) is taken between runs minutes apart
        # at most, under the same load.
        d_runs = {(ph, t): [] for ph in a.physics for t in a.threads}
        l_runs = {(ph, t): [] for ph in a.physics for t in a.threads}
        for rep in range(a.reps):
            for physics in a.physics:
                for threads in a.threads:
                    d_runs[physics, threads].append(with_round_trip(rt_exe, threads > 1, lambda: run_dssi(
                        a.exe, scenes[physics], os.path.join(work, "run"), threads, 10000 * tiles)))
                    if not a.no_lammps:
                        l_runs[physics, threads].append(with_round_trip(rt_exe, threads > 1, lambda: run_lammps(
                            data, physics, STEPS[size], threads, work)))
        for physics in a.physics:
            for threads in a.threads:
                d, l = d_runs[physics, threads], l_runs[physics, threads]
                row = {"size": size, "physics": physics, "threads": threads,
                       "particles": d[0]["particles"], "steps": d[0]["steps"], "dssi_builds": d[0]["builds"]}
                for k in ("pss", "search", "forces", "update", "rss_kb", "end_rss_kb"):
                    row["dssi_" + k] = statistics.median(r[k] for r in d)
                # each run's rate beside its round trips, to split a mixed row by state afterwards
                row["dssi_pss_runs"] = [r["pss"] for r in d]
                row["dssi_round_trip_ns"] = [r["round_trip_ns"] for r in d]
                row["dssi_round_trip"] = round_trip_label(d)
                if l:
                    row["lammps_pss"] = statistics.median(r["pss"] for r in l)
                    row["lammps_rss_kb"] = statistics.median(r["rss_kb"] for r in l)
                    row["lammps_pss_runs"] = [r["pss"] for r in l]
                    row["lammps_round_trip_ns"] = [r["round_trip_ns"] for r in l]
                    row["lammps_round_trip"] = round_trip_label(l)
                    row["ratio"] = statistics.median(x["pss"] / y["pss"] for x, y in zip(d, l))
                if "full" in a.physics and physics != "full":
                    row["over_full"] = statistics.median(
                        x["pss"] / y["pss"] for x, y in zip(d, d_runs["full", threads]))
                if threads != min(a.threads):
                    row["speedup"] = statistics.median(
                        x["pss"] / y["pss"] for x, y in zip(d, d_runs[physics, min(a.threads)]))
                results.append(row)
                print(json.dumps(row), flush=True)
    with open(os.path.join(a.out, "bench.json"), "w") as f:
        json.dump(results, f, indent=1)
    lines = ["| disks | physics | threads | steps (dssi list builds) | dssi M particle-steps/s | LAMMPS M | dssi / LAMMPS | dssi / its full physics | dssi 2 threads / 1 | search / forces / update (us per step) | dssi max RSS (MB) | LAMMPS max RSS per rank (MB) | core round trip, dssi / LAMMPS (ns) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        lam = f"{r['lammps_pss'] / 1e6:.2f}" if "lammps_pss" in r else "-"
        ratio = f"{r['ratio']:.1f}x" if "ratio" in r else "-"
        lrss = f"{r['lammps_rss_kb'] / 1024:.0f}" if r.get("lammps_rss_kb") else "-"
        over = f"{r['over_full']:.2f}" if "over_full" in r else "-"
        speedup = f"{r['speedup']:.2f}" if "speedup" in r else "-"
        lines.append(f"| {r['particles']} | {r['physics']} | {r['threads']} | {r['steps']} ({r['dssi_builds']}) | {r['dssi_pss'] / 1e6:.2f} | {lam} | {ratio} | {over} | {speedup} | "
                     f"{r['dssi_search'] * 1e6:.0f} / {r['dssi_forces'] * 1e6:.0f} / {r['dssi_update'] * 1e6:.0f} | "
                     f"{r['dssi_rss_kb'] / 1024:.0f} | {lrss} | {r['dssi_round_trip']} / {r.get('lammps_round_trip', '-')} |")
    # marginal memory per particle between the two largest sizes, one thread, full physics
    one = {r["particles"]: r for r in results if r["threads"] == min(a.threads) and r["physics"] == a.physics[0]}
    if len(one) >= 2:
        n1, n2 = sorted(one)[-2:]
        per = (one[n2]["dssi_rss_kb"] - one[n1]["dssi_rss_kb"]) * 1024 / (n2 - n1)
        steady = (one[n2]["dssi_end_rss_kb"] - one[n1]["dssi_end_rss_kb"]) * 1024 / (n2 - n1)
        lines.append(f"\ndssi memory per extra particle ({a.physics[0]}, {n1} -> {n2} disks): {per:.0f} bytes at the peak "
                     f"(max RSS), {steady:.0f} bytes at the end of the run (resident, contacts included)")
        if "lammps_rss_kb" in one[n2]:
            lper = (one[n2]["lammps_rss_kb"] - one[n1]["lammps_rss_kb"]) * 1024 / (n2 - n1)
            lines.append(f"LAMMPS memory per extra particle (one rank): {lper:.0f} bytes")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, "bench.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    sys.exit(main())
