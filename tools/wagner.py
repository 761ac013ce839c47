#!/usr/bin/env python3
"""Wagner theory and a momentum-theory drop model for the water entry of a wedge (numpy only).

Symmetric wedge of deadrise beta entering calm water with the downward velocity V(t) (V > 0
downwards), penetration h(t) = int_0^t V dt (keel depth below the still-water level), t = 0 at
first contact. Wagner (1932) theory, as used by Zhao & Faltinsen (1993) and Zhao, Faltinsen &
Aarsnes (1996):

  * Wagner condition (wedge):   c(t) = (pi/2) h / tan(beta),   c' = (pi/2) V / tan(beta)
    c is the wetted half-width (x of the spray root, measured from the keel);
  * generalised Wagner pressure (Zhao et al. 1996), |x| < c:
        p(x) = rho V c c' / sqrt(c^2 - x^2) + rho V' sqrt(c^2 - x^2)
               - 1/2 rho V^2 x^2 / (c^2 - x^2);
    the first two terms are -rho dphi/dt of the flat-plate potential phi = -V sqrt(c^2 - x^2),
    the third is the quadratic term. p -> -infinity at x -> c, so p has a finite maximum
    inboard of c. How the outboard part is treated is the `clip` option:
      "positive"   (default) p set to 0 where it is negative;
      "peak"       p set to 0 outboard of its maximum (the jet root is cut at the peak);
      "similarity" as "positive", and p capped at Cp_max * 1/2 rho V^2 (Cp_max = 6.927 for 30 deg,
                   Zhao & Faltinsen 1993 similarity solution; the generalised Wagner peak at
                   constant V is 1 + (pi / tan beta)^2 / 4 = 8.40 for 30 deg, 21 % higher);
  * knuckle wetting (wedge of half-breadth b): c = b, i.e. h = 2 b tan(beta) / pi; beyond it the
    flow separates and none of these formulas holds (they keep growing c past b);
  * Wagner vertical force (flat-plate, classical): F = d/dt(m_a V), m_a = rho pi c^2 / 2,
        F = rho pi (V c c' + V' c^2 / 2); at constant V, F / (rho V^3 t) = pi^3 / (4 tan^2 beta)
        (23.25 for 30 deg, vs 13.83 for the similarity solution);
    and the generalised force, the integral of the clipped generalised pressure over |x| < c;
  * momentum-theory drop model (the issue's form):
        (M + m_a) dV/dt = M g - C rho h V^2,   m_a = C rho h^2 / 2,   dh/dt = V,
    i.e. F = d(m_a V)/dt with the added mass fitted so that F = C rho V^3 t at constant V
    (C = 13.8, the similarity force coefficient of a 30 deg wedge). Integrated by classical RK4;
    F(t) = M (g - dV/dt) is the hydrodynamic force on the body per unit length (upwards).

Everything is per unit length, SI units. The module is imported by tools/plot_bodies.py.

CLI (prints CSV to stdout):
    python3 tools/wagner.py drop [--V0 6.15] [--mass 241] [--C 13.8] [--t-end 0.025] [--dt 1e-5]
    python3 tools/wagner.py force [--V 6.15 | --velocity-csv FILE] [--deadrise 30] [--t-end 0.02]
    python3 tools/wagner.py pressure --t 0.005 [--V 6.15 | --velocity-csv FILE] [--clip positive]
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

RHO_WATER = 1000.0
GRAVITY = 9.81
# F / (rho V^3 t), 30 deg similarity solution (13.83; the drop model's bounds were set with 13.8)
SIMILARITY_CV_30 = 13.8
SIMILARITY_CP_MAX_30 = 6.927  # Zhao & Faltinsen (1993); docs/validation/reference/similarity_*.csv
CLIP_MODES = ("positive", "peak", "similarity")
_THETA_POINTS = 4001  # quadrature points on x = c sin(theta); p dx is bounded after clipping


class VelocityHistory:
    """Downward velocity V(t) (m/s, > 0 down) from first contact, with h(t) and dV/dt.

    V is linear between samples and held constant before the first and after the last sample
    (as coupling/ImposedMotion does for imposed velocities); h(t) is its exact integral from t = 0;
    dV/dt is the centred-difference slope of the samples, linear in between (0 outside).
    """

    def __init__(self, t_s, v_ms):
        """Samples t_s (strictly increasing, s) and v_ms (m/s, downward positive)."""
        t = np.asarray(t_s, dtype=float).reshape(-1)
        v = np.asarray(v_ms, dtype=float).reshape(-1)
        if t.size != v.size or t.size == 0:
            raise ValueError("velocity history: t and V must be non-empty and of equal length")
        if t.size > 1 and np.any(np.diff(t) <= 0.0):
            raise ValueError("velocity history: times must be strictly increasing")
        self.t_ = t
        self.v_ = v
        if t.size > 1:
            self.a_ = np.gradient(v, t)
        else:
            self.a_ = np.zeros_like(v)
        # cumulative integral of V at the samples, from the first sample
        self.h_nodes_ = np.concatenate(([0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))))
        self.h_at_zero_ = self._integral_from_first(0.0)

    @classmethod
    def constant(cls, v_ms):
        """A constant downward velocity v_ms from t = 0."""
        return cls([0.0], [v_ms])

    @classmethod
    def from_csv(cls, path):
        """Read a `t_s, V_mps` CSV (a header line and `#` comment lines allowed)."""
        t, v = read_two_columns(path)
        return cls(t, v)

    def _integral_from_first(self, t):
        """int_{t_first}^t V dt (negative for t before the first sample)."""
        t = np.asarray(t, dtype=float)
        t0, t1 = self.t_[0], self.t_[-1]
        tc = np.clip(t, t0, t1)
        idx = np.clip(np.searchsorted(self.t_, tc, side="right") - 1, 0, self.t_.size - 1)
        vc = np.interp(tc, self.t_, self.v_)
        inside = self.h_nodes_[idx] + 0.5 * (self.v_[idx] + vc) * (tc - self.t_[idx])
        # constant V before the first and after the last sample
        return inside + np.minimum(t - t0, 0.0) * self.v_[0] + np.maximum(t - t1, 0.0) * self.v_[-1]

    def velocity(self, t):
        """V(t) [m/s], downward positive."""
        return np.interp(t, self.t_, self.v_)

    def acceleration(self, t):
        """dV/dt [m/s^2] (downward positive); 0 outside the sampled range."""
        t = np.asarray(t, dtype=float)
        a = np.interp(t, self.t_, self.a_)
        return np.where((t < self.t_[0]) | (t > self.t_[-1]), 0.0, a)

    def penetration(self, t):
        """h(t) = int_0^t V dt [m] (keel depth below the still-water level for t > 0)."""
        return self._integral_from_first(t) - self.h_at_zero_


def read_two_columns(path):
    """First two numeric columns of a CSV with optional header and `#` comments (numpy arrays)."""
    rows = []
    for line in Path(path).read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        fields = line.split(",")
        try:
            rows.append((float(fields[0]), float(fields[1])))
        except (ValueError, IndexError):
            if rows:
                raise ValueError(f"{path}: malformed row '{line}'") from None
            continue  # header line
    if not rows:
        raise ValueError(f"{path}: no data rows")
    data = np.array(rows)
    return data[:, 0], data[:, 1]


def wetted_half_width(h_m, beta_rad):
    """Wagner wetted half-width c = (pi/2) h / tan(beta) of a wedge [m] (0 for h <= 0)."""
    return 0.5 * math.pi * np.maximum(h_m, 0.0) / math.tan(beta_rad)


def wetted_half_width_rate(v_ms, beta_rad):
    """dc/dt = (pi/2) V / tan(beta) [m/s]."""
    return 0.5 * math.pi * np.asarray(v_ms, dtype=float) / math.tan(beta_rad)


def _raw_pressure(x, v, a, c, cdot, rho):
    """Unclipped generalised Wagner pressure for |x| < c (NaN outside)."""
    x = np.asarray(x, dtype=float)
    r2 = c * c - x * x
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(r2)
        p = rho * v * c * cdot / root + rho * a * root - 0.5 * rho * v * v * x * x / r2
    return np.where(r2 > 0.0, p, np.nan)


def peak_abscissa(v, a, c, cdot, rho=RHO_WATER):
    """|x| of the maximum of the generalised Wagner pressure (dense search on x = c sin theta)."""
    if c <= 0.0:
        return 0.0
    theta = np.linspace(0.0, 0.5 * math.pi, _THETA_POINTS)[:-1]
    p = _raw_pressure(c * np.sin(theta), v, a, c, cdot, rho)
    return float(c * np.sin(theta[int(np.nanargmax(p))]))


def generalised_pressure(x, v, a, c, cdot, rho=RHO_WATER, clip="positive", cp_cap=None):
    """Generalised Wagner pressure [Pa] at abscissae x (from the keel) for V, dV/dt, c, dc/dt.

    0 for |x| >= c. clip: see the module docstring; cp_cap is the cap Cp_max for "similarity"
    (default 6.927, the 30 deg value).
    """
    if clip not in CLIP_MODES:
        raise ValueError(f"clip must be one of {CLIP_MODES}, got '{clip}'")
    x = np.asarray(x, dtype=float)
    if c <= 0.0:
        return np.zeros_like(x)
    p = np.nan_to_num(_raw_pressure(x, v, a, c, cdot, rho), nan=0.0)
    p = np.maximum(p, 0.0)
    if clip == "peak":
        p = np.where(np.abs(x) > peak_abscissa(v, a, c, cdot, rho), 0.0, p)
    elif clip == "similarity":
        cap = SIMILARITY_CP_MAX_30 if cp_cap is None else cp_cap
        p = np.minimum(p, cap * 0.5 * rho * v * v)
    return p


def knuckle_wetting_time(history, beta_rad, half_breadth_m, t_max_s=1.0):
    """First t at which the Wagner half-width c(t) reaches half_breadth_m (None if not by t_max_s).

    Beyond it the flow separates at the knuckles and the Wagner formulas above no longer apply.
    """
    h_knuckle = 2.0 * half_breadth_m * math.tan(beta_rad) / math.pi
    t = np.linspace(0.0, t_max_s, 100001)
    h = history.penetration(t)
    i = np.nonzero(h >= h_knuckle)[0]
    if i.size == 0:
        return None
    k = int(i[0])
    if k == 0:
        return 0.0
    return float(t[k - 1] + (h_knuckle - h[k - 1]) / (h[k] - h[k - 1]) * (t[k] - t[k - 1]))


def wedge_state(t, history, beta_rad):
    """(V, dV/dt, h, c, dc/dt) at time t since first contact for a wedge following `history`."""
    v = float(history.velocity(t))
    a = float(history.acceleration(t))
    h = float(history.penetration(t))
    c = float(wetted_half_width(h, beta_rad))
    return v, a, h, c, float(wetted_half_width_rate(v, beta_rad))


def wedge_pressure(x, t, history, beta_rad, rho=RHO_WATER, clip="positive", cp_cap=None):
    """Generalised Wagner pressure [Pa] at abscissae x (from the keel) at time t since contact."""
    v, a, _, c, cdot = wedge_state(t, history, beta_rad)
    if t <= 0.0:
        return np.zeros_like(np.asarray(x, dtype=float))
    return generalised_pressure(x, v, a, c, cdot, rho, clip, cp_cap)


def wagner_force(t, history, beta_rad, rho=RHO_WATER):
    """Classical Wagner vertical force per unit length [N/m], F = rho pi (V c c' + V' c^2 / 2)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    v = history.velocity(t)
    a = history.acceleration(t)
    c = wetted_half_width(history.penetration(t), beta_rad)
    f = rho * math.pi * (v * c * wetted_half_width_rate(v, beta_rad) + 0.5 * a * c * c)
    return np.where(t > 0.0, f, 0.0)


