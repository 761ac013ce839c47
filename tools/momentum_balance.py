#!/usr/bin/env python3
"""Momentum balance of a constant-velocity entry: the fluid's vertical momentum against the
impulse of each load estimate and of the similarity force.

    python3 tools/momentum_balance.py RUN_DIR --cv 212.78 [--V 6.15] [--basin BASIN_DIR]

The fluid starts at rest (t = 0 at contact), so its vertical momentum at the last snapshot of
fields.h5, Σ m v_y, is minus the impulse the hull gave it (gravity is balanced by the basin at
rest; the wave reflected by the basin has not come back). The ghost-exchange estimate is that
exchange by construction (the momentum terms of the pair loop between the fluid and the hull's
ghosts), the pressure estimate is an integral of sampled pressures: the balance says which of
the two the simulated flow agrees with, and how far that flow is from the similarity force
Cv ρ V^3 t (impulse Cv ρ V^3 t^2 / 2). --basin names a run of the same scene with the body out
of the water (e.g. --set body.wedge.y_m=1 --set body.wedge.vy_ms=0): its fluid momentum, the
basin's own drift, is taken off first. Exit status 2 on a missing file.
"""

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import plot_fields  # noqa: E402


def fluid_momentum(run):
    """(t, downward vertical momentum of the fluid) at the last complete snapshot of
    run/fields.h5."""
    path = plot_fields.fields_path(run)
    snap = plot_fields.read_snapshot(path, plot_fields.read_snapshot_list(path)[-1][0],
                                     ("mass", "vy"))
    return snap["time_s"], -float(np.sum(snap["mass"] * snap["vy"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--cv", type=float, required=True)
    ap.add_argument("--V", type=float, default=6.15)
    ap.add_argument("--basin", type=Path)
    args = ap.parse_args()
    if not (args.run / "bodies.csv").is_file():
        print(f"momentum_balance: {args.run / 'bodies.csv'}: missing", file=sys.stderr)
        sys.exit(2)
    try:
        t_end, momentum = fluid_momentum(args.run)
        t_basin, drift = fluid_momentum(args.basin) if args.basin else (t_end, 0.0)
    except plot_fields.FieldsFileError as err:
        print(f"momentum_balance: {err}", file=sys.stderr)
        sys.exit(2)
    if args.basin:
        if abs(t_basin - t_end) > 1e-9:
            print(f"momentum_balance: {args.basin}: last snapshot at {t_basin} s, not {t_end} s",
                  file=sys.stderr)
            sys.exit(2)
        print(f"basin drift {drift:.2f} N s/m taken off")
        momentum -= drift
    with (args.run / "bodies.csv").open() as f:
        rows = [r for r in csv.DictReader(f) if float(r["t"]) <= t_end + 1e-12]
    t = np.array([float(r["t"]) for r in rows])
    out = {"fluid momentum (downward), from the hull": momentum,
           "impulse, pressure estimate": float(np.trapz([float(r["Fy"]) for r in rows], t)),
           "impulse, ghost estimate": float(np.trapz([float(r["Fy_ghost"]) for r in rows], t)),
           "impulse, similarity": args.cv * 1000.0 * args.V**3 * t[-1] ** 2 / 2.0}
    print(f"0 to {t[-1]:.4g} s [N s/m]; relative to the fluid momentum:")
    for k, v in out.items():
        print(f"  {k}: {v:.2f} ({100.0 * (v / momentum - 1.0):+.1f} %)")


if __name__ == "__main__":
    main()
