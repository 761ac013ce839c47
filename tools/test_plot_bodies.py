#!/usr/bin/env python3
"""Checks tools/plot_bodies.py's window statistics on a constructed force history: a force 2 %
above its reference at every sample but one, which lies 50 % above (a transient such as a jet
breaking up or the tank's echo). The median and the excursion must find the 2 % and the one
sample exactly; the mean is moved by the sample's share of the window."""
import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import plot_bodies  # noqa: E402


class WindowStatistics(unittest.TestCase):
    def test_one_transient_sample(self):
        t = np.linspace(0.0, 0.006, 61)
        ref = 1000.0 * t
        f = 1.02 * ref
        f[55] = 1.50 * ref[55]
        st = plot_bodies.error_stats(t, f, t, ref, (0.003, 0.006))
        self.assertEqual(st["n_samples"], 31)
        self.assertAlmostEqual(st["median_rel_error"], 0.02, places=12)
        self.assertAlmostEqual(st["largest_excursion"], 0.48, places=12)
        self.assertAlmostEqual(st["largest_excursion_t_s"], t[55], places=15)
        self.assertAlmostEqual(st["mean_rel_error"], 0.02 + 0.48 / 31, places=12)

    def test_no_transient(self):
        t = np.linspace(0.0, 0.006, 61)
        ref = 1000.0 * t
        st = plot_bodies.error_stats(t, 0.97 * ref, t, ref, (0.003, 0.006))
        self.assertAlmostEqual(st["largest_excursion"], 0.0, places=12)


if __name__ == "__main__":
    unittest.main()
