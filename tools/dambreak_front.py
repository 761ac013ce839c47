#!/usr/bin/env python3
"""Surge front of a dam-break run against experiment (Martin & Moyce 1952, Koshizuka & Oka 1996).

Reads OUT_DIR/fields.h5 (see tools/plot_fields.py), finds the surge front x_front(t) of every
snapshot, nondimensionalises it as Martin & Moyce do,

    Z = (x_front - x_wall) / a,    T = n t sqrt(g / a) = t sqrt(n^2 g / a),

(a: initial column width, n^2 a: initial column height, x_wall: the wall behind the column),
prints a table, compares it with the experimental CSVs of tests/data/*surge_front*.csv whose
"# n2:" key matches --n2, and writes a PNG of Z(T).

The front is the largest x of a particle in the bottom band y < y_bed + band that is not isolated:
it needs at least --min-neighbours other particles within 2 dx (dx: the particle spacing, median
sqrt(mass/rho)), so that droplets thrown ahead do not count. --method percentile takes the
99.9th percentile of x in the band instead, --method max the plain maximum. The front is the
particle centre (Z(0) = 1 - dx/(2a)); --edge adds dx/2.

Martin & Moyce's times have no exact origin (they are normalised between runs at a front station),
so besides Z - Z_exp at equal T the script reports the time lead T_sim(Z) - T_exp(Z) at the
experimental stations; --t-shift adds a constant to the simulated T, and --origin Z0,T0 gives the
simulated record an experiment's own time origin instead (the shift that makes the front pass Z0
at T0: Martin & Moyce's Table 1 has T = 0.80 at Z = 1.44). The relative error |Z / Z_exp - 1| at
the experimental times is reported over T <= 1.5 and T <= 3 (the bounds the dam-break test holds), and for
n^2 != 2 also over t sqrt(2 g / a) <= 1.5 and 3 (the time in which the issue states them).

    python3 tools/dambreak_front.py OUT_DIR --a 1.0 [--n2 2] [--out PNG] [--csv FILE]

Exit status 2 on missing or malformed input.
"""

import argparse
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_fields import (EXIT_USAGE, FieldsFileError, check_modules,  # noqa: E402
                         fields_path, read_snapshot, read_snapshot_list)

DATA_DIR = Path(__file__).resolve().parent.parent / "tests" / "data"
FRONT_FIELDS = ("x", "y", "mass", "rho")


def read_experiment(path):
    """Read a T,Z CSV with '#' header lines; returns dict(label, n2, T, Z, path)."""
    import numpy as np  # noqa: PLC0415

    path = Path(path)
    if not path.is_file():
        raise FieldsFileError(f"experimental data file not found: {path}")
    label, n2, rows = path.stem, None, []
    for line in path.read_text().splitlines():
        text = line.strip()
        if not text:
            continue
        if text.startswith("#"):
            key, _, value = text[1:].strip().partition(":")
            if key.strip() == "n2" and value.strip():
                n2 = float(value)
            elif key.strip() == "label" and value.strip():
                label = value.strip()
            continue
        if text.replace(" ", "").upper() == "T,Z":
            continue
        try:
            rows.append([float(v) for v in text.split(",")[:2]])
        except ValueError as err:
            raise FieldsFileError(f"{path}: bad line '{text}'") from err
    if not rows:
        raise FieldsFileError(f"{path}: no T,Z rows")
    data = np.array(rows)
    return {"label": label, "n2": n2, "T": data[:, 0], "Z": data[:, 1], "path": path}


def default_experiments(n2):
    """The experiments of tests/data whose n2 key equals `n2`."""
    found = []
    for path in sorted(DATA_DIR.glob("*surge_front*.csv")):
        exp = read_experiment(path)
        if exp["n2"] is not None and abs(exp["n2"] - n2) <= 1e-6 * max(1.0, n2):
            found.append(exp)
    return found


