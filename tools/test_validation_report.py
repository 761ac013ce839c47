#!/usr/bin/env python3
"""Tests of tools/validation_report.py on fake study folders (no solver runs).

    /usr/bin/python3 tools/test_validation_report.py          (or: -m unittest, from tools/)

Each test writes a study folder (study.csv and study.json as `slamsph study` writes them, for the
metrics of `tools/plot_bodies.py --reference similarity`) into a temporary directory, runs the
report as a subprocess and reads the numbers back from report.md: the least-squares order of
errors that fall exactly as h0², the Richardson estimate, the Pareto front and the knee of
constructed wall times, and exit status 2 for a missing or malformed study.csv.
"""

import csv
import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

TOOLS = Path(__file__).resolve().parent
REPORT = TOOLS / "validation_report.py"
CV = 13.83  # similarity Cv (docs/validation/reference/similarity_wedge30.csv)
COLUMNS = ["status", "particles", "steps", "wall_s", "particle_steps_per_s",
           "pair_interactions_per_s", "peak_memory_bytes", "errors.0.mean_abs_rel_error",
           "errors.0.mean_rel_error", "errors.0.n_samples", "errors.0.rel_error_of_mean",
           "errors.1.mean_abs_rel_error", "errors.1.mean_rel_error", "errors.1.n_samples",
           "errors.1.rel_error_of_mean", "mean_Cv_Fy", "mean_Cv_Fy_ghost"]


def error_at(h0):
    """The constructed error of Fy: -4 % at h0 = 4 mm, falling exactly as h0²."""
    return -0.04 * (h0 / 0.004) ** 2


def metric_cells(h0, wall_s):
    """study.csv cells after the grid keys of a completed run at h0 with the given wall time."""
    e, g = error_at(h0), 1.5 * error_at(h0)  # Fy and Fy_ghost, both second order
    return ["completed", 1000, 100, wall_s, 1e5 / wall_s, 1e7, 1e8, abs(e), e, 91, e, abs(g), g,
            91, g, CV * (1 + e), CV * (1 + g)]


