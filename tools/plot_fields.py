#!/usr/bin/env python3
"""Plot particle fields of a slamsph run from OUT_DIR/fields.h5.

fields.h5 holds one group per snapshot, /snap_NNNNNN, with the datasets x, y, vx, vy, rho, p, h,
mass, id (one value per particle, SI units) and the attribute time_s. This script draws the
particles of chosen snapshots as a scatter plot coloured by pressure (kPa), density or speed, with
equal axes, and writes one PNG per snapshot.

    python3 tools/plot_fields.py OUT_DIR                      # last snapshot, pressure
    python3 tools/plot_fields.py OUT_DIR --times 0.1 0.2      # snapshots nearest to 0.1 s and 0.2 s
    python3 tools/plot_fields.py OUT_DIR --field speed --out pngs/

Output defaults to OUT_DIR/plots/, files named <field>_<snapshot>.png. Exit status 2 on a missing or
malformed file. The functions read_snapshot_list and read_snapshot are also used by
tools/dambreak_front.py, plot_after_contact by tools/validation_report.py.
"""

import argparse
import re
import sys
from pathlib import Path

EXIT_USAGE = 2
SNAP_RE = re.compile(r"^snap_(\d+)$")
FIELD_NAMES = ("x", "y", "vx", "vy", "rho", "p", "h", "mass", "id")
# field -> (colour-bar label, factor from SI to the plotted unit, short title)
FIELD_INFO = {
    "p": ("p [kPa]", 1.0e-3, "pressure"),
    "rho": ("rho [kg/m^3]", 1.0, "density"),
    "speed": ("|v| [m/s]", 1.0, "speed"),
}


class FieldsFileError(Exception):
    """A missing or malformed fields.h5 (reported to the user, exit status 2)."""


def check_modules(names=("numpy", "h5py", "matplotlib")):
    """Import the modules the tools need or raise FieldsFileError with a hint."""
    import importlib  # noqa: PLC0415

    for module in names:
        try:
            importlib.import_module(module)
        except ImportError as err:
            raise FieldsFileError(
                f"cannot import {module} ({err}); run with a python3 that has numpy, h5py and "
                "matplotlib (e.g. /usr/bin/python3 with the packages of scripts/install-deps)"
            ) from err


def import_h5py():
    """Import h5py or raise FieldsFileError with a hint."""
    check_modules(("h5py",))
    import h5py  # noqa: PLC0415 (lazy, so that a missing module gives a clear message)

    return h5py