def particle_spacing(data):
    """Median particle spacing sqrt(mass/rho) [m] (2-D: mass per unit depth)."""
    import numpy as np  # noqa: PLC0415

    ok = (data["rho"] > 0) & (data["mass"] > 0)
    if not np.any(ok):
        raise FieldsFileError("cannot estimate dx: no particle with mass > 0 and rho > 0")
    return float(np.median(np.sqrt(data["mass"][ok] / data["rho"][ok])))


def front_position(x, y, opts):
    """x of the surge front (see module doc); NaN when no particle qualifies."""
    import numpy as np  # noqa: PLC0415

    band = y < opts.y_bed + opts.band
    if not np.any(band):
        return math.nan
    xb = x[band]
    if opts.method == "max":
        return float(xb.max())
    if opts.method == "percentile":
        return float(np.percentile(xb, opts.percentile))
    # inclusive: the front particle of a one-particle film has neighbours at dx and 2 dx
    radius = 2.0 * opts.dx * (1.0 + 1e-9)
    order = np.argsort(x, kind="stable")
    xs, ys = x[order], y[order]
    yb = y[band]
    for c in np.argsort(-xb, kind="stable"):
        lo = np.searchsorted(xs, xb[c] - radius, side="left")
        hi = np.searchsorted(xs, xb[c] + radius, side="right")
        d2 = (xs[lo:hi] - xb[c]) ** 2 + (ys[lo:hi] - yb[c]) ** 2
        if np.count_nonzero(d2 <= radius * radius) - 1 >= opts.min_neighbours:  # -1: itself
            return float(xb[c])
    return math.nan


def time_leads(T, Z, exp):
    """T_sim - T_exp at each experimental station Z_exp the simulation front has passed."""
    import numpy as np  # noqa: PLC0415

    leads = []
    for te, ze in zip(exp["T"], exp["Z"]):
        above = np.nonzero(Z >= ze)[0]
        if above.size == 0 or above[0] == 0:
            continue  # not reached, or passed before the first snapshot
        i = above[0]
        ts = T[i - 1] + (ze - Z[i - 1]) * (T[i] - T[i - 1]) / (Z[i] - Z[i - 1])
        leads.append(ts - te)
    return np.array(leads)


def compare(T, Z, exp):
    """Z - Z_exp(T) over the experiment's T range and the time leads; dict of arrays."""
    import numpy as np  # noqa: PLC0415

    ok = np.isfinite(Z) & (T >= exp["T"].min()) & (T <= exp["T"].max())
    dz = Z[ok] - np.interp(T[ok], exp["T"], exp["Z"])
    good = np.isfinite(Z)
    return {"dz": dz, "lead": time_leads(T[good], Z[good], exp)}