def write_study(folder, grid, rows):
    """A study folder: study.csv with `rows` ([grid values], [cells]) and study.json."""
    folder.mkdir(parents=True)
    variants = []
    with (folder / "study.csv").open("w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["index"] + list(grid) + COLUMNS)
        for i, (values, cells) in enumerate(rows):
            out.writerow([i] + values + cells)
            name = "_".join(f"{k}={v}" for k, v in zip(grid, values))
            variants.append({"index": i, "folder": f"runs/{i}_{name}", "overrides": []})
    (folder / "study.json").write_text(json.dumps({
        "study_file": str(folder / "fake.toml"), "name": folder.name, "case": "fake_case.toml",
        "metrics": ["/usr/bin/python3", "tools/plot_bodies.py", "{run}", "--reference",
                    "similarity", "--window", "0.003", "0.012"],
        "set": {}, "grid": grid, "variants": variants}))


def run_report(studies, out, extra=()):
    """(exit status, stderr, report.md text or '') of the report over `studies`."""
    proc = subprocess.run([sys.executable, str(REPORT), "--studies", *map(str, studies), "--out",
                           str(out), *extra], capture_output=True, text=True, cwd=TOOLS.parent,
                          check=False)
    md = out / "report.md"
    return proc.returncode, proc.stderr, md.read_text() if md.is_file() else ""


def table_rows(md, first_cells):
    """Cells of the markdown table rows of `md` that start with the cells `first_cells`."""
    out = []
    for line in md.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and cells[:len(first_cells)] == first_cells:
            out.append(cells)
    return out


def line_with(md, prefix):
    """The first line of `md` that starts with `prefix`."""
    return next(line for line in md.splitlines() if line.startswith(prefix))


class ValidationReportTest(unittest.TestCase):
    """The report's orders, front, knee and input errors on constructed studies."""

    def setUp(self):
        """A temporary directory per test."""
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self):
        """Remove the temporary directory."""
        self.tmp.cleanup()

    def test_second_order_levels(self):
        """Errors ∝ h0² over 4, 2, 1 mm: order 2.00 (least squares and Richardson); wall times
        10, 30, 500 s: every run on the front, and the knee at 2 mm (4 → 2 mm costs √3 ≈ 1.7×
        per halving of the error, 2 → 1 mm √(500/30) ≈ 4.1× > 4×)."""
        levels = [(0.004, 10.0), (0.002, 30.0), (0.001, 500.0)]
        write_study(self.dir / "res", {"fluid.h0_m": [h for h, _ in levels]},
                    [([h], metric_cells(h, w)) for h, w in levels])
        rc, err, md = run_report([self.dir / "res"], self.dir / "report")
        self.assertEqual(rc, 0, err)
        for quantity in ("Fy", "Fy_ghost"):
            row, = table_rows(md, ["all runs", quantity])
            self.assertAlmostEqual(float(row[3].split()[0]), 2.0, delta=0.01)
            self.assertAlmostEqual(float(row[4].split()[0]), 2.0, delta=0.01)
            self.assertEqual(row[5], "+0.00 %")  # the extrapolated mean force is exact
        self.assertIn(": 0 (0.004), 1 (0.002), 2 (0.001).", line_with(md, "Pareto front"))
        self.assertTrue(line_with(md, "Knee: ").startswith("Knee: run 1 (`runs/1_fluid.h0_m="))
        factors = line_with(md, "Wall-time factor")
        self.assertIn("1.73×", factors)
        self.assertIn("4.08×", factors)
        cv_err = table_rows(md, ["0"])[0][9]  # Cv err Fy of the 4 mm run
        self.assertEqual(cv_err, "-4.00 %")
        for png in ("res_pareto.png", "res_convergence.png"):
            self.assertGreater((self.dir / "report" / png).stat().st_size, 1000)

    def test_dominated_runs_and_groups(self):
        """A second grid key whose runs cost twice as much for the same error: those runs are
        dominated, the front and knee are those of the cheaper group, each group's order is 2."""
        rows = []
        for h, w in ((0.004, 10.0), (0.002, 30.0), (0.001, 500.0)):
            for skin, factor in ((0.15, 1.0), (0.3, 2.0)):
                rows.append(([h, skin], metric_cells(h, factor * w)))
        write_study(self.dir / "two", {"fluid.h0_m": [0.004, 0.002, 0.001],
                                       "neighbours.skin_over_h0": [0.15, 0.3]}, rows)
        rc, err, md = run_report([self.dir / "two"], self.dir / "report")
        self.assertEqual(rc, 0, err)
        front = line_with(md, "Pareto front")
        self.assertTrue(front.endswith(": 0 (h0_m=0.004, skin_over_h0=0.15), 2 (h0_m=0.002, "
                                       "skin_over_h0=0.15), 4 (h0_m=0.001, skin_over_h0=0.15)."),
                        front)
        self.assertTrue(line_with(md, "Knee: ").startswith("Knee: run 2 ("))
        for skin in ("0.15", "0.3"):
            row, = table_rows(md, [f"neighbours.skin_over_h0={skin}", "Fy"])
            self.assertAlmostEqual(float(row[3].split()[0]), 2.0, delta=0.01)

    def test_ratio_not_constant_and_failed_run(self):
        """Levels 4, 2, 1.4 mm: the least-squares order is still 2.00, Richardson is refused
        (ratio not constant); a failed run is listed but neither fitted nor on the front."""
        levels = [(0.004, 10.0), (0.002, 30.0), (0.0014, 80.0)]
        rows = [([h], metric_cells(h, w)) for h, w in levels]
        rows.append(([0.001], ["failed"] + [""] * (len(COLUMNS) - 1)))
        write_study(self.dir / "odd", {"fluid.h0_m": [0.004, 0.002, 0.0014, 0.001]}, rows)
        rc, err, md = run_report([self.dir / "odd"], self.dir / "report")
        self.assertEqual(rc, 0, err)
        row, = table_rows(md, ["all runs", "Fy"])
        self.assertEqual(row[2], "4, 2, 1.4 (0, 1, 2)")
        self.assertAlmostEqual(float(row[3].split()[0]), 2.0, delta=0.01)
        self.assertIn("ratio not constant", row[4])
        self.assertEqual(table_rows(md, ["3"])[0][3], "failed")
        self.assertNotIn("3 (0.001)", line_with(md, "Pareto front"))

    def test_bad_study_csv_exits_2(self):
        """A missing study.csv, a missing column, a short row and a non-number: exit status 2."""
        missing = self.dir / "missing"
        missing.mkdir()
        write_study(self.dir / "ok", {"fluid.h0_m": [0.004]}, [([0.004], metric_cells(0.004, 1))])
        cases = {"missing": (missing, "missing")}
        text = (self.dir / "ok" / "study.csv").read_text().splitlines()
        for name, lines in (("no_wall", [text[0].replace(",wall_s,", ",wall,"), text[1]]),
                            ("short_row", [text[0], text[1].rsplit(",", 2)[0]]),
                            ("not_number", [text[0], text[1].replace(",completed,1000,",
                                                                     ",completed,many,")])):
            folder = self.dir / name
            folder.mkdir()
            (folder / "study.csv").write_text("\n".join(lines) + "\n")
            cases[name] = (folder, "malformed study.csv")
        for name, (folder, message) in cases.items():
            with self.subTest(name):
                rc, err, _ = run_report([self.dir / "ok", folder], self.dir / f"report_{name}")
                self.assertEqual(rc, 2, err)
                self.assertIn(message, err)
                self.assertIn(str(folder / "study.csv"), err)


    def test_findings_must_cite_existing_runs(self):
        """--findings: appended as written when every bullet cites an existing path; a bullet
        without a citation, or citing a missing path, is exit status 2 naming file and line;
        the study.csv is copied beside the report."""
        write_study(self.dir / "ok", {"fluid.h0_m": [0.004]}, [([0.004], metric_cells(0.004, 1))])
        good = self.dir / "good.md"
        good.write_text("## Findings\n\n- **Agrees.** Shown by\n  `tools/wagner.py`.\n")
        rc, err, md = run_report([self.dir / "ok"], self.dir / "r0", ["--findings", str(good)])
        self.assertEqual(rc, 0, err)
        self.assertIn("- **Agrees.** Shown by", md)
        self.assertTrue((self.dir / "r0" / "ok_study.csv").is_file())
        for name, text, message in (
                ("uncited", "- **Claim.** no run\n  at all.\n", "bad.md:1: a finding cites no run"),
                ("missing", "intro\n\n- **Claim.** see `docs/no/such/run`.\n",
                 "bad.md:3: cited path not found: docs/no/such/run")):
            with self.subTest(name):
                bad = self.dir / "bad.md"
                bad.write_text(text)
                rc, err, _ = run_report([self.dir / "ok"], self.dir / f"r_{name}",
                                        ["--findings", str(bad)])
                self.assertEqual(rc, 2, err)
                self.assertIn(message, err)


if __name__ == "__main__":
    unittest.main(verbosity=2)
