#!/usr/bin/env python3
"""Tests of tools/peak_series.py on constructed profiles (no solver runs).

    /usr/bin/python3 tools/test_peak_series.py

Profiles of a self-similar pressure (the same Cp against z/(V t) at every instant, a smooth peak
of known height and place) give that peak by both averages; a peak that jumps about from one
instant to the next lowers the peak of the mean profile and not the mean of the peaks. The
reference interpolated for an angle the table lacks recovers a tabulated angle left out.
"""

import io
import math
import sys
import tempfile
import unittest
from contextlib import redirect_stdout
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import peak_series  # noqa: E402

V, BETA, H0, HALF_BREADTH = 6.15, 30.0, 0.002, 0.5
CASE = f"""[fluid]
h0_m = {H0}
c0_ms = 640.0
[time]
end_s = 0.006
[[body]]
name = "wedge"
vy_ms = {-V}
[body.hull]
deadrise_deg = {BETA}
half_breadth_m = {HALF_BREADTH}
"""


def write_run(folder, peaks):
    """A run folder with one profile per (t, zeta_peak): Cp = 7·exp(−((ζ − ζ_p)/0.5)²) on both
    faces, sampled every 0.5 mm along them."""
    (folder / "profiles").mkdir(parents=True)
    (folder / "case.toml").write_text(CASE)
    b = math.radians(BETA)
    for t, zeta_peak in peaks:
        keel = -V * t
        s = np.arange(0.00025, 0.3, 0.0005)
        rows = ["s,x,z,P,wet"]
        for sign in (1.0, -1.0):
            x, z = sign * s * math.cos(b), keel + s * math.sin(b)
            cp = 7.0 * np.exp(-(((z / (V * t)) - zeta_peak) / 0.5) ** 2)
            for k in range(len(s)):
                rows.append(f"{s[k]},{x[k]},{z[k]},{cp[k] * 0.5 * 1000.0 * V * V},1")
        (folder / "profiles" / f"{t:.6f}.csv").write_text("\n".join(rows) + "\n")


def run_tool(folder):
    """(mean of the peaks: Cp, eta), (mean profile: Cp, eta) as printed."""
    out = io.StringIO()
    sys.argv = ["peak_series.py", str(folder)]
    with redirect_stdout(out):
        assert peak_series.main() == 0
    lines = out.getvalue().splitlines()

    def numbers(line):
        cp = float(line.split("Cp ")[1].split()[0])
        eta = float(line.split("at eta ")[1].split()[0])
        return cp, eta

    def line(prefix):
        return next(x for x in lines if x.startswith(prefix))

    return numbers(line("mean of the instants")), numbers(line("peak of the mean profile"))


