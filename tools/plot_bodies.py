#!/usr/bin/env python3
"""Plots and error metrics of the body outputs of a slamsph run (wedge water entry).

    python3 tools/plot_bodies.py OUT_DIR [--out DIR] [--reference zhao|similarity|none]
        [--V 6.15] [--deadrise 30] [--window 0.003 0.015] [--body NAME] [--smooth 0.0005]

Reads OUT_DIR/bodies.csv, sensors.csv, profiles/<t>.csv and case.toml (the resolved case) and
writes PNGs and metrics.json to DIR (default OUT_DIR/plots/):

  force.png              Fy (pressure integration) and Fy_ghost (ghost momentum exchange) per
                         metre vs t since first contact; reference zhao: ZFA's nonlinear 2-D
                         computation and the measured force of Zhao et al. (1996) Fig. 15a, both
                         / 0.2 m (measuring section); similarity: F = Cv rho V^3 t (Cv = 13.83);
                         free bodies: the momentum-theory drop model (tools/wagner.py); the
                         Wagner knuckle-wetting instant;
  force_coefficient.png  F / (rho V^3 t) for runs at constant velocity, with Cv (similarity) and the
                         classical and generalised Wagner values;
  motion.png             V = -vy (downward positive, the convention of the measured V(t)) and y
                         of G and of the keel vs t, with the measured V(t) (zhao) and the drop
                         model (free bodies);
  sensors.png            sensors.csv time series, with the generalised Wagner pressure at the sensor
                         height for [[sensor]] entries given by z_m on a wedge;
  profile_<t>.png        P along the two bottom faces of a wedge vs height above the keel (both
                         sides) against the generalised Wagner pressure at that t.

Time origin: first contact, the instant the lowest hull point (from case.toml's hull and the pose in
bodies.csv) reaches the still-water level (y = 0 for the half-disc basin, else the highest
fluid-block top); a run whose hull starts at or below it has t0 = its first output time (--t0 forces
a value). Wagner pressures use the measured V(t) (zhao), the constant V (similarity) or the run's
own -vy (none). metrics.json / stdout: over --window (s since contact) the mean relative error
mean((F - R) / R), the mean absolute relative error and the error of the mean (mean F / mean R - 1)
of Fy and Fy_ghost against each reference R; the mean force coefficient (constant V); for drops the
velocity errors; each z_m sensor on a wedge face against the generalised Wagner pressure where it
is wetted (error of the mean, mean |P - P_W| / mean P_W); the profile peaks. Exit status 2 on
missing or malformed input.
"""

import argparse
import json
import math
import signal
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import wagner  # noqa: E402

from run_outputs import (  # noqa: E402
    EXIT_USAGE, FACE_TOL_M, GEOM_TOL_M, REFERENCE_DIR, SIMILARITY_CSV, SIMILARITY_WEDGES_CSV,
    ZHAO_FORCE_CSV,
    ZHAO_MASS_KG_PER_M, ZHAO_SECTION_M, ZHAO_VELOCITY_CSV, BodyTrack, InputError, body_config,
    body_index, body_series, contact_time, hull_geometry, read_case, read_table, smooth,
    still_water_level)


def error_stats(t, f, t_ref, f_ref, window):
    """Relative errors of f(t) against the reference interpolated at t, over the window."""
    ref = np.interp(t, t_ref, f_ref)
    m = (t >= window[0]) & (t <= window[1]) & (np.abs(ref) > 1e-12)
    if not np.any(m):
        return None
    rel = (f[m] - ref[m]) / ref[m]
    median = float(np.median(rel))
    k = int(np.argmax(np.abs(rel - median)))
    return {"n_samples": int(m.sum()), "mean_rel_error": float(rel.mean()),
            "mean_abs_rel_error": float(np.abs(rel).mean()),
            "rel_error_of_mean": float(f[m].mean() / ref[m].mean() - 1.0),
            "median_rel_error": median, "largest_excursion": float(rel[k] - median),
            "largest_excursion_t_s": float(t[m][k])}


