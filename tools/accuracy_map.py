#!/usr/bin/env python3
"""Accuracy map of the constant-velocity wedge across deadrise, h0 and c0, and its error model.

    python3 tools/accuracy_map.py STUDY_DIR --out docs/validation/deadrise [--doc docs/validation/deadrise.md]

STUDY_DIR is the output folder of `slamsph study cases/studies/accuracy_map.toml` (its study.csv
with the metrics of tools/plot_bodies.py --reference similarity --window 0.003 0.006, and runs/ with
each run's run.json). Writes into --out:

  study.csv         a copy of the study's table;
  accuracy_map.csv  one row per completed run: deadrise, h0, c0, particles, steps, wall time, wall
                    push-outs, Wagner's scales at the end (contact-line Mach M = c'/c0, jet-root
                    thickness delta/h0), the Cv error of each load estimate against the similarity
                    solution, their disagreement, the pointwise force error, Cp_max and eta_max
                    errors of the hull profile at the end;
  error_model.json  the model ln e = k0 + k_mach ln M + k_res ln r + k_cross ln M ln r fitted to the
                    pointwise force error of each estimate (force: pressure, ghost; r = V t/h0) and
                    to the Cp_max error (r = delta/h0), with the range of the runs
                    (apps/run/AccuracyMap.cpp holds the same coefficients; a unit test compares);
                    with --peak-study CSV [CSV ...] (tools/peak_series.py --study over
                    cases/studies/peak_pressure.toml and peak_pressure_refined.toml) the peak
                    model is instead ln e = k0 + k_res ln(delta/h0) fitted to the error of the
                    time-mean profile's peak of those runs, with their own range ("peak_range");
  convergence.png   pointwise force error against h0 per deadrise and c0, both estimates;
  model.png         the fitted model against the measured errors.

and, with --doc, replaces the text between `<!-- map -->` and `<!-- /map -->` of that Markdown file
by the map's table.

    python3 tools/accuracy_map.py --refit-peak --out docs/validation/deadrise --peak-study CSV [CSV ...]

refits only the peak model of OUT/error_model.json and redraws OUT/model.png from the map's
committed accuracy_map.csv, without the map's run folders. Exit status 2 on a missing or
malformed input.
"""

import argparse
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run_outputs  # noqa: E402

EXIT_USAGE = 2
TOOLS = Path(__file__).resolve().parent
SIMILARITY_CSV = TOOLS.parent / "docs" / "validation" / "reference" / "similarity_wedges.csv"
BETA_KEY = "body.wedge.hull.deadrise_deg"
V_KEY = "V0_ms"
RHO = 1000.0
# Cp_max: the running mean of the hull profile over 2 h0 along the face (the particle spacing is
# 0.8 h0: a few particles), averaged over the profile instants, which the similarity solution
# says have the same Cp_max
PEAK_WINDOW_H0 = 2.0
MARK_BEGIN, MARK_END = "<!-- map -->", "<!-- /map -->"


def fail(msg):
    print(f"accuracy_map: {msg}", file=sys.stderr)
    sys.exit(EXIT_USAGE)


def similarity_table():
    """{beta_deg: (Cp_max or None, eta_max or None, Cv or None)} of the reference CSV."""
    rows = [r for r in SIMILARITY_CSV.read_text().splitlines() if r and not r.startswith("#")]
    out = {}
    for r in rows[1:]:
        b, cp, eta, cv = (r.split(",") + ["", "", ""])[:4]
        val = [float(x) if x.strip() else None for x in (cp, eta, cv)]
        out[float(b)] = tuple(val)
    return out


def num(row, key):
    v = row.get(key, "")
    try:
        return float(v)
    except ValueError:
        return math.nan


def profile_peak(csv_path, beta, v, t, h0, half_breadth):
    """(Cp_max, eta_max) of one hull profile (profiles/<t>.csv of a constant-velocity run): the
    largest running mean of P over PEAK_WINDOW_H0 smoothing lengths along either bottom face (wet
    samples below the knuckles), over 1/2 rho V^2, and its height above the still-water level
    over V t. None when fewer than three samples are wet."""
    data = np.genfromtxt(csv_path, delimiter=",", names=True)
    keel = -v * t
    knuckle = keel + half_breadth * math.tan(beta)
    best = None
    for sign in (1.0, -1.0):
        m = (data["wet"] > 0.5) & (sign * data["x"] >= 0.0) & (data["z"] < knuckle)
        if m.sum() < 3:
            continue
        order = np.argsort(sign * data["x"][m])
        s_along = np.hypot(data["x"][m][order], data["z"][m][order] - keel)
        pressure = data["P"][m][order]
        half = 0.5 * PEAK_WINDOW_H0 * h0
        for k in range(len(s_along)):
            w = np.abs(s_along - s_along[k]) <= half
            mean = float(pressure[w].mean())
            if best is None or mean > best[0]:
                best = (mean, float(data["z"][m][order][k]))
    if best is None:
        return None
    return best[0] / (0.5 * RHO * v * v), best[1] / (v * t)


