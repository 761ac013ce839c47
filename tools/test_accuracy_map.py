#!/usr/bin/env python3
"""Tests of tools/accuracy_map.py (no solver runs).

    /usr/bin/python3 tools/test_accuracy_map.py

The error-model fit recovers the coefficients of errors made from a known model; the map rows of
a constructed study table carry the Wagner scales computed by hand.
"""

import csv
import math
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import accuracy_map  # noqa: E402


class Fit(unittest.TestCase):
    def test_recovers_a_known_model(self):
        mach = np.repeat([0.05, 0.1, 0.2, 0.35], 4)
        r = np.tile([3.0, 6.0, 12.0, 24.0], 4)
        lm, lr = np.log(mach), np.log(r)
        err = np.exp(-4.0 - 2.0 * lm + 0.7 * lr + 0.8 * lm * lr)
        k0, km, kr, kc, rms = accuracy_map.fit(mach, r, err)
        # linear least squares on exact data: the coefficients to round-off
        for got, want in ((k0, -4.0), (km, -2.0), (kr, 0.7), (kc, 0.8)):
            self.assertAlmostEqual(got, want, places=9)
        self.assertLess(rms, 1e-9)
        model = {"k0": k0, "k_mach": km, "k_res": kr, "k_cross": kc}
        np.testing.assert_allclose(accuracy_map.model_at(model, mach, r), err, rtol=1e-9)


class MapRows(unittest.TestCase):
    def test_peak_study_model_recovers_a_power_law_in_the_jet_root(self):
        r = np.array([0.6, 0.9, 1.3, 2.0, 3.5])
        err = -0.3 * r**-0.8  # readings below the reference: the model takes the magnitude
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "peak_study.csv"
            lines = ["mach,jet_root_over_h0,cp_mean_profile_err"]
            lines += [f"{0.02 + 0.01 * i},{x},{e}" for i, (x, e) in enumerate(zip(r, err))]
            lines.append("0.05,1.0,")  # an angle without a reference: left out
            path.write_text("\n".join(lines) + "\n")
            model, rng = accuracy_map.peak_study_model(path)
        self.assertAlmostEqual(model["k0"], math.log(0.3), places=9)
        self.assertAlmostEqual(model["k_res"], -0.8, places=9)
        self.assertEqual((model["k_mach"], model["k_cross"], model["runs"]), (0.0, 0.0, 5))
        self.assertLess(model["rms_log"], 1e-9)
        self.assertEqual(rng["jet_root_over_h0"], [0.6, 3.5])
        self.assertAlmostEqual(rng["mach"][1], 0.06)

    def test_peak_study_model_fits_the_rows_of_several_files_as_one(self):
        r = np.array([0.6, 0.9, 1.3, 2.0, 3.5, 7.0])
        err = 0.3 * r**-0.8 * np.exp(0.1 * np.sin(7.0 * r))  # scattered: the fit is not exact
        with tempfile.TemporaryDirectory() as d:
            paths = []
            for name, part in (("a.csv", slice(0, 4)), ("b.csv", slice(4, 6))):
                paths.append(Path(d) / name)
                lines = ["mach,jet_root_over_h0,cp_mean_profile_err"]
                lines += [f"0.04,{x},{e}" for x, e in zip(r[part], err[part])]
                paths[-1].write_text("\n".join(lines) + "\n")
            whole = Path(d) / "whole.csv"
            whole.write_text(paths[0].read_text() + "".join(paths[1].read_text().splitlines(True)[1:]))
            split, rng = accuracy_map.peak_study_model(paths)
            joined, _ = accuracy_map.peak_study_model(whole)
        for key in ("k0", "k_res", "rms_log", "runs"):
            self.assertAlmostEqual(split[key], joined[key], places=12)
        self.assertEqual(rng["jet_root_over_h0"], [0.6, 7.0])

    def test_scales_of_a_constructed_row(self):
        beta, v, t, h0 = math.radians(20.0), 6.15, 0.006, 0.004
        z_peak = (0.5087 - 1.0 + 1.0) * v * t  # eta_max V t above the still-water level
        with tempfile.TemporaryDirectory() as d:
            d = Path(d)
            run = d / "runs" / "00_x"
            (run / "profiles").mkdir(parents=True)
            (run / "run.json").write_text('{"wall_push_outs": 12}')
            (run / "case.toml").write_text("[[body]]\n[body.hull]\nhalf_breadth_m = 0.5\n")
            # both faces, 1 mm apart: P = Cp_max q on a 30 mm plateau round the similarity peak
            # height, a quarter of it elsewhere
            q = 0.5 * 1000.0 * v * v
            lines = ["s,x,z,P,wet"]
            for k in range(400):
                x = (k + 0.5) * 1e-3
                z = -v * t + x * math.tan(beta)
                p = 17.77 * q * (1.0 if abs(z - z_peak) < 0.015 else 0.25)
                lines += [f"{x},{x},{z},{p},1", f"{-x},{-x},{z},{p},1"]
            (run / "profiles" / "0.006000.csv").write_text("\n".join(lines) + "\n")
            row = {"index": "0", "status": "completed", accuracy_map.BETA_KEY: "20.0",
                   "fluid.h0_m": str(h0), "fluid.c0_ms": "160", "V0_ms": str(v),
                   "window_s.1": str(t), "particles": "100", "steps": "10", "wall_s": "1",
                   "errors.0.rel_error_of_mean": "0.01", "errors.1.rel_error_of_mean": "-0.02",
                   "errors.0.mean_abs_rel_error": "0.05", "errors.1.mean_abs_rel_error": "0.06",
                   "mean_Cv_Fy": "42.42", "mean_Cv_Fy_ghost": "41.16"}
            with (d / "study.csv").open("w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(row))
                w.writeheader()
                w.writerow(row)
            (x,) = accuracy_map.map_rows(d)
        tan_b = math.tan(beta)
        self.assertAlmostEqual(x["mach"], 0.5 * math.pi * v / tan_b / 160.0, places=12)
        self.assertAlmostEqual(x["jet_root_over_h0"], 0.25 * v * t * tan_b / h0, places=12)
        self.assertAlmostEqual(x["penetration_over_h0"], v * t / h0, places=12)
        self.assertEqual(x["wall_push_outs"], 12)
        # the 2 h0 running mean inside the plateau is the plateau: Cp_max of the similarity
        # solution at 20 deg (17.77), to round-off
        self.assertAlmostEqual(x["cp_max_err"], 0.0, places=9)
        # its height is somewhere on the plateau: within its half-height over V t of eta_max
        self.assertLess(abs(x["eta_err"]), 0.015 / (v * t))
        self.assertAlmostEqual(x["estimates_disagree"], 42.42 / 41.16 - 1.0, places=12)


if __name__ == "__main__":
    unittest.main()
