#!/usr/bin/env python3
"""Tests of tools/reproduce.py against a stand-in dssi that writes a matrix's results.csv.

Run by ctest (tests/CMakeLists.txt) and on its own: python3 tools/test_reproduce.py
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import reproduce  # noqa: E402

# A stand-in for `dssi matrix run M -o DIR`: one row per seed, the values given in the
# environment (FAKE_VALUES, a JSON list of steady frequencies), "failed" where a value is null.
FAKE_DSSI = r'''#!/usr/bin/env python3
import json, os, sys
out = sys.argv[sys.argv.index("-o") + 1]
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "results.csv"), "w") as f:
    f.write("job_id,seed,status,steady_amplitude,steady_frequency,steady_phase,error\n")
    for k, v in enumerate(json.loads(os.environ["FAKE_VALUES"])):
        if v is None:
            f.write(f"j{k},{k + 1},failed,,,,blow-up at step 12\n")
        else:
            f.write(f"j{k},{k + 1},ok,7.5e-5,{v},-1.0,\n")
'''


class Statistics(unittest.TestCase):
    def test_band_is_the_student_prediction_interval(self):
        # recorded 3 seeds, mean 10, sd 1; a new mean of 3: half-width t(0.995, 2) sqrt(2 / 3)
        m = reproduce.Metric("k", "k", "-", None)
        lo, hi = reproduce.band({"mean": 10.0, "sd": 1.0, "n": 3}, 3, m)
        self.assertAlmostEqual(hi - 10.0, 9.925 * math.sqrt(2 / 3), places=9)
        self.assertAlmostEqual(10.0 - lo, hi - 10.0, places=12)

    def test_one_realisation_is_held_to_its_floor(self):
        m = reproduce.Metric("k", "k", "-", None, rel_floor=1e-6)
        lo, hi = reproduce.band({"mean": 2.0, "sd": 0.0, "n": 1}, 1, m)
        self.assertAlmostEqual(hi - 2.0, 2e-6, places=15)

    def test_sample_sd(self):
        mean, sd, n = reproduce.stats([1.0, 2.0, 3.0])
        self.assertEqual((mean, sd, n), (2.0, 1.0, 3))

    def test_resonance_peak_of_a_parabola(self):
        # amplitude 1 - (r - 1.1)^2 sampled at 0.9, 1.0, 1.2: the parabola's vertex is exact
        rows = [{"ratio": r, "steady_amplitude": 1 - (r - 1.1) ** 2} for r in (0.5, 0.9, 1.0, 1.2, 2.0)]
        self.assertAlmostEqual(reproduce.peak_ratio(rows), 1.1, places=12)


class DocBlocks(unittest.TestCase):
    """--write-docs fills per-seed and matrix blocks from a run's directory."""
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="dssi_blocks_"))
        self.addCleanup(shutil.rmtree, self.dir, ignore_errors=True)
        (self.dir / "chain").mkdir()
        (self.dir / "chain" / "results.csv").write_text(
            "job_id,load,seed,status,x,y\n"
            "a,825,1,ok,1.0,2e-6\nb,825,2,ok,3.0,4e-6\nc,1650,1,ok,9.0,9e-6\nd,1650,2,ok,9.0,9e-6\n")
        (self.dir / "chain" / "tables.md").write_text(
            "# m: summary tables\n\n### first\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n### second\n\n| c |\n")

    def test_seeds_block_filters_scales_and_averages(self):
        text = "before\n<!-- seeds chain load=825 x y*1e6:um -->\nstale\n<!-- /seeds -->\nafter\n"
        out = reproduce.fill_blocks(text, self.dir)
        self.assertIn("| quantity | seed 1 | seed 2 | mean +- sd |", out)
        self.assertIn("| x | 1 | 3 | 2 +- 1.4 |", out)      # mean 2, sd sqrt(2)
        self.assertIn("| y (um) | 2 | 4 | 3 +- 1.4 um |", out)
        self.assertNotIn("stale", out)
        self.assertTrue(out.startswith("before\n") and out.endswith("<!-- /seeds -->\nafter\n"))

    def test_seeds_block_rows_of_their_own_filter(self):
        out = reproduce.fill_blocks("<!-- seeds chain x@load=825 x@load=1650 -->\n<!-- /seeds -->\n", self.dir)
        self.assertIn("| x, load = 825 | 1 | 3 | 2 +- 1.4 |", out)
        self.assertIn("| x, load = 1650 | 9 | 9 | 9 +- 0 |", out)

    def test_matrix_block_takes_one_table(self):
        text = "<!-- matrix chain first -->\nold\n<!-- /matrix -->\n"
        out = reproduce.fill_blocks(text, self.dir)
        self.assertIn("| a | b |\n|---|---|\n| 1 | 2 |\n<!-- /matrix -->", out)
        self.assertNotIn("| c |", out)

    def test_a_missing_column_or_table_is_an_error(self):
        with self.assertRaises(KeyError):
            reproduce.fill_blocks("<!-- seeds chain nonesuch -->\n<!-- /seeds -->\n", self.dir)
        with self.assertRaises(ValueError):
            reproduce.fill_blocks("<!-- matrix chain third -->\n<!-- /matrix -->\n", self.dir)

    def test_only_the_chains_run_are_refilled(self):
        text = ("<!-- matrix chain first -->\nold\n<!-- /matrix -->\n"
                "<!-- matrix other first -->\nkept\n<!-- /matrix -->\n")
        out = reproduce.fill_blocks(text, self.dir, ["chain"])
        self.assertIn("| 1 | 2 |\n<!-- /matrix -->", out)
        self.assertIn("<!-- matrix other first -->\nkept\n<!-- /matrix -->", out)   # no run of `other`: left alone


