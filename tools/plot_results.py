#!/usr/bin/python3
"""Regenerates the figures of docs/results.md from a reproduction (tools/reproduce.py).

    tools/plot_results.py [--out out/reproduce/full] [--snapshots]

Each time-history or profile figure is drawn from the seed-1 job of its chain's matrix (one
realisation, as its caption says); each matrix figure from the matrix's summary table (mean and
sd over the seeds). --snapshots also runs the two scenes whose particle snapshots are figures
(study 1 with its own seed, study 5 on the seed-1 bed) with VTK frames, and draws them.
Uses Debian's python3-matplotlib (/usr/bin/python3), through the plot_*.py tools beside it.
"""
import argparse
import csv
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIG = ROOT / "docs" / "figures"


def job_dir(out, chain, **where):
    """The job directory of the first ok row of chain's results.csv matching `where`."""
    with open(Path(out) / chain / "results.csv", newline="") as f:
        for r in csv.DictReader(f):
            if r["status"] == "ok" and all(float(r[k]) == float(v) for k, v in where.items()):
                return Path(out) / chain / "jobs" / r["job_id"]
    raise SystemExit(f"plot_results: no ok job in {chain} with {where}")


def tool(name, *args):
    cmd = [sys.executable, str(ROOT / "tools" / name), *map(str, args)]
    print("$", " ".join(str(c) for c in cmd), flush=True)
    subprocess.check_call(cmd, cwd=ROOT)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(ROOT / "out" / "reproduce" / "full"))
    ap.add_argument("--dssi", default=str(ROOT / "build" / "release" / "dssi"))
    ap.add_argument("--snapshots", action="store_true")
    a = ap.parse_args()
    out = a.out

    rf = job_dir(out, "rigid_foundation", seed=1)
    tool("plot_series.py", rf / "series.csv", "group.foundation.uy", "--scale", 1000, "--ylabel",
         "foundation uy (mm)", "--title", "Study 4, bed seed 1", "-o", FIG / "study4_foundation_uy.png")
    tool("plot_series.py", rf / "series.csv", "group.foundation.uy", "--scale", 1000, "--ylabel",
         "foundation uy (mm)", "--from", 0.3, "--to", 1.5, "--title", "Study 4, free vibration window, bed seed 1",
         "-o", FIG / "study4_free_vibration.png")
    tool("plot_profile.py", rf / "profile.csv", "--half-width", 0.05, "--title", "Study 4: top layer, bed seed 1",
         "-o", FIG / "study4_top_layer.png")
    le = job_dir(out, "large_excitation", seed=1)
    tool("plot_series.py", le / "series.csv", "group.foundation.uy", "--scale", 1000, "--ylabel",
         "foundation uy (mm)", "--title", "Study 5, bed seed 1", "-o", FIG / "study5_large_excitation.png")
    se = job_dir(out, "small_excitation", seed=1)
    tool("plot_series.py", se / "series.csv", "group.foundation.uy", "--scale", 1000, "--ylabel",
         "foundation uy (mm)", "--from", 1.0, "--title", "Study 6 from 1 s (the sine starts at 0.4 s), bed seed 1",
         "-o", FIG / "study6_small_excitation.png")
    for load in (825, 1650):
        ff = job_dir(out, "footing", seed=1, load=load)
        tool("plot_profile.py", ff / "profile.csv", "--half-width", 0.05, "--title",
             f"Study 3: {load} N, bed seed 1", "-o", FIG / f"study3_profile_{load}.png")
    inc = job_dir(out, "footing_increment", seed=1, preload=1650)
    tool("plot_profile.py", inc / "profile.csv", "--half-width", 0.05, "--title",
         "Study 3: 82.5 N increment after 1650 N, bed seed 1", "-o", FIG / "fig8_increment_1650.png")
    unl = job_dir(out, "footing_unloading", seed=1, preload=1650)
    tool("plot_profile.py", unl / "profile.csv", "--half-width", 0.05, "--title",
         "Study 3: 82.5 N taken off after 1650 N, bed seed 1", "-o", FIG / "study3_unloading_1650.png")
    for load in (825, 1650):
        th = job_dir(out, "footing_thickness", seed=1, thickness=10, load=load)
        tool("plot_profile.py", th / "profile.csv", "--half-width", 0.05, "--title",
             f"Study 3: {load} N on a slab 10 m thick, first loading, bed seed 1",
             "-o", FIG / f"study3_thickness10_{load}.png")

    tool("plot_matrix.py", Path(out) / "poisson_random", "convergence", "poisson_ratio", "poisson_ratio_affine",
         "--logx", "--hline", 0.305, "paper", "-o", FIG / "fig6_random.png")
    tool("plot_matrix.py", Path(out) / "poisson_hexagonal", "convergence", "poisson_ratio_affine", "poisson_ratio",
         "--logx", "--hline", 0.2308, "lattice formula", "-o", FIG / "fig6_hexagonal.png")
    tool("plot_matrix.py", Path(out) / "poisson_random_periodic", "convergence", "poisson_ratio",
         "--logx", "--hline", 0.305, "paper", "-o", FIG / "fig6_random_periodic.png")
    tool("plot_matrix.py", Path(out) / "poisson_hexagonal_periodic", "convergence", "poisson_ratio",
         "--logx", "--hline", 0.2308, "lattice formula", "-o", FIG / "fig6_hexagonal_periodic.png")
    tool("plot_matrix.py", Path(out) / "poisson_random_flat", "convergence", "poisson_ratio", "poisson_ratio_affine",
         "--logx", "--hline", 0.305, "paper", "-o", FIG / "fig6_random_flat.png")
    tool("plot_matrix.py", Path(out) / "stiffness_ratio", "stiffness", "natural_frequency_fft",
         "natural_frequency_zero_crossings", "--logx", "-o", FIG / "matrix_stiffness_ratio.png")
    tool("plot_matrix.py", Path(out) / "frequency_sweep", "response", "steady_amplitude", "--scale", 1e6,
         "--ylabel", "steady amplitude (um)", "-o", FIG / "matrix_frequency_sweep.png")

    if a.snapshots:
        snap = Path(out) / "snapshots"
        if not (snap / "barrier" / "summary.json").exists():
            subprocess.check_call([a.dssi, "run", "experiments/barrier/scene.yaml", "-o", str(snap / "barrier")], cwd=ROOT)
        tool("plot_snapshot.py", *[snap / "barrier" / "vtk" / f"particles_{k:06d}.vtp" for k in (4, 20, 34)],
             "--labels", "t = 2 s", "t = 10 s", "t = 17 s", "--xlim", -0.02, 0.72, "--ylim", -0.28, 0.52, "-o", FIG / "study1_barrier.png")
        job = job_dir(out, "large_excitation", seed=1)
        # the job's scene names its bed's state relative to the job: make it absolute, so that
        # the copy lives with the snapshots and the matrix's own directory is left as it was
        scene = (job / "scene.yaml").read_text().replace("file: ../", f"file: {job.parent}/")
        if "vtk:" not in scene:
            scene += "vtk: {every: 0.02, contacts: true}\n"
        snap.mkdir(parents=True, exist_ok=True)
        (snap / "large_excitation.yaml").write_text(scene)
        if not (snap / "large_excitation" / "summary.json").exists():
            subprocess.check_call([a.dssi, "run", str(snap / "large_excitation.yaml"), "-o",
                                   str(snap / "large_excitation")], cwd=ROOT)
        # at rest before the lift-off, in flight, just after landing, and at the end
        res = json.loads((snap / "large_excitation" / "summary.json").read_text())["results"]
        up, down = res["first_lift_off"]["value"], res["first_re_contact"]["value"]
        frames = sorted((snap / "large_excitation" / "vtk").glob("particles_*.vtp"))
        times = [up - 0.1, 0.5 * (up + down), down + 0.04, 1e9]
        picks = [frames[min(len(frames) - 1, round(t / 0.02))] for t in times]
        labels = [f"t = {0.02 * frames.index(f):.2f} s" for f in picks]
        tool("plot_snapshot.py", *picks, "--labels", *labels, "--xlim", -0.02, 0.62, "--ylim", -0.02, 0.5, "-o",
             FIG / "fig12c_snapshots.png")


if __name__ == "__main__":
    main()