class PeakSeries(unittest.TestCase):
    def test_a_self_similar_profile_gives_its_peak_by_both_averages(self):
        with tempfile.TemporaryDirectory() as d:
            write_run(Path(d), [(t, 0.4) for t in (0.003, 0.0045, 0.006)])
            (cp_a, eta_a), (cp_b, eta_b) = run_tool(Path(d))
        # 2 %: the 2 h0 running mean flattens a peak 0.5·V·t wide (9 mm at 3 ms) by 1.6 % at most
        for cp in (cp_a, cp_b):
            self.assertAlmostEqual(cp, 7.0, delta=0.14)
        # 0.01 in z/(V t): the sample and grid spacings (0.5 mm, 0.01)
        for eta in (eta_a, eta_b):
            self.assertAlmostEqual(eta, 0.4, delta=0.01)

    def test_without_the_running_mean_the_peak_is_the_samples_own(self):
        with tempfile.TemporaryDirectory() as d:
            write_run(Path(d), [(t, 0.4) for t in (0.003, 0.0045, 0.006)])
            r = peak_series.summarise(Path(d), window_h0=0.0)
        # 0.1 %: the samples are 0.5 mm apart on a peak 0.5·V·t wide, the parabola's vertex
        self.assertAlmostEqual(r["mean_profile"][0], 7.0, delta=0.007)
        self.assertAlmostEqual(r["mean_peaks"][0], 7.0, delta=0.007)

    def test_a_wandering_peak_lowers_the_mean_profile_only(self):
        with tempfile.TemporaryDirectory() as d:
            write_run(Path(d), [(0.003, 0.05), (0.0045, 0.4), (0.006, 0.75)])
            (cp_a, eta_a), (cp_b, _) = run_tool(Path(d))
        self.assertAlmostEqual(cp_a, 7.0, delta=0.14)
        self.assertAlmostEqual(eta_a, 0.4, delta=0.01)  # the mean of the three places
        # three peaks 0.35 apart, each 0.5 wide: their mean peaks at (1 + 2·e^−0.49)/3 = 0.74
        self.assertLess(cp_b, 0.8 * 7.0)

    def test_a_study_gets_one_row_per_run_with_its_scales(self):
        with tempfile.TemporaryDirectory() as d:
            for i, zeta in enumerate((0.4, 0.45)):
                write_run(Path(d) / "runs" / f"{i}_x", [(t, zeta) for t in (0.003, 0.0045, 0.006)])
            (Path(d) / "runs" / "2_unfinished").mkdir()  # no case.toml: skipped
            out = Path(d) / "peak_study.csv"
            sys.argv = ["peak_series.py", "--study", d, "--csv", str(out)]
            with redirect_stdout(io.StringIO()):
                self.assertEqual(peak_series.main(), 0)
            lines = out.read_text().splitlines()
        self.assertEqual(len(lines), 3)
        row = dict(zip(lines[0].split(","), lines[2].split(",")))
        self.assertEqual(float(row["deadrise_deg"]), BETA)
        # δ = ¼·V·t·tan β at the window's end (6 ms) over h0, and ċ/c0 = (π/2)·V/tan β/c0
        self.assertAlmostEqual(float(row["jet_root_over_h0"]),
                               0.25 * V * 0.006 * math.tan(math.radians(BETA)) / H0, places=5)
        self.assertAlmostEqual(float(row["mach"]),
                               0.5 * math.pi * V / math.tan(math.radians(BETA)) / 640.0, places=6)
        self.assertAlmostEqual(float(row["cp_mean_profile_err"]), 7.0 / 6.927 - 1.0, delta=0.02)
        self.assertAlmostEqual(float(row["eta_mean_peaks"]), 0.45, delta=0.01)
        self.assertEqual(int(row["peaks"]), 6)  # three instants, two faces

    def test_the_interpolated_reference_recovers_a_tabulated_angle_left_out(self):
        import accuracy_map  # noqa: E402
        table = accuracy_map.similarity_table()
        for beta in (20.0, 30.0):
            cp, eta, _ = table[beta]
            derived = peak_series.derived_peak(beta, {b: r for b, r in table.items() if b != beta})
            # 1 % and 0.01: ten times under the 10 % / 0.05 the peak is judged by
            self.assertAlmostEqual(derived[0] / cp, 1.0, delta=0.01)
            self.assertAlmostEqual(derived[1], eta, delta=0.01)
        self.assertIsNone(peak_series.derived_peak(45.0, table))  # beyond the table: no reference
        # at a tabulated angle the parabola passes through the table's own value
        self.assertAlmostEqual(peak_series.derived_peak(10.0, table)[0], table[10.0][0], places=9)

    def test_the_sensor_attenuation_follows_the_sensor_width_over_the_jet_root(self):
        def att(*args):
            return peak_series.sensor_attenuation(*args)[0]

        # 0.5 %: a 0.05 mm sensor without running mean leaves only the grid's vertex fit
        self.assertLess(abs(att(20.0, V, [0.006], H0, 5e-5, 0.0)), 0.005)
        # a wider sensor averages more of the peak away
        a1, a4, a8 = (att(20.0, V, [0.006], H0, w, 0.0) for w in (0.001, 0.004, 0.008))
        self.assertGreater(a1, a4)
        self.assertGreater(a4, a8)
        # the peak is about δ = ¼·V·t·tan β wide: narrower at low deadrise, so lowered more
        self.assertLess(att(10.0, V, [0.006], H0, 0.004, 0.0), att(30.0, V, [0.006], H0, 0.004, 0.0))
        # self-similar: the same sensor width over V·t gives the same attenuation (0.2 %: the
        # grid of 0.01 in z/(V t) samples the two peaks alike, the ds of the average differs)
        self.assertAlmostEqual(att(20.0, V, [0.003], H0, 0.002, 0.0),
                               att(20.0, V, [0.006], H0, 0.004, 0.0), delta=0.002)
        # the average leans the peak away from the spray root, where the pressure drops to zero
        self.assertLess(peak_series.sensor_attenuation(30.0, V, [0.006], H0, 0.004)[1], 0.0)


if __name__ == "__main__":
    unittest.main()