def similarity_cv(deadrise_deg):
    """Cv of the similarity solution at `deadrise_deg`: the 30 deg table's value at 30 deg, else
    log-linear between the rows of similarity_wedges.csv (10-45 deg; None outside)."""
    if abs(deadrise_deg - 30.0) < 1e-9:
        header, d = read_table(REFERENCE_DIR / SIMILARITY_CSV)
        return float(d[0, header.index("Cv")])
    # Not every angle has every column: empty cells are read as missing.
    header, table = read_table(REFERENCE_DIR / SIMILARITY_WEDGES_CSV, allow_missing=True)
    beta, cv = table[:, header.index("beta_deg")], table[:, header.index("Cv")]
    keep = np.isfinite(cv)
    beta, cv = beta[keep], cv[keep]
    if not beta.min() <= deadrise_deg <= beta.max():
        return None
    return float(np.exp(np.interp(deadrise_deg, beta, np.log(cv))))


def load_references(kind, rho, v0, t_end, deadrise_deg=30.0):
    """{label: (t, F [N/m])} force references and the Wagner velocity history for `kind`."""
    refs, history, cv = {}, None, None
    if kind == "zhao":
        header, d = read_table(REFERENCE_DIR / ZHAO_FORCE_CSV)
        for label, column in (("ZFA nonlinear 2-D / 0.2 m", "F_nonlinear2D_N"),
                              ("measured / 0.2 m", "F_measured_N")):
            refs[label] = (d[:, 0], d[:, header.index(column)] / ZHAO_SECTION_M)
        history = wagner.VelocityHistory.from_csv(REFERENCE_DIR / ZHAO_VELOCITY_CSV)
    elif kind == "similarity":
        cv = similarity_cv(deadrise_deg)
        if cv is not None:
            t = np.array([0.0, max(t_end, 1e-6)])
            refs[f"similarity {cv:.4g} rho V^3 t"] = (t, cv * rho * v0**3 * t)
        history = wagner.VelocityHistory.constant(v0)
    return refs, history, cv


def save(fig, path, written):
    """Write and close a figure."""
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    import matplotlib.pyplot as plt  # noqa: PLC0415

    plt.close(fig)
    written.append(str(path))


def plot_force(ctx, plt, written):
    """force.png: Fy, Fy_ghost and references."""
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, style in (("Fy", "-"), ("Fy_ghost", "--")):
        f = ctx["series"][key]
        ax.plot(ctx["t"], f / 1e3, style, lw=0.6, alpha=0.4 if ctx["smooth"] > 0 else 1.0,
                label=f"{key} (raw)" if ctx["smooth"] > 0 else key)
        if ctx["smooth"] > 0:
            ax.plot(ctx["t"], smooth(ctx["t"], f, ctx["smooth"]) / 1e3, style, lw=1.6,
                    label=f"{key} (mean over {ctx['smooth'] * 1e3:g} ms)")
    for label, (tr, fr) in ctx["refs"].items():
        ax.plot(tr, fr / 1e3, "o-" if len(tr) > 2 else "k:", ms=3, lw=1.2, label=label)
    if ctx["model"] is not None:
        ax.plot(ctx["model"]["t"], ctx["model"]["F"] / 1e3, "k-.", lw=1.2, label="drop model")
    ax.axvspan(*ctx["window"], color="0.9", zorder=0, label="error window")
    if ctx["t_knuckle"] is not None and ctx["t_knuckle"] <= ctx["t"].max():
        ax.axvline(ctx["t_knuckle"], color="0.5", ls=":", lw=1,
                   label=f"Wagner knuckle wetting ({ctx['t_knuckle'] * 1e3:.1f} ms)")
    ax.set_xlabel("t since first contact [s]")
    ax.set_ylabel("vertical force [kN/m]")
    ax.set_title(f"{ctx['name']}: vertical force per metre")
    ax.legend(fontsize=7)
    save(fig, ctx["dir"] / "force.png", written)