def map_rows(study_dir):
    """The derived rows of the completed runs of a study folder."""
    path = study_dir / "study.csv"
    if not path.is_file():
        fail(f"{path}: no study.csv")
    with path.open() as f:
        rows = list(csv.DictReader(f))
    ref = similarity_table()
    out = []
    for r in rows:
        if r.get("status") != "completed":
            continue
        beta = num(r, BETA_KEY)
        h0, c0, v = num(r, "fluid.h0_m"), num(r, "fluid.c0_ms"), num(r, V_KEY)
        t_end = num(r, "window_s.1")
        if not all(math.isfinite(x) for x in (beta, h0, c0, v, t_end)):
            fail(f"{path}: row {r.get('index')}: missing deadrise, h0, c0, V0_ms or window")
        cp_ref, eta_ref, _ = ref.get(beta, (None, None, None))
        folders = sorted((study_dir / "runs").glob(f"{int(r['index']):02d}_*"))
        push = math.nan
        if not folders or not (folders[0] / "case.toml").is_file():
            fail(f"{study_dir / 'runs'}: no run folder with a case.toml for row {r['index']}")
        try:
            case = run_outputs.read_case(folders[0])
        except run_outputs.InputError as err:
            fail(str(err))
        half_breadth = float(case["body"][0]["hull"]["half_breadth_m"])
        if (folders[0] / "run.json").is_file():
            push = json.loads((folders[0] / "run.json").read_text()).get("wall_push_outs", math.nan)
        tan_b = math.tan(math.radians(beta))
        cdot = 0.5 * math.pi * v / tan_b
        delta = 0.25 * v * t_end * tan_b
        cv_p, cv_g = num(r, "mean_Cv_Fy"), num(r, "mean_Cv_Fy_ghost")
        peaks = []
        for prof in sorted((folders[0] / "profiles").glob("*.csv")):
            t_prof = float(prof.stem)
            if t_prof > 0.0:
                got = profile_peak(prof, math.radians(beta), v, t_prof, h0, half_breadth)
                if got is not None:
                    peaks.append(got)
        peak = float(np.mean([x[0] for x in peaks])) if peaks else math.nan
        eta = float(np.mean([x[1] for x in peaks])) if peaks else math.nan
        out.append({
            "deadrise_deg": beta, "h0_m": h0, "c0_ms": c0, "particles": int(num(r, "particles")),
            "steps": int(num(r, "steps")), "wall_s": num(r, "wall_s"), "wall_push_outs": push,
            "mach": cdot / c0, "jet_root_over_h0": delta / h0,
            "penetration_over_h0": v * t_end / h0,
            "cv_err_pressure": num(r, "errors.0.rel_error_of_mean"),
            "cv_err_ghost": num(r, "errors.1.rel_error_of_mean"),
            "estimates_disagree": cv_p / cv_g - 1.0,
            "pointwise_pressure": num(r, "errors.0.mean_abs_rel_error"),
            "pointwise_ghost": num(r, "errors.1.mean_abs_rel_error"),
            "cp_max": peak, "cp_max_err": peak / cp_ref - 1.0 if cp_ref else math.nan,
            "eta_max": eta, "eta_err": eta - eta_ref if eta_ref else math.nan,
        })
    if not out:
        fail(f"{path}: no completed run")
    return out


def fit(mach, r, err):
    """(k0, k_mach, k_res, k_cross, rms of the log residual) of the least-squares fit
    ln e = k0 + k_mach ln M + k_res ln r + k_cross ln M ln r: a power law in each measure whose
    exponent depends on the other (the order of convergence in h0 falls as the Mach number
    rises, and a higher c0 pays only at fine h0)."""
    lm, lr = np.log(mach), np.log(r)
    design = np.column_stack([np.ones_like(lm), lm, lr, lm * lr])
    coef, *_ = np.linalg.lstsq(design, np.log(err), rcond=None)
    res = design @ coef - np.log(err)
    return (*(float(c) for c in coef), float(np.sqrt(np.mean(res**2))))