def fields_path(out_dir):
    """Path of OUT_DIR/fields.h5; raises FieldsFileError if it does not exist."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise FieldsFileError(f"output directory not found: {out_dir}")
    path = out_dir / "fields.h5"
    if not path.is_file():
        raise FieldsFileError(f"no fields.h5 in {out_dir}")
    return path


def snapshot_defect(group):
    """What makes an HDF5 group an incomplete snapshot, as a writer cut short (killed, disk
    full) leaves it: None when it has time_s and all of FIELD_NAMES, of one length."""
    if "time_s" not in group.attrs:
        return "no attribute time_s"
    sizes = set()
    for key in FIELD_NAMES:
        if key not in group:
            return f"no dataset '{key}'"
        sizes.add(group[key].shape)
    return None if len(sizes) == 1 else "datasets of different lengths"


def read_snapshot_list(path, warn=sys.stderr):
    """Return [(group name, time_s)] of the complete /snap_NNNNNN groups of `path`, sorted by
    time. Incomplete ones (a run cut short while writing) are left out, and `warn` is told which,
    and which snapshot is the last complete one."""
    h5py = import_h5py()
    snaps, broken = [], []
    try:
        with h5py.File(path, "r") as f:
            for name in f.keys():
                if not SNAP_RE.match(name) or not isinstance(f[name], h5py.Group):
                    continue
                defect = snapshot_defect(f[name])
                if defect is not None:
                    broken.append(f"{name} ({defect})")
                    continue
                snaps.append((name, float(f[name].attrs["time_s"])))
    except OSError as err:
        raise FieldsFileError(f"cannot read {path} (cut short while being written?): {err}") from err
    snaps.sort(key=lambda s: (s[1], s[0]))
    if broken and warn is not None:
        last = f"{snaps[-1][0]} at t = {snaps[-1][1]:.6g} s" if snaps else "none"
        print(f"warning: {path}: incomplete snapshot(s) left out: {', '.join(broken)}; "
              f"the last complete one is {last}", file=warn)
    if not snaps:
        raise FieldsFileError(f"{path} holds no complete /snap_NNNNNN groups")
    return snaps


def read_snapshot(path, name, names=FIELD_NAMES):
    """Return {dataset: 1-D numpy array} of group `name` for the datasets `names`."""
    import numpy as np  # noqa: PLC0415

    h5py = import_h5py()
    data = {}
    try:
        with h5py.File(path, "r") as f:
            group = f[name]
            for key in names:
                if key not in group:
                    raise FieldsFileError(f"{path}:/{name} has no dataset '{key}'")
                data[key] = np.asarray(group[key][()]).reshape(-1)
            data["time_s"] = float(group.attrs["time_s"])
    except OSError as err:
        raise FieldsFileError(f"cannot read {path}:/{name}: {err}") from err
    sizes = {key: data[key].size for key in names}
    if len(set(sizes.values())) > 1:
        raise FieldsFileError(f"{path}:/{name}: datasets differ in length {sizes}")
    return data


def select_snapshots(snaps, times):
    """Snapshots nearest to each requested time (s); the last snapshot if `times` is empty."""
    if not times:
        return [snaps[-1]]
    chosen = []
    for t in times:
        best = min(snaps, key=lambda s: abs(s[1] - t))
        if len(snaps) > 1:
            spacing = (snaps[-1][1] - snaps[0][1]) / (len(snaps) - 1)
            if abs(best[1] - t) > spacing:
                print(f"warning: no snapshot near t = {t} s; using {best[0]} at t = {best[1]} s",
                      file=sys.stderr)
        if best not in chosen:
            chosen.append(best)
    return chosen


def particle_spacing(data):
    """Median particle spacing sqrt(mass/rho) [m] (2-D: mass per unit depth)."""
    import numpy as np  # noqa: PLC0415

    ok = (data["rho"] > 0) & (data["mass"] > 0)
    if not np.any(ok):
        return 0.0
    return float(np.median(np.sqrt(data["mass"][ok] / data["rho"][ok])))


def field_values(data, field):
    """The plotted values of `field` in the unit of FIELD_INFO."""
    import numpy as np  # noqa: PLC0415

    if field == "speed":
        values = np.hypot(data["vx"], data["vy"])
    else:
        values = data[field]
    return values * FIELD_INFO[field][1]


def plot_snapshot(data, name, field, png, opts):
    """Write one scatter plot of snapshot `data` coloured by `field` to `png`."""
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415
    import numpy as np  # noqa: PLC0415

    x, y = data["x"], data["y"]
    values = field_values(data, field)
    if opts.window:  # keep the particles inside the requested window
        import numpy as np  # noqa: PLC0415
        x0, x1, y0, y1 = opts.window
        keep = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
        data = {k: (v[keep] if hasattr(v, "shape") and v.shape == x.shape else v)
                for k, v in data.items()}
        x, y, values = x[keep], y[keep], values[keep]
    label, _, title = FIELD_INFO[field]
    if x.size == 0:
        raise FieldsFileError(f"/{name} holds no particles")
    dx = particle_spacing(data)
    pad = max(2.0 * dx, 1e-9)
    xmin, xmax = float(x.min()) - pad, float(x.max()) + pad
    ymin, ymax = float(y.min()) - pad, float(y.max()) + pad
    aspect = (ymax - ymin) / (xmax - xmin)
    width = 9.0
    height = min(max(width * aspect * 0.85 + 1.2, 2.5), 12.0)
    fig, ax = plt.subplots(figsize=(width, height), dpi=opts.dpi)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal", adjustable="box")
    if opts.clim:
        vmin, vmax = opts.clim
    else:  # robust limits: isolated pressure spikes should not wash out the field
        finite = values[np.isfinite(values)]
        vmin, vmax = (np.percentile(finite, [0.5, 99.5]) if finite.size else (0.0, 1.0))
        if vmax <= vmin:
            vmin, vmax = vmin - 0.5, vmax + 0.5
    size = opts.marker_size
    if size is None:  # marker diameter about one particle spacing on the page
        fig.tight_layout()
        ax.apply_aspect()
        px = abs(ax.transData.transform((dx, 0.0))[0] - ax.transData.transform((0.0, 0.0))[0])
        size = float(np.clip((0.9 * px * 72.0 / fig.dpi) ** 2, 0.05, 60.0))
    art = ax.scatter(x, y, c=values, s=size, marker="o", linewidths=0, cmap=opts.cmap, vmin=vmin,
                     vmax=vmax, rasterized=True)
    fig.colorbar(art, ax=ax, label=label, shrink=0.9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{title}, t = {data['time_s'] * 1e3:.2f} ms ({name}, {x.size} particles)")
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def plot_after_contact(out_dir, times, png_dir, t0=0.0, field="p", window=None, dpi=120):
    """Plot the snapshots nearest the run times t0 + t, t in `times` (s after first contact t0).

    Writes png_dir/<field>_<t in ms>ms_<snapshot>.png; returns [(t, snapshot name, its time_s,
    png, whether t0 + t lies after the last snapshot)]. Raises FieldsFileError."""
    path = fields_path(out_dir)
    snaps = read_snapshot_list(path)
    opts = argparse.Namespace(window=window, clim=None, marker_size=None, cmap="viridis", dpi=dpi)
    out = []
    for t in times:
        name, time_s = min(snaps, key=lambda s: abs(s[1] - (t0 + t)))
        png = Path(png_dir) / f"{field}_{t * 1e3:g}ms_{name}.png"
        plot_snapshot(read_snapshot(path, name), name, field, png, opts)
        out.append((t, name, time_s, png, t0 + t > snaps[-1][1]))
    return out


def parse_args(argv):
    """Command-line arguments."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir", help="run output directory holding fields.h5")
    parser.add_argument("--times", type=float, nargs="+", default=[],
                        help="times [s]; the nearest snapshot to each is plotted (default: last)")
    parser.add_argument("--field", choices=sorted(FIELD_INFO), default="p",
                        help="colour by pressure (kPa), density or speed (default: p)")
    parser.add_argument("--out", help="directory for the PNGs (default: OUT_DIR/plots)")
    parser.add_argument("--clim", type=float, nargs=2, metavar=("VMIN", "VMAX"),
                        help="colour limits in the plotted unit (default: 0.5-99.5 percentiles)")
    parser.add_argument("--marker-size", type=float,
                        help="scatter marker size [pt^2] (default: auto)")
    parser.add_argument("--cmap", default="viridis",
                        help="matplotlib colour map (default: viridis)")
    parser.add_argument("--dpi", type=int, default=150, help="PNG resolution (default: 150)")
    parser.add_argument("--window", type=float, nargs=4, metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                        help="plot only the particles inside this box [m] (e.g. around a body)")
    return parser.parse_args(argv)


def main(argv=None):
    """Entry point; returns the exit status."""
    opts = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        check_modules()
        path = fields_path(opts.out_dir)
        snaps = read_snapshot_list(path)
        png_dir = Path(opts.out) if opts.out else Path(opts.out_dir) / "plots"
        png_dir.mkdir(parents=True, exist_ok=True)
        for name, _ in select_snapshots(snaps, opts.times):
            data = read_snapshot(path, name)
            png = png_dir / f"{opts.field}_{name}.png"
            plot_snapshot(data, name, opts.field, png, opts)
            print(f"{png}  (t = {data['time_s']:.6g} s)")
    except (FieldsFileError, OSError) as err:
        print(f"plot_fields.py: error: {err}", file=sys.stderr)
        return EXIT_USAGE
    return 0


if __name__ == "__main__":
    sys.exit(main())