def generalised_force(t, history, beta_rad, rho=RHO_WATER, clip="positive", cp_cap=None):
    """Vertical force per unit length [N/m]: integral of the clipped generalised pressure."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    theta = np.linspace(0.0, 0.5 * math.pi, _THETA_POINTS)
    out = np.zeros_like(t)
    for i, ti in enumerate(t):
        v, a, _, c, cdot = wedge_state(ti, history, beta_rad)
        if ti <= 0.0 or c <= 0.0:
            continue
        x = c * np.sin(theta)
        p = generalised_pressure(x, v, a, c, cdot, rho, clip, cp_cap)
        # both sides; dx = c cos(theta) dtheta
        out[i] = 2.0 * np.trapz(p * c * np.cos(theta), theta)
    return out


def momentum_force(t, history, rho=RHO_WATER, coeff=SIMILARITY_CV_30):
    """Momentum-theory force per unit length [N/m] on a prescribed V(t), F = d(m_a V)/dt.

    m_a = C rho h^2 / 2 (the drop model's added mass), so F = C rho h V^2 + C rho h^2 V' / 2:
    C rho V^3 t at constant V (the similarity solution), and the added-mass term of a
    decelerating entry otherwise. Holds until the spray roots reach the knuckles.
    """
    t = np.atleast_1d(np.asarray(t, dtype=float))
    h = history.penetration(t)
    v = history.velocity(t)
    f = coeff * rho * h * v * v + 0.5 * coeff * rho * h * h * history.acceleration(t)
    return np.where(t > 0.0, f, 0.0)


def drop_model(v0_ms=6.15, mass_kg_per_m=241.0, rho=RHO_WATER, coeff=SIMILARITY_CV_30, g=GRAVITY,
               t_end_s=0.025, dt_s=1.0e-5):
    """Momentum-theory 1-DOF drop, (M + m_a) V' = M g - C rho h V^2, m_a = C rho h^2 / 2 (RK4).

    Starts at first contact (h = 0, V = v0_ms downwards). Returns a dict of numpy arrays:
    t [s], V [m/s, downward positive], h [m], dVdt [m/s^2], F [N/m] = M (g - dV/dt) (upwards).
    """
    if mass_kg_per_m <= 0.0 or dt_s <= 0.0 or t_end_s < 0.0:
        raise ValueError("drop model: mass and dt must be positive, t_end non-negative")

    def rhs(state):
        h, v = state
        m_a = 0.5 * coeff * rho * h * h
        return np.array([v, (mass_kg_per_m * g - coeff * rho * h * v * v) / (mass_kg_per_m + m_a)])

    n = int(math.ceil(t_end_s / dt_s - 1e-9))
    t = np.linspace(0.0, n * dt_s, n + 1)
    y = np.zeros((n + 1, 2))
    y[0] = (0.0, v0_ms)
    for k in range(n):
        s = y[k]
        k1 = rhs(s)
        k2 = rhs(s + 0.5 * dt_s * k1)
        k3 = rhs(s + 0.5 * dt_s * k2)
        k4 = rhs(s + dt_s * k3)
        y[k + 1] = s + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    dvdt = np.array([rhs(s)[1] for s in y])
    return {"t": t, "V": y[:, 1], "h": y[:, 0], "dVdt": dvdt, "F": mass_kg_per_m * (g - dvdt)}


def _history_from_args(args):
    if args.velocity_csv:
        return VelocityHistory.from_csv(args.velocity_csv)
    return VelocityHistory.constant(args.V)


def _print_csv(header, columns):
    print(",".join(header))
    for row in zip(*columns):
        print(",".join(f"{value:.9g}" for value in row))


def main(argv=None):
    """Command-line entry point (see the module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    drop = sub.add_parser("drop", help="momentum-theory drop: t, V, h, F")
    drop.add_argument("--V0", type=float, default=6.15, help="entry velocity, m/s downwards")
    drop.add_argument("--mass", type=float, default=241.0, help="mass per unit length, kg/m")
    drop.add_argument("--C", type=float, default=SIMILARITY_CV_30, help="force coefficient")
    drop.add_argument("--rho", type=float, default=RHO_WATER)
    drop.add_argument("--g", type=float, default=GRAVITY)
    drop.add_argument("--t-end", type=float, default=0.025)
    drop.add_argument("--dt", type=float, default=1.0e-5)
    drop.add_argument("--every", type=int, default=100, help="print every N-th step")
    for name, helptext in (("force", "Wagner forces vs t"), ("pressure", "pressure vs x at t")):
        p = sub.add_parser(name, help=helptext)
        p.add_argument("--V", type=float, default=6.15, help="constant velocity, m/s downwards")
        p.add_argument("--velocity-csv", default="", help="t_s,V_mps CSV (downward positive)")
        p.add_argument("--deadrise", type=float, default=30.0, help="deg")
        p.add_argument("--rho", type=float, default=RHO_WATER)
        p.add_argument("--clip", choices=CLIP_MODES, default="positive")
        if name == "force":
            p.add_argument("--t-end", type=float, default=0.02)
            p.add_argument("--n", type=int, default=21)
        else:
            p.add_argument("--t", type=float, required=True, help="time since first contact, s")
            p.add_argument("--n", type=int, default=101)
    args = parser.parse_args(argv)
    try:
        if args.command == "drop":
            r = drop_model(args.V0, args.mass, args.rho, args.C, args.g, args.t_end, args.dt)
            sl = slice(None, None, max(args.every, 1))
            _print_csv(("t_s", "V_mps", "h_m", "dVdt_mps2", "F_Npm"),
                       (r["t"][sl], r["V"][sl], r["h"][sl], r["dVdt"][sl], r["F"][sl]))
            return 0
        history = _history_from_args(args)
        beta = math.radians(args.deadrise)
        if args.command == "force":
            t = np.linspace(0.0, args.t_end, args.n)
            _print_csv(("t_s", "h_m", "c_m", "F_wagner_Npm", "F_generalised_Npm"),
                       (t, history.penetration(t), wetted_half_width(history.penetration(t), beta),
                        wagner_force(t, history, beta, args.rho),
                        generalised_force(t, history, beta, args.rho, args.clip)))
            return 0
        _, _, h, c, _ = wedge_state(args.t, history, beta)
        x = np.linspace(0.0, c, args.n)
        p = wedge_pressure(x, args.t, history, beta, args.rho, args.clip)
        print(f"# t = {args.t} s, h = {h:.6g} m, c = {c:.6g} m, clip = {args.clip}")
        _print_csv(("x_m", "z_above_keel_m", "p_Pa"), (x, x * math.tan(beta), p))
        return 0
    except (OSError, ValueError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