# the resolution measure of each model: the force is an integral over the wetted length, so it
# goes with the penetration V t in h0 (the map's residuals: 0.28 in ln e against 0.41 with the jet
# root); the peak pressure sits in the jet root, so it goes with delta / h0 (1.80 against 2.12)
RESOLUTION = {"force": "penetration_over_h0", "ghost": "penetration_over_h0",
              "peak": "jet_root_over_h0"}


def measured_errors(rows):
    """{model name: the measured error each model is fitted to, per row}."""
    return {"force": np.array([x["pointwise_pressure"] for x in rows]),
            "ghost": np.array([x["pointwise_ghost"] for x in rows]),
            "peak": np.array([abs(x["cp_max_err"]) for x in rows])}


def model_json(rows):
    mach = np.array([x["mach"] for x in rows])
    out = {"source": "tools/accuracy_map.py over cases/studies/accuracy_map.toml",
           "form": "ln e = k0 + k_mach ln(cdot/c0) + k_res ln r + k_cross ln(cdot/c0) ln r",
           "range": {"mach": [float(mach.min()), float(mach.max())],
                     "deadrise_deg": [min(x["deadrise_deg"] for x in rows),
                                      max(x["deadrise_deg"] for x in rows)]}}
    for key in ("penetration_over_h0", "jet_root_over_h0"):
        v = [x[key] for x in rows]
        out["range"][key] = [float(min(v)), float(max(v))]
    for name, err in measured_errors(rows).items():
        r = np.array([x[RESOLUTION[name]] for x in rows])
        m = np.isfinite(err) & (err > 0.0)
        k0, km, kr, kc, rms = fit(mach[m], r[m], err[m])
        out[name] = {"resolution": RESOLUTION[name], "k0": k0, "k_mach": km, "k_res": kr,
                     "k_cross": kc, "rms_log": rms, "runs": int(m.sum())}
    return out


def peak_study_rows(paths):
    """The rows with a reference of one or more peak_study.csv files, in order."""
    rows = []
    for path in [paths] if isinstance(paths, (str, Path)) else paths:
        with Path(path).open() as f:
            rows += [r for r in csv.DictReader(f) if r.get("cp_mean_profile_err")]
    return rows


def peak_study_model(paths):
    """The peak model from peak_study.csv: ln e = k0 + k_res ln(delta/h0) over its runs (e the
    error of the time-mean profile's peak, 13 instants and two faces a run), and their range.
    One run's peak scatters by 10-20 % from one instant to the next, so the map's two-instant
    peak leaves a residual of a factor 6.5 in its four-coefficient fit; averaged over the
    instants the error follows the jet root's resolution alone. The study holds the contact line
    at Mach 0.02-0.09 (c0 = 640 m/s): too narrow a range to fit a Mach term, so there is none."""
    paths = [paths] if isinstance(paths, (str, Path)) else list(paths)
    rows = peak_study_rows(paths)
    names = " + ".join(Path(p).name for p in paths)
    if len(rows) < 3:
        fail(f"{names}: fewer than three runs with a reference")
    r = np.array([float(x["jet_root_over_h0"]) for x in rows])
    err = np.abs([float(x["cp_mean_profile_err"]) for x in rows])
    mach = np.array([float(x["mach"]) for x in rows])
    design = np.column_stack([np.ones_like(r), np.log(r)])
    coef, *_ = np.linalg.lstsq(design, np.log(err), rcond=None)
    res = design @ coef - np.log(err)
    model = {"resolution": "jet_root_over_h0", "k0": float(coef[0]), "k_mach": 0.0,
             "k_res": float(coef[1]), "k_cross": 0.0, "rms_log": float(np.sqrt(np.mean(res**2))),
             "runs": len(rows), "source": f"{names}: the time-mean profile's peak"}
    rng = {"mach": [float(mach.min()), float(mach.max())],
           "jet_root_over_h0": [float(r.min()), float(r.max())]}
    return model, rng


def model_at(coef, mach, r):
    lm, lr = np.log(mach), np.log(r)
    return np.exp(coef["k0"] + coef["k_mach"] * lm + coef["k_res"] * lr
                  + coef["k_cross"] * lm * lr)


FIELDS = ("deadrise_deg", "h0_m", "c0_ms", "particles", "steps", "wall_s", "wall_push_outs",
          "mach", "penetration_over_h0", "jet_root_over_h0", "cv_err_pressure", "cv_err_ghost", "estimates_disagree",
          "pointwise_pressure", "pointwise_ghost", "cp_max", "cp_max_err", "eta_max", "eta_err")


def write_csv(rows, path):
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        for x in rows:
            w.writerow([f"{x[k]:.6g}" if isinstance(x[k], float) else x[k] for k in FIELDS])


