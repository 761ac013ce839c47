#!/usr/bin/env python3
"""Time-mean load of a body over a window, by both estimates, against a reference value.

    python3 tools/mean_load.py RUN_DIR [--window 0.3 0.6] [--component Fy]
        [--reference 392.4]

Reads RUN_DIR/bodies.csv (`slamsph run`, one body), takes the rows with t in the window, and
prints the mean of the component by the pressure estimate (e.g. `Fy`) and by the ghost-exchange estimate
(`Fy_ghost`), with their relative error against --reference when given. Exit status 2 on a
missing file or column.
"""

import argparse
import csv
import sys
from pathlib import Path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--window", type=float, nargs=2, default=(0.3, 0.6))
    ap.add_argument("--component", default="Fy")
    ap.add_argument("--reference", type=float)
    args = ap.parse_args()
    path = args.run / "bodies.csv"
    if not path.is_file():
        print(f"mean_load: {path}: no bodies.csv", file=sys.stderr)
        sys.exit(2)
    with path.open() as f:
        rows = [r for r in csv.DictReader(f) if args.window[0] < float(r["t"]) <= args.window[1]]
    for key in (args.component, args.component + "_ghost"):
        if not rows or key not in rows[0]:
            print(f"mean_load: {path}: no column {key} or no row in the window", file=sys.stderr)
            sys.exit(2)
        mean = sum(float(r[key]) for r in rows) / len(rows)
        err = f" ({100.0 * (mean / args.reference - 1.0):+.2f} %)" if args.reference else ""
        print(f"{key}: mean {mean:.6g} over {len(rows)} rows{err}")


if __name__ == "__main__":
    main()
