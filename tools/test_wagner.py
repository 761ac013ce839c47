#!/usr/bin/env python3
"""Tests of tools/wagner.py's momentum-theory force (no solver runs).

    /usr/bin/python3 tools/test_wagner.py          (or: -m unittest, from tools/)

momentum_force is the reference of the Zhao point check (tools/zhao_compare.py); each test
checks it against something computed another way: the similarity law at constant V, a finite
difference of m_a V on a linear V(t), and the force of the RK4 drop model on that model's own
V(t) (a different code path: M (g - dV/dt) from the integrated equation of motion).
"""

import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import wagner  # noqa: E402

RHO = 1000.0
C = wagner.SIMILARITY_CV_30


class MomentumForce(unittest.TestCase):
    """F = d(m_a V)/dt, m_a = C rho h^2 / 2."""

    def test_constant_velocity_is_the_similarity_law(self):
        t = np.linspace(1e-4, 0.02, 50)
        f = wagner.momentum_force(t, wagner.VelocityHistory.constant(6.15), RHO, C)
        # exact: only round-off separates the two expressions
        np.testing.assert_allclose(f, C * RHO * 6.15**3 * t, rtol=1e-12)

    def test_linear_deceleration_matches_a_finite_difference(self):
        v0, a = 6.15, -60.0  # a constant deceleration, m/s^2
        hist = wagner.VelocityHistory([0.0, 0.03], [v0, v0 + a * 0.03])
        t = np.linspace(0.002, 0.028, 14)
        dt = 1e-6

        def momentum(s):
            h = v0 * s + 0.5 * a * s * s
            return 0.5 * C * RHO * h * h * (v0 + a * s)

        fd = (momentum(t + dt) - momentum(t - dt)) / (2 * dt)
        # centred difference of a cubic in t: error dt^2 * f''' / 6, below 1e-8 relative here
        np.testing.assert_allclose(wagner.momentum_force(t, hist, RHO, C), fd, rtol=1e-8)

    def test_drop_model_force_on_its_own_velocity(self):
        mdl = wagner.drop_model(6.15, 241.0, RHO, C, 9.81, 0.02, 1e-5)
        hist = wagner.VelocityHistory(mdl["t"], mdl["V"])
        k = np.arange(200, 2001, 200)  # 2 ... 20 ms
        f = wagner.momentum_force(mdl["t"][k], hist, RHO, C)
        # dV/dt of the history is a centred difference of 10 us samples (and h its trapezoid
        # integral): agreement to 1e-4 of the force is that discretisation, not the physics
        np.testing.assert_allclose(f, mdl["F"][k], rtol=1e-4)

    def test_zero_before_contact(self):
        f = wagner.momentum_force([-1e-3, 0.0], wagner.VelocityHistory.constant(6.0), RHO, C)
        np.testing.assert_array_equal(f, [0.0, 0.0])


if __name__ == "__main__":
    unittest.main()
