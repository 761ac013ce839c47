#!/usr/bin/env python3
"""The hull's pressure peak of a constant-velocity wedge run instant by instant, and averaged.

    python3 tools/peak_series.py RUN [--window T0 T1]

RUN is the output folder of a run of cases/wedge30_constant_velocity.toml (any deadrise, h0) with
hull profiles at several instants (`output.profile_times_s`, e.g. every 0.25 ms over 3-6 ms).
For each profile inside the window and each bottom face it prints Cp_max and eta_max as the
accuracy map defines them (tools/accuracy_map.py: the largest running mean over 2 h0 along the
face), against the similarity solution where the reference table has the angle; then two
averages over the window:

  mean of the instants' peaks   the map's measure, averaged over more instants;
  peak of the mean profile      the profiles put in the similarity variables (z/(V t), Cp) and
                                averaged on a grid of 0.01 in z/(V t), where the similarity
                                solution says every instant has the same profile; its maximum
                                (located by a parabola through three grid points).

Exit status 2 on a missing or malformed input.
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import accuracy_map  # noqa: E402
import run_outputs  # noqa: E402
import wagner  # noqa: E402

GRID = 0.01  # z/(V t) spacing of the mean profile: 0.4 mm at 6 ms and 6.15 m/s, below every h0


def generalised_wagner_cp(beta_deg):
    """Cp_max of the generalised Wagner pressure (tools/wagner.py) on a wedge of deadrise beta at
    constant speed: the peak just below the contact line, the same at every instant."""
    beta, v, t = math.radians(beta_deg), 1.0, 1.0
    c = wagner.wetted_half_width(v * t, beta)
    x = np.linspace(0.0, c * (1.0 - 1e-7), 400001)
    p = wagner.generalised_pressure(x, v, 0.0, c, wagner.wetted_half_width_rate(v, beta), 1.0)
    return float(p.max() / 0.5)


def derived_peak(beta_deg, table):
    """(Cp_max, eta_max) of the similarity solution at an angle the table lacks, or None: the
    ratio of the tabulated Cp_max to the generalised Wagner peak, and eta_max, each interpolated
    by a parabola through the three tabulated angles nearest beta. Both vary slowly with beta
    (the ratio 0.97 at 10° to 0.73 at 40°); left out in turn, 20° and 30° are recovered from
    the others to 0.2 % in Cp_max and 0.005 in eta_max (tools/test_peak_series.py)."""
    known = sorted(b for b, (cp, eta, _) in table.items() if cp is not None and eta is not None)
    if len(known) < 3 or not known[0] <= beta_deg <= known[-1]:
        return None
    nodes = sorted(sorted(known, key=lambda b: (abs(b - beta_deg), b))[:3])

    def parabola(values):
        out = 0.0
        for i, bi in enumerate(nodes):
            w = 1.0
            for j, bj in enumerate(nodes):
                if j != i:
                    w *= (beta_deg - bj) / (bi - bj)
            out += w * values[i]
        return out

    ratio = parabola([table[b][0] / generalised_wagner_cp(b) for b in nodes])
    return ratio * generalised_wagner_cp(beta_deg), parabola([table[b][1] for b in nodes])


def face_profiles(csv_path, beta, v, t, h0, half_breadth):
    """[(zeta, cp)] of both bottom faces of one profile: the 2 h0 running mean, as the map."""
    data = np.genfromtxt(csv_path, delimiter=",", names=True)
    keel = -v * t
    knuckle = keel + half_breadth * math.tan(beta)
    out = []
    for sign in (1.0, -1.0):
        m = (data["wet"] > 0.5) & (sign * data["x"] >= 0.0) & (data["z"] < knuckle)
        if m.sum() < 3:
            continue
        order = np.argsort(sign * data["x"][m])
        z = data["z"][m][order]
        s = np.hypot(data["x"][m][order], z - keel)
        p = data["P"][m][order]
        half = 0.5 * accuracy_map.PEAK_WINDOW_H0 * h0
        mean = np.array([p[np.abs(s - sk) <= half].mean() for sk in s])
        out.append((z / (v * t), mean / (0.5 * accuracy_map.RHO * v * v)))
    return out


def mean_profile_peak(profiles):
    """(Cp, zeta) at the maximum of the mean of the profiles on the GRID."""
    grid = np.arange(-1.0, 1.0, GRID)
    acc, cnt = np.zeros_like(grid), np.zeros_like(grid)
    for zeta, cp in profiles:
        val = np.interp(grid, zeta, cp, left=np.nan, right=np.nan)
        ok = np.isfinite(val)
        acc[ok] += val[ok]
        cnt[ok] += 1
    mean = np.where(cnt > 0.5 * cnt.max(), acc / np.maximum(cnt, 1), np.nan)
    i = int(np.nanargmax(mean))
    if 0 < i < len(grid) - 1 and np.all(np.isfinite(mean[i - 1:i + 2])):
        y0, y1, y2 = mean[i - 1:i + 2]
        den = y0 - 2.0 * y1 + y2
        off = 0.5 * (y0 - y2) / den if den < 0.0 else 0.0
        return y1 - 0.25 * (y0 - y2) * off, grid[i] + off * GRID
    return mean[i], grid[i]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--window", nargs=2, type=float, default=(0.003, 0.006), metavar=("T0", "T1"))
    args = ap.parse_args()
    run = Path(args.run)
    try:
        case = run_outputs.read_case(run)
    except run_outputs.InputError as err:
        print(f"peak_series: {err}", file=sys.stderr)
        return 2
    try:
        body = case["body"][0]
        beta_deg = float(body["hull"]["deadrise_deg"])
        half_breadth = float(body["hull"]["half_breadth_m"])
        v = -float(body["vy_ms"])
        h0 = float(case["fluid"]["h0_m"])
    except (KeyError, IndexError, TypeError, ValueError) as err:
        print(f"peak_series: {run}/case.toml is not a wedge at constant velocity: {err}",
              file=sys.stderr)
        return 2
    table = accuracy_map.similarity_table()
    cp_ref, eta_ref, _ = table.get(beta_deg, (None, None, None))
    source = "similarity"
    if cp_ref is None or eta_ref is None:
        derived = derived_peak(beta_deg, table)
        if derived is not None:
            cp_ref, eta_ref = (round(x, 4) for x in derived)
            source = "similarity, interpolated between the table's angles (derived_peak)"
    files = sorted((run / "profiles").glob("*.csv"))
    profiles, peaks = [], []
    print(f"{run}: deadrise {beta_deg:g}°, h0 = {h0 * 1e3:g} mm, V = {v:g} m/s; "
          f"{source} Cp_max = {cp_ref}, eta_max = {eta_ref}")
    for path in files:
        t = float(path.stem)
        if t < args.window[0] - 1e-9 or t > args.window[1] + 1e-9:
            continue
        faces = face_profiles(path, math.radians(beta_deg), v, t, h0, half_breadth)
        cells = []
        for zeta, cp in faces:
            i = int(np.argmax(cp))
            peaks.append((cp[i], zeta[i]))
            cells.append(f"Cp {cp[i]:7.2f} at {zeta[i]:+.3f}")
        profiles.extend(faces)
        print(f"  t = {t * 1e3:5.2f} ms  " + "   ".join(cells))
    if not peaks:
        print(f"peak_series: {run}/profiles has no wet profile in the window", file=sys.stderr)
        return 2

    def versus(cp, eta):
        if cp_ref is None:
            return f"Cp {cp:.2f} at eta {eta:+.3f}"
        return f"Cp {cp:.2f} ({cp / cp_ref - 1:+.1%}) at eta {eta:+.3f} ({eta - eta_ref:+.3f})"

    cps = np.array([p[0] for p in peaks])
    print(f"mean of the instants' peaks ({len(peaks)}): "
          + versus(cps.mean(), float(np.mean([p[1] for p in peaks])))
          + f"; their scatter (std / mean) {cps.std() / cps.mean():.1%}")
    print("peak of the mean profile: " + versus(*mean_profile_peak(profiles)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