def pct(x):
    return "–" if not math.isfinite(x) else f"{100.0 * x:+.1f} %"


def markdown(rows, model):
    lines = ["| β | h0 | c0 | ċ/c0 | δ/h0 | Cv err, pressure / ghost | estimates apart | "
             "pointwise, pressure / ghost | Cp_max err | η_max err | particles | wall | push-outs |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for x in sorted(rows, key=lambda y: (y["deadrise_deg"], y["c0_ms"], -y["h0_m"])):
        eta = "–" if not math.isfinite(x["eta_err"]) else f"{x['eta_err']:+.3f}"
        lines.append(
            f"| {x['deadrise_deg']:g}° | {1e3 * x['h0_m']:g} mm | {x['c0_ms']:g} | "
            f"{x['mach']:.3f} | {x['jet_root_over_h0']:.2f} | {pct(x['cv_err_pressure'])} / "
            f"{pct(x['cv_err_ghost'])} | {pct(x['estimates_disagree'])} | "
            f"{100 * x['pointwise_pressure']:.1f} / {100 * x['pointwise_ghost']:.1f} % | "
            f"{pct(x['cp_max_err'])} | {eta} | {x['particles']:,} | {x['wall_s']:.0f} s | "
            f"{x['wall_push_outs']:,.0f} |".replace(",", " "))
    lines += ["", "Observed order of the pointwise force error (least-squares slope over the h0 "
              "levels):", "", "| β | c0 | levels | pressure estimate | ghost estimate |",
              "|---|---|---|---|---|"]
    for beta, c0, op, og, n in observed_orders(rows):
        lines.append(f"| {beta:g}° | {c0:g} | {n} | {op:.2f} | {og:.2f} |")
    lines.append("")
    symbol = {"penetration_over_h0": "V·t/h0", "jet_root_over_h0": "δ/h0"}
    for name in ("force", "ghost", "peak"):
        c = model[name]
        r = symbol[c["resolution"]]
        lines.append(f"* {name} model: ln e = {c['k0']:.3f} {c['k_mach']:+.3f}·ln M "
                     f"{c['k_res']:+.3f}·ln r {c['k_cross']:+.3f}·ln M·ln r, M = ċ/c0, r = {r}; "
                     f"residual {c['rms_log']:.2f} in ln e (a factor {math.exp(c['rms_log']):.2f}) "
                     f"over {c['runs']} runs" + (f" of {c['source']}" if "source" in c else ""))
    return "\n".join(lines) + "\n"


def observed_orders(rows):
    """[(beta, c0, order pressure, order ghost, levels)]: least-squares slope of log(pointwise
    error) against log(h0) over the levels of each (deadrise, c0)."""
    out = []
    for beta in sorted({x["deadrise_deg"] for x in rows}):
        for c0 in sorted({x["c0_ms"] for x in rows}):
            sel = [x for x in rows if x["deadrise_deg"] == beta and x["c0_ms"] == c0]
            if len(sel) < 3:
                continue
            lh = np.log([x["h0_m"] for x in sel])
            orders = [float(np.polyfit(lh, np.log([x[k] for x in sel]), 1)[0])
                      for k in ("pointwise_pressure", "pointwise_ghost")]
            out.append((beta, c0, orders[0], orders[1], len(sel)))
    return out


def plot_convergence(rows, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, c0 in zip(axes, sorted({x["c0_ms"] for x in rows})):
        for beta in sorted({x["deadrise_deg"] for x in rows}):
            sel = sorted((x for x in rows if x["deadrise_deg"] == beta and x["c0_ms"] == c0),
                         key=lambda y: y["h0_m"])
            if not sel:
                continue
            h = [1e3 * x["h0_m"] for x in sel]
            line, = ax.loglog(h, [x["pointwise_pressure"] for x in sel], "o-", label=f"{beta:g}°")
            ax.loglog(h, [x["pointwise_ghost"] for x in sel], "x--", color=line.get_color())
        ax.set_title(f"c0 = {c0:g} m/s (o pressure, x ghost estimate)")
        ax.set_xlabel("h0 [mm]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("pointwise force error, 3–6 ms")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_model(rows, model, path, peak_points=None):
    """The models against the runs they were fitted to; `peak_points` (mach, delta/h0, error)
    of the peak study, when the peak model comes from it."""
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.5))
    mach = np.array([x["mach"] for x in rows])
    meas = measured_errors(rows)
    for ax, name in zip(axes, ("force", "ghost", "peak")):
        r = np.array([x[model[name]["resolution"]] for x in rows])
        m, measured = mach, meas[name]
        if name == "peak" and peak_points is not None:
            m, r, measured = (np.array(v) for v in zip(*peak_points))
        pred = model_at(model[name], m, r)
        ax.loglog(pred, measured, "o")
        lim = [1e-3, 1.0]
        ax.loglog(lim, lim, "k-", lw=0.8)
        ax.loglog(lim, [2 * v for v in lim], "k:", lw=0.8)
        ax.loglog(lim, [v / 2 for v in lim], "k:", lw=0.8)
        ax.set_xlabel("model")
        ax.set_ylabel("measured")
        ax.set_title(f"{name} error (dotted: factor 2)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def cpp_snippet(model):
    """The body of measuredAccuracyMap() (apps/run/AccuracyMap.cpp) for `model`."""
    lines = ["  // measuredAccuracyMap() body, from tools/accuracy_map.py:"]
    kind = {"penetration_over_h0": "Resolution::Penetration", "jet_root_over_h0": "Resolution::JetRoot"}
    for name in ("force", "ghost", "peak"):
        c = model[name]
        lines.append(f"  map.{name} = {{{kind[c['resolution']]}, {c['k0']:.7g}, {c['k_mach']:.7g}, "
                     f"{c['k_res']:.7g}, {c['k_cross']:.7g}, {c['rms_log']:.7g}}};")
    rng = model["range"]
    for key in ("mach", "penetration_over_h0", "jet_root_over_h0"):
        lines.append(f"  map.{key}_range = {{{rng[key][0]:.7g}, {rng[key][1]:.7g}}};")
    peak = model.get("peak_range", {"mach": rng["mach"],
                                    "jet_root_over_h0": rng["jet_root_over_h0"]})
    for key in ("mach", "jet_root_over_h0"):
        lines.append(f"  map.peak_{key}_range = {{{peak[key][0]:.7g}, {peak[key][1]:.7g}}};")
    return "\n".join(lines)


def replace_section(doc, text):
    body = doc.read_text()
    if MARK_BEGIN not in body or MARK_END not in body:
        fail(f"{doc}: no {MARK_BEGIN} ... {MARK_END} section")
    head, rest = body.split(MARK_BEGIN, 1)
    _, tail = rest.split(MARK_END, 1)
    doc.write_text(head + MARK_BEGIN + "\n" + text + MARK_END + tail)


def read_map_csv(path):
    """The rows of an accuracy_map.csv written by write_csv (numbers as floats)."""
    if not path.is_file():
        fail(f"{path}: no accuracy_map.csv")
    counts = ("particles", "steps")  # integers in map_rows
    with path.open() as f:
        return [{k: (int(float(v)) if k in counts else float(v)) if k in FIELDS else v
                 for k, v in r.items()} for r in csv.DictReader(f)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("study", type=Path, nargs="?")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--doc", type=Path)
    ap.add_argument("--peak-study", type=Path, nargs="+",
                    help="peak_study.csv files: fit the peak model to them instead of the map's "
                         "peaks")
    ap.add_argument("--refit-peak", action="store_true",
                    help="without STUDY_DIR: refit only the peak model of OUT/error_model.json "
                         "to --peak-study, and redraw OUT/model.png from OUT/accuracy_map.csv")
    args = ap.parse_args()
    if (args.study is None) != args.refit_peak or (args.refit_peak and not args.peak_study):
        fail("give STUDY_DIR, or --refit-peak with --peak-study")
    if args.refit_peak:
        rows = read_map_csv(args.out / "accuracy_map.csv")
        model = json.loads((args.out / "error_model.json").read_text())
    else:
        rows = map_rows(args.study)
        model = model_json(rows)
    peak_points = None
    if args.peak_study:
        model["peak"], model["peak_range"] = peak_study_model(args.peak_study)
        peak_points = [(float(x["mach"]), float(x["jet_root_over_h0"]),
                        abs(float(x["cp_mean_profile_err"])))
                       for x in peak_study_rows(args.peak_study)]
    args.out.mkdir(parents=True, exist_ok=True)
    if not args.refit_peak:
        (args.out / "study.csv").write_text((args.study / "study.csv").read_text())
        write_csv(rows, args.out / "accuracy_map.csv")
        plot_convergence(rows, args.out / "convergence.png")
    (args.out / "error_model.json").write_text(json.dumps(model, indent=2) + "\n")
    plot_model(rows, model, args.out / "model.png", peak_points)
    if args.doc:
        replace_section(args.doc, markdown(rows, model))
    print(markdown(rows, model))
    print(cpp_snippet(model))


if __name__ == "__main__":
    main()