def plot_front(T, Z, exps, png, opts):
    """Write the Z(T) plot with the experiments."""
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(figsize=(7.0, 5.0), dpi=150)
    shift = f", T shifted by {opts.t_shift:+.3f}" if opts.t_shift else ""
    ax.plot(T, Z, "-", color="k", lw=1.5, label=f"slamsph ({opts.method}){shift}")
    markers = ["o", "s", "^", "D", "v", "P"]
    for k, exp in enumerate(exps):
        ax.plot(exp["T"], exp["Z"], markers[k % len(markers)], ls="none", mfc="none", ms=6,
                label=exp["label"])
    ax.set_xlabel(f"T = t sqrt({opts.n2:g} g / a)")
    ax.set_ylabel("Z = x_front / a")
    ax.set_title(f"Dam-break surge front, a = {opts.a:g} m, n^2 = {opts.n2:g}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_xlim(left=0.0)
    ax.set_ylim(bottom=min(0.9, float(ax.get_ylim()[0])))
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def parse_args(argv):
    """Command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir", help="run output directory holding fields.h5")
    parser.add_argument("--a", type=float, required=True, help="initial column width a [m]")
    parser.add_argument("--n2", type=float, default=2.0,
                        help="column height / width n^2 (default 2); T = t sqrt(n^2 g / a)")
    parser.add_argument("--g", type=float, default=9.81, help="gravity [m/s^2] (default 9.81)")
    parser.add_argument("--x-wall", type=float,
                        help="x of the wall behind the column [m] (default: min x - dx/2 of the "
                        "first snapshot)")
    parser.add_argument("--y-bed", type=float,
                        help="y of the bed [m] (default: min y - dx/2 of the first snapshot)")
    parser.add_argument("--band", type=float,
                        help="height of the bottom band searched [m] (default max(0.1 a, 2 dx))")
    parser.add_argument("--dx", type=float,
                        help="particle spacing [m] (default: median sqrt(mass/rho) of the first "
                        "snapshot)")
    parser.add_argument("--method", choices=("neighbours", "percentile", "max"),
                        default="neighbours", help="front rule (default: neighbours)")
    parser.add_argument("--min-neighbours", type=int, default=2,
                        help="neighbours within 2 dx a front particle needs (default 2)")
    parser.add_argument("--percentile", type=float, default=99.9,
                        help="percentile for --method percentile (default 99.9)")
    parser.add_argument("--edge", action="store_true",
                        help="add dx/2 to the front (particle edge instead of centre; Z(0) = 1)")
    parser.add_argument("--t-shift", type=float, default=0.0,
                        help="constant added to the simulated T (default 0)")
    parser.add_argument("--origin", metavar="Z0,T0",
                        help="shift T so that the simulated front passes Z0 at T0 (the "
                        "experiment's time origin; replaces --t-shift)")
    parser.add_argument("--exp", nargs="*", default=None,
                        help="experimental T,Z CSV files, none if given empty (default: "
                        "tests/data/*surge_front*.csv with a matching n2 key)")
    parser.add_argument("--out", help="PNG path (default: OUT_DIR/plots/dambreak_front.png)")
    parser.add_argument("--csv", help="also write the simulated table to this CSV")
    opts = parser.parse_args(argv)
    if not opts.a > 0 or not opts.n2 > 0 or not opts.g > 0:
        parser.error("--a, --n2 and --g must be positive")
    if opts.origin is not None:
        try:
            z0, t0 = (float(v) for v in opts.origin.split(","))
        except ValueError:
            parser.error(f"--origin expects Z0,T0 (two numbers), got {opts.origin!r}")
        opts.origin = (z0, t0)
    return opts


def front_series(path, opts):
    """(t, x_front) arrays over all snapshots; fills the defaults of opts from the first one."""
    import numpy as np  # noqa: PLC0415

    snaps = read_snapshot_list(path)
    first = read_snapshot(path, snaps[0][0], FRONT_FIELDS)
    if first["x"].size == 0:
        raise FieldsFileError(f"{path}:/{snaps[0][0]} holds no particles")
    if opts.dx is None:
        opts.dx = particle_spacing(first)
    if opts.x_wall is None:
        opts.x_wall = float(first["x"].min()) - 0.5 * opts.dx
    if opts.y_bed is None:
        opts.y_bed = float(first["y"].min()) - 0.5 * opts.dx
    if opts.band is None:
        opts.band = max(0.1 * opts.a, 2.0 * opts.dx)
    t, xf = [], []
    for name, _ in snaps:
        data = first if name == snaps[0][0] else read_snapshot(path, name, FRONT_FIELDS)
        t.append(data["time_s"])
        xf.append(front_position(data["x"], data["y"], opts))
    return np.array(t), np.array(xf)


def main(argv=None):
    """Entry point; returns the exit status."""
    opts = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        check_modules()
        import numpy as np  # noqa: PLC0415

        path = fields_path(opts.out_dir)
        exps = ([read_experiment(p) for p in opts.exp] if opts.exp is not None
                else default_experiments(opts.n2))
        t, xf = front_series(path, opts)
        T = t * math.sqrt(opts.n2 * opts.g / opts.a) + opts.t_shift
        Z = (xf + (0.5 * opts.dx if opts.edge else 0.0) - opts.x_wall) / opts.a
        if opts.origin is not None:
            z0, t0 = opts.origin
            passed = time_leads(T - opts.t_shift, Z, {"T": [0.0], "Z": [z0]})
            if passed.size == 0:
                raise FieldsFileError(f"the front never passes Z0 = {z0:g} (--origin)")
            opts.t_shift = t0 - float(passed[0])
            T = t * math.sqrt(opts.n2 * opts.g / opts.a) + opts.t_shift
        print(f"# {path}: a = {opts.a:g} m, n^2 = {opts.n2:g}, g = {opts.g:g} m/s^2, "
              f"dx = {opts.dx:.4g} m, x_wall = {opts.x_wall:.4g} m, y_bed = {opts.y_bed:.4g} m, "
              f"band = {opts.band:.4g} m, method = {opts.method}, edge = {opts.edge}, "
              f"T shift = {opts.t_shift:g}")
        header = ["t_s", "T", "x_front_m", "Z"] + [f"Z_exp[{k}]" for k in range(len(exps))]
        print(" ".join(f"{h:>10}" for h in header))
        for ti, Ti, xi, Zi in zip(t, T, xf, Z):
            row = [f"{ti:10.5f}", f"{Ti:10.4f}", f"{xi:10.5f}", f"{Zi:10.4f}"]
            for exp in exps:
                inside = exp["T"].min() <= Ti <= exp["T"].max()
                z_exp = np.interp(Ti, exp["T"], exp["Z"])
                row.append(f"{z_exp:10.4f}" if inside else f"{'-':>10}")
            print(" ".join(row))
        for k, exp in enumerate(exps):
            res = compare(T, Z, exp)
            dz, lead = res["dz"], res["lead"]
            line = f"# Z_exp[{k}] = {exp['label']} ({exp['path'].name}):"
            if dz.size:
                line += (f" Z - Z_exp over {dz.size} snapshots: mean {dz.mean():+.3f}, "
                         f"rms {math.sqrt(float(np.mean(dz ** 2))):.3f}, max |.| "
                         f"{np.abs(dz).max():.3f};")
            else:
                line += " no snapshot inside its T range;"
            if lead.size:
                line += (f" T_sim - T_exp at {lead.size} stations: mean {lead.mean():+.3f}, "
                         f"rms {math.sqrt(float(np.mean(lead ** 2))):.3f};")
            rel = np.abs(np.interp(exp["T"], T, Z) / exp["Z"] - 1.0)
            covered = (exp["T"] >= T.min()) & (exp["T"] <= T.max())
            # tau = t sqrt(2 g / a), the time the dam-break bounds are stated in (= T when n^2 = 2)
            tau = exp["T"] * math.sqrt(2.0 / opts.n2)
            for name, x in (("T", exp["T"]), ("t sqrt(2g/a)", tau)):
                if name != "T" and opts.n2 == 2.0:
                    continue
                for limit in (1.5, 3.0):
                    inside = covered & (x <= limit)
                    if inside.any():
                        line += f" max |Z/Z_exp - 1| for {name} <= {limit:g}: " \
                                f"{rel[inside].max():.3f};"
            print(line)
        if not exps and opts.exp is None:
            print(f"# no experimental data with n2 = {opts.n2:g} in {DATA_DIR}", file=sys.stderr)
        if opts.csv:
            with open(opts.csv, "w", encoding="utf-8") as f:
                f.write("t_s,T,x_front_m,Z\n")
                for ti, Ti, xi, Zi in zip(t, T, xf, Z):
                    f.write(f"{ti:.8g},{Ti:.8g},{xi:.8g},{Zi:.8g}\n")
        png = Path(opts.out) if opts.out else Path(opts.out_dir) / "plots" / "dambreak_front.png"
        png.parent.mkdir(parents=True, exist_ok=True)
        plot_front(T, Z, exps, png, opts)
        print(f"# wrote {png}")
    except (FieldsFileError, OSError) as err:
        print(f"dambreak_front.py: error: {err}", file=sys.stderr)
        return EXIT_USAGE
    return 0


if __name__ == "__main__":
    sys.exit(main())