class PartialTable(unittest.TestCase):
    """--write-docs with --only: the chains run replace their own rows, the others stay."""
    old = ("Reproduction (full): ... took 148 min.\n\n| study | quantity | dssi | n |\n|---|---|---|---|\n"
           "| 1: repose | angle | 19.0 | 5 |\n| sweep | resonance | 0.99 | 3 |\n")

    def test_rows_replaced_in_place_and_the_refresh_said(self):
        new = "Reproduction (full): ... took 9 min.\n\n| study | quantity | dssi | n |\n|---|---|---|---|\n| sweep | resonance | 0.98 | 3 |\n"
        out = reproduce.merge_rows(self.old, new, ["frequency_sweep"])
        self.assertTrue(out.startswith("Reproduction (full): ... took 148 min.\n"))
        self.assertIn("| 1: repose | angle | 19.0 | 5 |\n| sweep | resonance | 0.98 | 3 |\n", out)
        self.assertNotIn("0.99", out)
        self.assertEqual(out.count("Rows of frequency_sweep refreshed"), 1)
        # a second refresh replaces the line instead of adding one, and keeps the chains named
        again = reproduce.merge_rows(out, new.replace("sweep", "1: repose").replace("resonance", "angle"), ["barrier"])
        self.assertEqual(again.count("refreshed"), 1)
        self.assertIn("Rows of frequency_sweep, barrier refreshed", again)
        self.assertEqual(reproduce.merge_rows(again, new, ["frequency_sweep"]), again)   # a rerun changes nothing

    def test_a_row_the_table_lacks_is_an_error(self):
        new = "| study | quantity | dssi | n |\n|---|---|---|---|\n| new | thing | 1 | 1 |\n"
        with self.assertRaises(ValueError):
            reproduce.merge_rows(self.old, new, ["new"])


class Command(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="dssi_reproduce_"))
        self.addCleanup(shutil.rmtree, self.dir, ignore_errors=True)
        self.fake = self.dir / "dssi"
        self.fake.write_text(FAKE_DSSI)
        self.fake.chmod(0o755)
        self.expected = self.dir / "expected.json"

    def run_tool(self, values, *extra):
        env = dict(os.environ, FAKE_VALUES=json.dumps(values))
        cmd = [sys.executable, str(HERE / "reproduce.py"), "--fast", "--only", "small_excitation",
               "--dssi", str(self.fake), "--out", str(self.dir / "out"), "--expected", str(self.expected),
               *extra]
        return subprocess.run(cmd, env=env, capture_output=True, text=True)

    def record(self):
        r = self.run_tool([1.92, 1.93, 1.91], "--record")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        rec = json.loads(self.expected.read_text())["fast"]["small_excitation.steady_frequency"]
        self.assertAlmostEqual(rec["mean"], 1.92, places=12)
        self.assertAlmostEqual(rec["sd"], 0.01, places=12)

    def test_in_band_passes_and_says_so(self):
        self.record()
        r = self.run_tool([1.925, 1.93, 1.915])
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("reproduce: 3 passed, 0 failed", r.stdout)
        table = (self.dir / "out" / "reproduction.md").read_text()
        self.assertIn("steady response frequency", table)

    def test_out_of_band_fails(self):
        self.record()
        # half-width 9.925 * 0.01 * sqrt(2/3) = 0.081 Hz: a mean of 2.02 is outside
        r = self.run_tool([2.02, 2.02, 2.02])
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("OUT OF BAND", r.stdout)

    def test_a_failed_run_fails(self):
        self.record()
        r = self.run_tool([1.92, None, 1.92])
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("FAILED job j1: blow-up at step 12", r.stdout)

    def test_no_reference_fails(self):
        r = self.run_tool([1.92, 1.93, 1.91])
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("no reference", r.stdout)

    def test_record_with_an_earlier_run_pools_its_beds(self):
        # an earlier run's beds (say, of the other particle order) join this run's in the reference
        self.run_tool([1.90, 1.90, 1.90], "--record")
        earlier = self.dir / "earlier"
        (self.dir / "out").rename(earlier)
        r = self.run_tool([1.92, 1.93, 1.91], "--record", "--record-with", str(earlier))
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        rec = json.loads(self.expected.read_text())["fast"]["small_excitation.steady_frequency"]
        self.assertEqual(rec["n"], 6)
        self.assertAlmostEqual(rec["mean"], 1.91, places=12)
        # sd of (1.92, 1.93, 1.91, 1.90, 1.90, 1.90) about 1.91: sqrt((1 + 4 + 0 + 3) e-4 / 5)
        self.assertAlmostEqual(rec["sd"], math.sqrt(8e-4 / 5), places=12)

    def test_record_with_needs_record(self):
        r = self.run_tool([1.92], "--record-with", str(self.dir))
        self.assertEqual(r.returncode, 2)
        self.assertIn("--record-with needs --record", r.stderr)

    def test_unknown_chain_is_a_usage_error(self):
        cmd = [sys.executable, str(HERE / "reproduce.py"), "--only", "nonesuch", "--dssi", str(self.fake)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown chain nonesuch", r.stderr)


if __name__ == "__main__":
    unittest.main()
