#!/usr/bin/env python3
"""Pressure against the distance from the wall under a constant-velocity wedge, from a run's fields.

    python3 tools/wall_layer.py RUN_DIR [--deadrise 30] [--V 6.15] [--stations 0.3 0.5 0.7 0.9]
        [--bins 8]

For the last snapshot of RUN_DIR/fields.h5 (keel at -V t, symmetric wedge at x = 0), the fluid
particles under the starboard face within 1 cm of each station x = f c (c = Wagner's wetted
half-width (pi/2) V t / tan(beta)) are binned by their distance from the face in half-h0 bins; the
table gives the mean pressure of each bin (kPa) and the generalised Wagner pressure at the station
on the wall (Zhao et al. 1996; tools/wagner.py). Potential flow varies over the depth scale c, so
within a few h0 of the wall the pressure should be flat: a rise towards the wall is a near-wall
layer of the discretisation, which the pressure-integration estimate averages over its sampling
depth d and the ghost-exchange estimate does not see the same way.
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

TOOLS = Path(__file__).resolve().parent
sys.path.insert(0, str(TOOLS))
import plot_fields  # noqa: E402
import wagner  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--deadrise", type=float, default=30.0)
    ap.add_argument("--V", type=float, default=6.15)
    ap.add_argument("--stations", type=float, nargs="+", default=[0.3, 0.5, 0.7, 0.9])
    ap.add_argument("--bins", type=int, default=8)
    args = ap.parse_args()
    try:
        path = plot_fields.fields_path(args.run)
        snap = plot_fields.read_snapshot(path, plot_fields.read_snapshot_list(path)[-1][0],
                                         ("x", "y", "p", "h"))
    except plot_fields.FieldsFileError as err:
        print(f"wall_layer: {err}", file=sys.stderr)
        sys.exit(2)
    t, x, y, p, h = snap["time_s"], snap["x"], snap["y"], snap["p"], snap["h"]
    beta = math.radians(args.deadrise)
    keel = -args.V * t
    c = 0.5 * math.pi * args.V * t / math.tan(beta)
    tangent = np.array([math.cos(beta), math.sin(beta)])
    normal = np.array([tangent[1], -tangent[0]])  # out of the hull, into the water below
    rel = np.stack([x, y - keel], axis=1)
    along, off = rel @ tangent, rel @ normal
    h0 = float(h.min())
    hist = wagner.VelocityHistory.constant(args.V)
    print(f"t = {t:.4g} s, c = {c:.4g} m, h0 = {h0:.4g} m; mean p [kPa] by distance from the wall")
    print("| x/c | Wagner at the wall | " + " | ".join(f"{0.5 * k:g}–{0.5 * (k + 1):g} h0"
                                                      for k in range(args.bins)) + " |")
    print("|---" * (args.bins + 2) + "|")
    for frac in args.stations:
        xs = frac * c
        p_w = float(wagner.wedge_pressure(np.array([xs]), t, hist, beta, 1000.0)[0])
        near = (np.abs(along * math.cos(beta) - xs) < 0.01) & (off > 0.0)
        cells = []
        for k in range(args.bins):
            m = near & (off >= 0.5 * k * h0) & (off < 0.5 * (k + 1) * h0)
            cells.append(f"{p[m].mean() / 1e3:.0f}" if m.any() else "–")
        print(f"| {frac:g} | {p_w / 1e3:.0f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