def plot_coefficient(ctx, plt, written):
    """force_coefficient.png: F / (rho V^3 t) at constant velocity."""
    t, rho, v = ctx["t"], ctx["rho"], ctx["V"]
    m = t > 0.25 * ctx["window"][0]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key in ("Fy", "Fy_ghost"):
        f = smooth(t, ctx["series"][key], ctx["smooth"])
        ax.plot(t[m], f[m] / (rho * v**3 * t[m]), lw=1, label=key)
    beta = ctx["beta"]
    lines = {f"similarity {ctx['cv'] or 13.83:g}": ctx["cv"] or 13.83,
             "classical Wagner": math.pi**3 / (4.0 * math.tan(beta)**2)}
    hist = wagner.VelocityHistory.constant(v)
    f_gen = wagner.generalised_force(0.01, hist, beta, rho)[0]
    lines["generalised Wagner (p>0)"] = float(f_gen / (rho * v**3 * 0.01))
    for (label, value), style in zip(lines.items(), ("k-", "k:", "k--")):
        ax.axhline(value, ls=style[1:], color="k", lw=1, label=f"{label} = {value:.2f}")
    ax.axvspan(*ctx["window"], color="0.9", zorder=0)
    ax.set_ylim(0, 2.0 * lines["classical Wagner"])
    ax.set_xlabel("t since first contact [s]")
    ax.set_ylabel("F / (rho V^3 t)")
    ax.set_title(f"{ctx['name']}: force coefficient, V = {v:g} m/s")
    ax.legend(fontsize=7)
    save(fig, ctx["dir"] / "force_coefficient.png", written)


def plot_motion(ctx, plt, written):
    """motion.png: downward velocity and heights of G and keel."""
    t, s = ctx["t"], ctx["series"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(t, -s["vy"], label="run: V = -vy")
    if ctx["measured_v"] is not None:
        a1.plot(*ctx["measured_v"], "o-", ms=3, label="measured V (Zhao et al. 1996, down +)")
    g0 = float(np.interp(0.0, t, s["y"]))
    keel = ctx["keel_y"] - ctx["swl"]
    a2.plot(t, s["y"] - g0, label=f"run: y_G - y_G(t0) ({g0:.4g} m)")
    a2.plot(t, keel, label="run: keel height above still water")
    if ctx["measured_v"] is not None:
        hist = wagner.VelocityHistory(*ctx["measured_v"])
        a2.plot(t[t >= 0], -hist.penetration(t[t >= 0]), ":", label="-int V_measured dt")
    if ctx["model"] is not None:
        mdl = ctx["model"]
        a1.plot(mdl["t"], mdl["V"], "k-.", label=f"drop model (M = {ctx['mass']:g} kg/m)")
        a2.plot(mdl["t"], -mdl["h"], "k-.", label="drop model: -h")
    a1.set_ylabel("V, downward [m/s]")
    a2.set_ylabel("height [m]")
    a2.set_xlabel("t since first contact [s]")
    a1.set_title(f"{ctx['name']}: motion")
    for a in (a1, a2):
        a.legend(fontsize=7)
    save(fig, ctx["dir"] / "motion.png", written)


def wedge_sensor_abscissa(sensor, ctx):
    """|x| from the keel of a z_m sensor on a wedge's bottom face, else None."""
    if ctx["hull"].get("shape", "wedge") != "wedge" or "z_m" not in sensor:
        return None
    z = sensor["z_m"]
    return z / math.tan(ctx["beta"]) if z <= ctx["knuckle_z"] else None


def plot_sensors(ctx, plt, written):
    """sensors.png: sensor pressures (kPa) and Wagner at the same heights."""
    header, d = read_table(ctx["out_dir"] / "sensors.csv")
    if len(header) < 2 or d.shape[0] == 0:
        return
    t = d[:, 0] - ctx["t0"]
    sensors = {s.get("name"): s for s in ctx["case"].get("sensor", [])}
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, name in enumerate(header[1:], start=1):
        line, = ax.plot(t, smooth(t, d[:, i], ctx["smooth"]) / 1e3, lw=1, label=name)
        x = wedge_sensor_abscissa(sensors.get(name, {}), ctx)
        if x is not None and ctx["history"] is not None:
            tw = np.linspace(0.0, max(t.max(), 1e-6), 400)
            hist, beta, rho = ctx["history"], ctx["beta"], ctx["rho"]
            pw = np.array([wagner.wedge_pressure([x], ti, hist, beta, rho)[0] for ti in tw])
            ax.plot(tw, pw / 1e3, "--", color=line.get_color(), lw=1, label=f"{name}: Wagner")
    ax.set_xlabel("t since first contact [s]")
    ax.set_ylabel("pressure [kPa]")
    ax.set_title(f"{ctx['name']}: sensors")
    ax.legend(fontsize=7)
    save(fig, ctx["dir"] / "sensors.png", written)


def sensor_metrics(ctx):
    """Each z_m sensor on a wedge face against the generalised Wagner pressure at its point, over
    the window, where Wagner has wetted it: the error of the time mean, and the mean |P - P_W|
    relative to the mean of P_W (pointwise, robust where P_W is small)."""
    path = ctx["out_dir"] / "sensors.csv"
    if ctx["history"] is None or not path.is_file():
        return {}
    header, d = read_table(path)
    if len(header) < 2 or d.shape[0] == 0:
        return {}
    t = d[:, 0] - ctx["t0"]
    win = ctx["window"]
    sensors = {s.get("name"): s for s in ctx["case"].get("sensor", [])}
    out = {}
    for i, name in enumerate(header[1:], start=1):
        x = wedge_sensor_abscissa(sensors.get(name, {}), ctx)
        if x is None:
            continue
        m = (t >= win[0]) & (t <= win[1])
        pw = np.array([wagner.wedge_pressure([x], ti, ctx["history"], ctx["beta"], ctx["rho"])[0]
                       for ti in t[m]])
        wet = pw > 0.0
        if not np.any(wet):
            continue
        p, pw = d[m, i][wet], pw[wet]
        out[name] = {"n_samples": int(wet.sum()),
                     "rel_error_of_mean": float(np.mean(p) / np.mean(pw) - 1.0),
                     "mean_abs_dev_over_mean": float(np.mean(np.abs(p - pw)) / np.mean(pw))}
    return out


def plot_profile(ctx, path, plt, written):
    """profile_<t>.png: P on both bottom faces vs height above the keel, with Wagner; its peak."""
    header, d = read_table(path)
    col = {h: d[:, i] for i, h in enumerate(header)}
    t_run = float(path.stem)
    t = t_run - ctx["t0"]
    hull_xy = ctx["track"].to_hull(t_run, col["x"], col["z"])
    wet = col["wet"] > 0.5
    port = ctx["hull"].get("port_deadrise_deg", -1.0)
    tan_side = np.where(hull_xy[:, 0] >= 0.0, math.tan(ctx["beta"]),
                        math.tan(math.radians(port)) if port > 0 else math.tan(ctx["beta"]))
    # on a bottom face: below the knuckles and on the line z = |x| tan(beta) (not the deck)
    on_bottom = ((hull_xy[:, 1] <= ctx["knuckle_z"] + GEOM_TOL_M)
                 & (np.abs(hull_xy[:, 1] - np.abs(hull_xy[:, 0]) * tan_side) < FACE_TOL_M))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    sel = wet & on_bottom
    peak = None  # (max of the 3-point running mean along a face, its z, max sample)
    for side, sign, marker in (("starboard", 1.0, "o"), ("port", -1.0, "x")):
        m = sel & (sign * hull_xy[:, 0] >= 0.0)
        ax.plot(hull_xy[m, 1], col["P"][m] / 1e3, marker, ms=3, label=f"run, {side}")
        if m.sum() >= 3:
            p_avg = np.convolve(col["P"][m], np.ones(3) / 3.0, mode="valid")
            k = int(np.argmax(p_avg))
            if peak is None or p_avg[k] > peak[0]:
                peak = (float(p_avg[k]), float(hull_xy[m][k + 1, 1]), float(col["P"][m].max()))
    out = {"t_s": t, "file": path.name, "n_wet_bottom": int(sel.sum())}
    if ctx["history"] is not None and t > 0.0:
        z = np.linspace(0.0, ctx["knuckle_z"], 2001)
        x = z / math.tan(ctx["beta"])
        v, _, h, c, _ = wagner.wedge_state(t, ctx["history"], ctx["beta"])
        for clip, style in (("positive", "k-"), ("similarity", "k:")):
            p = wagner.wedge_pressure(x, t, ctx["history"], ctx["beta"], ctx["rho"], clip)
            ax.plot(z, p / 1e3, style, lw=1.2, label=f"generalised Wagner ({clip})")
        ax.axvline(h, color="0.6", ls="--", lw=0.8, label="still-water level (h)")
        ax.axvline(c * math.tan(ctx["beta"]), color="0.6", ls=":", lw=0.8,
                   label="Wagner spray root")
        if ctx["cv"] is not None and abs(math.degrees(ctx["beta"]) - 30.0) < 1e-6:
            # similarity reference of the 30 deg wedge: mark its peak
            ax.plot([(1.0 + 0.4243) * v * t], [6.927 * 0.5 * ctx["rho"] * v * v / 1e3], "k*", ms=9,
                    label="similarity peak")
        if peak is not None:
            q = 0.5 * ctx["rho"] * v * v
            p_w = wagner.wedge_pressure(x, t, ctx["history"], ctx["beta"], ctx["rho"])
            z_run = hull_xy[sel, 1]
            inner = z_run < 0.9 * c * math.tan(ctx["beta"])  # below the jet root region
            dev = col["P"][sel][inner] - np.interp(z_run[inner], z, p_w)
            out.update({"peak_Cp": peak[0] / q, "peak_z_over_h": peak[1] / h if h > 0 else None,
                        "max_sample_Cp": peak[2] / q, "wagner_peak_Cp": float(p_w.max() / q),
                        "wagner_peak_z_over_h": float(z[int(np.argmax(p_w))] / h),
                        "rms_dev_vs_wagner_inner_Cp":
                            float(np.sqrt(np.mean(dev**2)) / q) if dev.size else None})
    ax.set_xlabel("height above the keel [m]")
    ax.set_ylabel("P [kPa]")
    ax.set_title(f"{ctx['name']}: pressure on the bottom faces, t = {t:.4g} s since contact")
    ax.legend(fontsize=7)
    save(fig, ctx["dir"] / f"profile_{path.stem}.png", written)
    return out


def collect_metrics(ctx):
    """Error table rows and extra metrics over the window."""
    rows, t, s = [], ctx["t"], ctx["series"]
    refs = dict(ctx["refs"])
    if ctx["model"] is not None:
        refs["drop model"] = (ctx["model"]["t"], ctx["model"]["F"])
    for key in ("Fy", "Fy_ghost"):
        for label, (tr, fr) in refs.items():
            st = error_stats(t, s[key], tr, fr, ctx["window"])
            if st:
                rows.append({"quantity": key, "reference": label, **st})
    extra = {}
    if ctx["constant_v"]:
        m = (t >= ctx["window"][0]) & (t <= ctx["window"][1])
        for key in ("Fy", "Fy_ghost"):
            extra[f"mean_Cv_{key}"] = float(np.mean(s[key][m])
                                            / (ctx["rho"] * ctx["V"]**3 * np.mean(t[m])))
    vrefs = {}
    if ctx["measured_v"] is not None and not ctx["constant_v"]:
        vrefs["measured V"] = ctx["measured_v"]
    if ctx["model"] is not None:
        vrefs["drop model V"] = (ctx["model"]["t"], ctx["model"]["V"])
    for label, (tr, vr) in vrefs.items():
        st = error_stats(t, -s["vy"], tr, vr, ctx["window"])
        if st:
            rows.append({"quantity": "V=-vy", "reference": label, **st})
    return rows, extra


def parse_args(argv):
    """Command-line options."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out_dir", help="run output directory")
    p.add_argument("--out", default="", help="plot directory (default OUT_DIR/plots)")
    p.add_argument("--reference", choices=("zhao", "similarity", "none"), default="similarity")
    p.add_argument("--V", type=float, default=None,
                   help="entry velocity [m/s, down +] (default: -vy at t0)")
    p.add_argument("--deadrise", type=float, default=None, help="deg (default: the case's wedge)")
    p.add_argument("--window", type=float, nargs=2, default=(0.003, 0.015), metavar=("T1", "T2"))
    p.add_argument("--body", default=None, help="body name (default: the first [[body]])")
    p.add_argument("--smooth", type=float, default=0.0, help="running-mean width for plots [s]")
    p.add_argument("--mass", type=float, default=None,
                   help="drop-model mass [kg/m] (default: the case's, else 241)")
    p.add_argument("--t0", type=float, default=None, help="run time of first contact [s]")
    return p.parse_args(argv)


def build_context(args):
    """Everything the plots and metrics need."""
    out_dir = Path(args.out_dir)
    if not out_dir.is_dir():
        raise InputError(f"output directory not found: {out_dir}")
    case = read_case(out_dir)
    body = body_config(case, args.body)
    series = body_series(out_dir, body["name"])
    track = BodyTrack(body, series, hull_geometry(out_dir, body_index(case, body)))
    swl = still_water_level(case)
    t0, how = contact_time(series["t"], track.lowest_y(), swl)
    if args.t0 is not None:
        t0, how = args.t0, "given by --t0"
    t = series["t"] - t0
    hull = body.get("hull", {})
    deadrise = args.deadrise if args.deadrise is not None else hull.get("deadrise_deg", 30.0)
    beta = math.radians(deadrise)
    v0 = args.V if args.V is not None else float(-np.interp(t0, series["t"], series["vy"]))
    rho = case["fluid"]["rho0_kgm3"]
    g = case["physics"]["gravity_ms2"] if case["physics"].get("gravity", True) else 0.0
    refs, history, cv = load_references(args.reference, rho, v0, float(t.max()), deadrise)
    if args.reference == "none":
        keep = t > 0.0
        history = wagner.VelocityHistory(np.concatenate(([0.0], t[keep])),
                                         np.concatenate(([v0], -series["vy"][keep])))
    measured = None
    if args.reference == "zhao":
        measured = wagner.read_two_columns(REFERENCE_DIR / ZHAO_VELOCITY_CSV)
    vertices = track.vertices_
    area = 0.5 * abs(np.dot(vertices[:, 0], np.roll(vertices[:, 1], 1)) -
                     np.dot(vertices[:, 1], np.roll(vertices[:, 0], 1)))
    mass = args.mass or body.get("mass_kg_per_m", 0.0) or body.get("density_kgm3", 0.0) * area
    model = None
    if body.get("mode") == "free":
        mass = mass or ZHAO_MASS_KG_PER_M
        model = wagner.drop_model(v0, mass, rho, wagner.SIMILARITY_CV_30, g,
                                  max(float(t.max()), 1e-4))
    vy = series["vy"]
    t_knuckle = None
    if history is not None and hull.get("shape", "wedge") == "wedge":
        t_knuckle = wagner.knuckle_wetting_time(history, beta, hull.get("half_breadth_m", 0.25))
    constant_v = bool(np.ptp(vy) <= 1e-9 * max(abs(vy[0]), 1.0) and abs(vy[0]) > 0.0)
    plot_dir = Path(args.out) if args.out else out_dir / "plots"
    plot_dir.mkdir(parents=True, exist_ok=True)
    is_wedge = hull.get("shape", "wedge") == "wedge"
    knuckle = hull.get("half_breadth_m", 0.25) * math.tan(beta) if is_wedge else -1.0
    return {"out_dir": out_dir, "dir": plot_dir, "case": case, "body": body, "name": body["name"],
            "series": series, "track": track, "swl": swl, "t0": t0, "t0_how": how, "t": t,
            "keel_y": track.lowest_y(), "hull": hull, "beta": beta, "V": v0, "rho": rho,
            "refs": refs, "history": history, "cv": cv, "measured_v": measured, "model": model,
            "mass": mass, "constant_v": constant_v, "window": tuple(args.window),
            "smooth": args.smooth, "knuckle_z": knuckle, "t_knuckle": t_knuckle,
            "reference": args.reference}


def run(args):
    """Make the plots, print the table, write metrics.json."""
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    ctx = build_context(args)
    written = []
    plot_force(ctx, plt, written)
    if ctx["constant_v"]:
        plot_coefficient(ctx, plt, written)
    plot_motion(ctx, plt, written)
    if (ctx["out_dir"] / "sensors.csv").is_file():
        plot_sensors(ctx, plt, written)
    profiles = []
    if ctx["knuckle_z"] > 0.0:
        paths = sorted((ctx["out_dir"] / "profiles").glob("*.csv"), key=lambda p: float(p.stem))
        for path in paths:
            profiles.append(plot_profile(ctx, path, plt, written))
    rows, extra = collect_metrics(ctx)
    sensor_rows = sensor_metrics(ctx)
    if sensor_rows:
        extra["sensors"] = sensor_rows
    win = ctx["window"]
    in_window = ctx["t"][(ctx["t"] >= win[0]) & (ctx["t"] <= win[1])]
    extra["window_covered_s"] = ([float(in_window.min()), float(in_window.max())]
                                 if in_window.size else None)
    metrics = {"out_dir": str(ctx["out_dir"]), "body": ctx["name"], "reference": ctx["reference"],
               "window_s": list(win), "t_contact_s": ctx["t0"], "t_contact_how": ctx["t0_how"],
               "V0_ms": ctx["V"], "rho_kgm3": ctx["rho"], "t_knuckle_wagner_s": ctx["t_knuckle"],
               "deadrise_deg": math.degrees(ctx["beta"]), "constant_velocity": ctx["constant_v"],
               "errors": rows, **extra, "profiles": profiles, "plots": written}
    (ctx["dir"] / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    print_report(ctx, metrics, in_window)
    print(f"wrote {len(written)} plots and metrics.json to {ctx['dir']}")
    return 0


def print_report(ctx, metrics, in_window):
    """The error table and profile peaks on stdout."""
    win = ctx["window"]
    print(f"{ctx['name']}: t0 = {ctx['t0']:.6g} s ({ctx['t0_how']}), V0 = {ctx['V']:.4g} m/s, "
          f"window {win[0]:g}-{win[1]:g} s since contact")
    if in_window.size and in_window.max() < win[1] - 1e-3 * (win[1] - win[0]):
        print(f"note: the run covers the window only up to t = {in_window.max():.4g} s")
    print(f"{'quantity':9s} {'reference':28s} {'n':>5s} {'mean rel':>9s} {'mean |rel|':>10s} "
          f"{'rel of mean':>11s}")
    for r in metrics["errors"]:
        print(f"{r['quantity']:9s} {r['reference']:28s} {r['n_samples']:5d} "
              f"{r['mean_rel_error']:+9.3f} {r['mean_abs_rel_error']:10.3f} "
              f"{r['rel_error_of_mean']:+11.3f}")
    for r in metrics["errors"]:
        # One sample far from the rest (a jet breaking up, the tank's echo) moves a short
        # window's mean by points: said, so that a mean is not read as the flow's.
        if abs(r.get("largest_excursion", 0.0)) > 0.25:
            print(f"note: {r['quantity']} vs {r['reference']}: one sample lies "
                  f"{100 * r['largest_excursion']:+.0f} % from the window's median "
                  f"({100 * r['median_rel_error']:+.1f} %) at t = "
                  f"{1e3 * r['largest_excursion_t_s']:.3g} ms")
    for key in ("mean_Cv_Fy", "mean_Cv_Fy_ghost"):
        if key in metrics:
            print(f"{key} = {metrics[key]:.3f}")
    for name, r in metrics.get("sensors", {}).items():
        print(f"sensor {name}: vs generalised Wagner over {r['n_samples']} wetted samples, "
              f"error of the mean {r['rel_error_of_mean']:+.3f}, mean |dev| / mean "
              f"{r['mean_abs_dev_over_mean']:.3f}")
    for p in metrics["profiles"]:
        if "peak_Cp" in p:
            print(f"profile t = {p['t_s']:.4g} s: peak Cp (3-pt mean) {p['peak_Cp']:.2f} at z/h "
                  f"{p['peak_z_over_h']:.2f}, max sample {p['max_sample_Cp']:.2f}; generalised "
                  f"Wagner {p['wagner_peak_Cp']:.2f} at z/h {p['wagner_peak_z_over_h']:.2f}; "
                  f"rms deviation (z < 0.9 z_root) {p['rms_dev_vs_wagner_inner_Cp']:.2f}")


def main(argv=None):
    """Entry point; exit status 2 on bad input."""
    if hasattr(signal, "SIGPIPE"):
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet when piped into head
    args = parse_args(argv)
    try:
        return run(args)
    except (InputError, KeyError, ValueError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
