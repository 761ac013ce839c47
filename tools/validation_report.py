#!/usr/bin/env python3
"""Validation report of slamsph studies: accuracy against cost, order of convergence, single runs.

    python3 tools/validation_report.py --studies DIR [DIR ...] --out docs/validation/report
        [--runs NAME=RUN_DIR ...] [--error mean|mean_rel|mean_abs] [--ratio-tol 0.03] [--times
        0.00435 0.0158 0.0202] [--run-reference auto|zhao|similarity|none] [--field-window ...]

Each DIR is a `slamsph study` output folder (docs/study-format.md). OUT/report.md: per study a
table of the runs (varied keys, cost, errors from metrics.json), a Pareto PNG of the main |error|
against wall time with its knee and, for a grid over fluid.h0_m, the observed order of convergence
(table, log-log PNG); per --runs NAME=RUN_DIR the plots of tools/plot_bodies.py (subprocess, into
OUT/runs/NAME/) and pressure plots (tools/plot_fields.py) nearest the --times after contact.
DEFINITIONS below (also in the report) defines the numbers. Exit status 2 on a missing or
malformed study.csv or run folder.
"""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TOOLS = Path(__file__).resolve().parent
sys.path.insert(0, str(TOOLS))
import plot_fields  # noqa: E402

EXIT_USAGE = 2
H0_KEY = "fluid.h0_m"
KNEE_FACTOR = 4.0  # wall-time factor per halving of the error beyond which the front has its knee
PAPER_TIMES_S = (0.00435, 0.0158, 0.0202)  # Oger et al. 2006 §4 pressure instants after contact
FIELD_WINDOW = (-0.5, 0.5, -0.4, 0.3)  # particles plotted around the wedge [m]
WINDOWS = {"zhao": (0.003, 0.015), "similarity": (0.003, 0.012), "none": (0.003, 0.015)}
PRIMARY_REF = {"zhao": "ZFA", "similarity": "similarity", "none": "drop model"}
STATS = {"mean": "rel_error_of_mean", "mean_rel": "mean_rel_error",
         "mean_abs": "mean_abs_rel_error"}
REQUIRED = ("index", "status", "particles", "steps", "wall_s", "particle_steps_per_s")
SIMILARITY_CSV = TOOLS.parent / "docs" / "validation" / "reference" / "similarity_wedge30.csv"
DEFINITIONS = """## Definitions

* Errors are those of each run's `plots/metrics.json` (tools/plot_bodies.py) over the window of \
the metrics command (s after first contact). Fy is the pressure-integrated vertical force per \
metre, Fy_ghost the ghost-exchange one; *mean rel* = mean((F − R)/R), *err of mean* = mean F / \
mean R − 1, R the reference: ZFA's nonlinear 2-D force / 0.2 m (`--reference zhao`) or \
{cv:g} ρV³t (`similarity`; there the err of mean is the *Cv err*, mean Cv / {cv:g} − 1). \
*Cp_max err* = peak_Cp (3-point mean of the hull pressure at the profile instant) / {cp:g} − 1; \
*Fy/Fy_ghost − 1* compares the means of the two force estimates.
* Main error (Pareto, knee, orders): `{stat}` of Fy against the primary reference \
(`--error {error}`); its absolute value is plotted. Only completed runs count.
* Pareto front: the runs that no other run beats in both wall time and |error|.
* Knee rule: along the front by increasing wall time, the step from run 1 to the next run 2 \
costs (W₂/W₁)^(ln 2 / ln(E₁/E₂)) in wall time per halving of the error (a power law between the \
two). The knee is the first run past which this exceeds {knee:g}×, else the front's last run.
* Order of convergence (grid key `fluid.h0_m`, per group of the other grid keys): the \
least-squares slope of ln|E| against ln h0 over the levels (E the main error). Richardson, for \
three consecutive levels h1 > h2 > h3 with a constant ratio r (h1/h2, h2/h3 within {tol:g} %, \
r their geometric mean): p = ln(|f1 − f2|/|f2 − f3|)/ln r on the mean force f = mean F / mean R \
(R's mean cancels), extrapolated error f3 + (f3 − f2)/(r^p − 1) − 1.
"""


class StudyError(Exception):
    """A missing or malformed input (reported to the user, exit status 2)."""


def rel(path, base=None):
    """`path` relative to `base` (for links), else to the current directory when below it."""
    p = Path(path).resolve()
    if base is not None:
        return os.path.relpath(p, Path(base).resolve())
    return str(p.relative_to(Path.cwd())) if p.is_relative_to(Path.cwd()) else str(p)


def num(v, spec="%"):
    """A number formatted with `spec` ('%': a fraction as a signed percentage), '—' for None."""
    return "—" if v is None else f"{100.0 * v:+.2f} %" if spec == "%" else format(v, spec)


def load_json(path):
    """The JSON file `path`, a StudyError naming it when it is malformed."""
    try:
        return json.loads(Path(path).read_text())
    except json.JSONDecodeError as err:
        raise StudyError(f"{path}: malformed JSON: {err}") from err


def read_labels(folder, rows, study_json):
    """(reference kind, [(quantity, reference label)] by error index) of a study's runs."""
    for row in rows:
        path = folder / row["folder"] / "plots" / "metrics.json"
        if row["folder"] and path.is_file():
            m = load_json(path)
            return m.get("reference", "none"), [(e["quantity"], e["reference"])
                                                for e in m.get("errors", [])]
    argv = study_json.get("metrics") or []  # no metrics.json: study.json's metrics command
    kind = argv[argv.index("--reference") + 1] if "--reference" in argv[:-1] else "similarity"
    if kind == "zhao":  # tools/plot_bodies.py's order: estimates x references
        return kind, [(q, r) for q in ("Fy", "Fy_ghost") for r in ("ZFA", "measured")]
    return kind, [(q, PRIMARY_REF[kind]) for q in ("Fy", "Fy_ghost")]


def read_study(folder):
    """A study folder as a dict: name, rows (values, status, numbers, run folder), labels."""
    folder = Path(folder)
    path = folder / "study.csv"
    if not path.is_file():
        raise StudyError(f"missing {path} (run `build/bin/slamsph study STUDY.toml` first)")
    with path.open(newline="") as f:
        table = list(csv.reader(f))
    header = [h.strip() for h in table[0]] if table else []
    missing = [c for c in REQUIRED if c not in header]
    if missing or header[0] != "index" or header.index("status") < 2:
        raise StudyError(f"{path}: malformed study.csv: expected the columns index, the grid keys, "
                         f"status, ... (docs/study-format.md); missing: {', '.join(missing)}")
    at = header.index("status")
    study_json = load_json(folder / "study.json") if (folder / "study.json").is_file() else {}
    folders = {v["index"]: v["folder"] for v in study_json.get("variants", [])}
    rows = []
    for n, cells in enumerate(table[1:], start=2):
        if len(cells) != len(header):
            raise StudyError(f"{path}:{n}: malformed study.csv: {len(cells)} cells, "
                             f"the header has {len(header)}")
        try:
            index = int(cells[0])
            nums = {h: float(c) if c.strip() else None for h, c in zip(header[at + 1:],
                                                                        cells[at + 1:])}
        except ValueError as err:
            raise StudyError(f"{path}:{n}: malformed study.csv: {err}") from err
        rows.append({"index": index, "values": dict(zip(header[1:at], cells[1:at])),
                     "status": cells[at].strip(), "num": nums,
                     "folder": folders.get(index, "")})
    kind, labels = read_labels(folder, rows, study_json)
    return {"name": study_json.get("name") or folder.name, "dir": folder, "rows": rows,
            "grid_keys": header[1:at], "json": study_json, "kind": kind, "labels": labels}


def row_errors(row, study, stat, ref):
    """Set row['cols'] (report columns), row['error'] (main error) and row['force'] (mean F/R)."""
    nums, labels, kind = row["num"], study["labels"], study["kind"]

    def err(quantity, prefix, key):
        i = next((i for i, (q, r) in enumerate(labels) if q == quantity and r.startswith(prefix)),
                 None)
        return None if i is None else nums.get(f"errors.{i}.{key}")

    prim, both, cols = PRIMARY_REF[kind], ("Fy", "Fy_ghost"), {}
    of_mean = {q: err(q, prim, "rel_error_of_mean") for q in both}
    if kind == "zhao":
        cols.update({f"{q} vs ZFA, mean rel": err(q, "ZFA", "mean_rel_error") for q in both})
        cols.update({f"{q} vs ZFA, err of mean": of_mean[q] for q in both})
        cols["Fy vs measured, err of mean"] = err("Fy", "measured", "rel_error_of_mean")
    elif kind == "similarity":
        cv = {q: nums.get(f"mean_Cv_{q}") for q in both}
        cols["mean Cv (Fy)"] = cv["Fy"]
        cols.update({f"Cv err {q}": None if cv[q] is None else cv[q] / ref[0] - 1 for q in both})
        i = 0
        while nums.get(f"profiles.{i}.t_s") is not None:
            peak = nums.get(f"profiles.{i}.peak_Cp")
            cols[f"Cp_max err @ {nums[f'profiles.{i}.t_s'] * 1e3:g} ms"] = (
                None if peak is None else peak / ref[1] - 1)
            i += 1
    else:
        cols.update({f"{q} vs {prim}, err of mean": of_mean[q] for q in both})
    for key in sorted(k for k in nums if k.startswith("sensors.") and
                      k.endswith(".rel_error_of_mean")):
        cols[f"{key.split('.')[1]} vs Wagner, err of mean"] = nums[key]
    a, b = of_mean["Fy"], of_mean["Fy_ghost"]
    cols["Fy/Fy_ghost − 1"] = None if a is None or b is None else (1 + a) / (1 + b) - 1
    row["cols"] = cols
    row["error"] = {q: err(q, prim, STATS[stat]) for q in both}
    row["force"] = {q: None if v is None else 1.0 + v for q, v in of_mean.items()}


def front_and_knee(points):
    """(non-dominated point indices by increasing cost, wall-time factor per halving of the error
    of each step along them, position of the knee in them) of (cost, error) points."""
    front, best = [], math.inf
    for i in sorted(range(len(points)), key=lambda i: points[i]):
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    def factor(w1, e1, w2, e2):
        # (w2/w1)^(log 2 / log(e1/e2)) in log space: a gain within round-off (runs that agree to
        # many digits) makes it overflow, and means that halving the error costs without bound.
        if w1 <= 0:
            return math.inf
        if e2 <= 0:
            return 1.0
        if e1 / e2 <= 1.0:
            return math.inf
        log_f = math.log(w2 / w1) * math.log(2.0) / math.log(e1 / e2)
        return math.inf if log_f > 700.0 else math.exp(log_f)

    factors = [factor(w1, e1, w2, e2)
               for (w1, e1), (w2, e2) in zip([points[i] for i in front],
                                             [points[i] for i in front[1:]])]
    return front, factors, next((k for k, f in enumerate(factors) if f > KNEE_FACTOR),
                                len(factors))


def ls_order(hs, es):
    """Least-squares slope of ln|e| against ln h (None with < 2 levels or a zero error)."""
    ok = len(set(hs)) >= 2 and all(e != 0.0 for e in es)
    return float(np.polyfit(np.log(hs), np.log(np.abs(es)), 1)[0]) if ok else None


def richardson(levels, tol):
    """Three-level Richardson estimates on consecutive levels [(h, f)], coarse to fine."""
    out = []
    for (h1, f1), (h2, f2), (h3, f3) in zip(levels, levels[1:], levels[2:]):
        r12, r23 = h1 / h2, h2 / h3
        item = {"h": [h1, h2, h3], "r": [r12, r23], "p": None, "f_extrapolated": None}
        if abs(r12 / r23 - 1.0) > tol:
            item["note"] = f"ratio not constant: h1/h2 = {r12:.4g}, h2/h3 = {r23:.4g}"
        elif (f1 - f2) * (f2 - f3) <= 0.0:
            item["note"] = "differences change sign or vanish: not monotone"
        else:
            r = math.sqrt(r12 * r23)
            p = math.log(abs(f1 - f2) / abs(f2 - f3)) / math.log(r)
            item.update(p=p, f_extrapolated=f3 + (f3 - f2) / (r**p - 1.0), note=f"r = {r:.4g}")
        out.append(item)
    return out


def convergence(study, tol):
    """Per group of the other grid keys: the h0 levels, least-squares orders, Richardson."""
    others, groups, out = [k for k in study["grid_keys"] if k != H0_KEY], {}, []
    for row in study["ok"]:
        groups.setdefault(tuple((k, row["values"][k]) for k in others), []).append(row)
    for key, rows in groups.items():
        rows.sort(key=lambda r: -float(r["values"][H0_KEY]))
        item = {"group": ", ".join(f"{k}={v}" for k, v in key) or "all runs",
                "indices": [r["index"] for r in rows], "quantities": {}}
        for q in ("Fy", "Fy_ghost"):
            use = [r for r in rows if r["error"][q] is not None]
            es, hs = [r["error"][q] for r in use], [float(r["values"][H0_KEY]) for r in use]
            fs = [(h, r["force"][q]) for h, r in zip(hs, use) if r["force"][q] is not None]
            item["quantities"][q] = {"h0": hs, "errors": es, "ls_order": ls_order(hs, es),
                                     "sign_change": len({e > 0 for e in es if e != 0}) > 1,
                                     "richardson": richardson(fs, tol)}
        out.append(item)
    return out


def run_label(row, keys):
    """The varied value(s) of a run, for plot labels."""
    if len(keys) == 1:
        return row["values"][keys[0]]
    return ", ".join(f"{k.split('.')[-1]}={row['values'][k]}" for k in keys)


def finish(fig, ax, png, labels):
    """Label, log-scale (when all data are positive), save and close a figure."""
    if all(x > 0 and y > 0 for line in ax.get_lines() for x, y in line.get_xydata()):
        ax.set(xscale="log", yscale="log")
    ax.set(xlabel=labels[0], ylabel=labels[1], title=labels[2])
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def plot_pareto(study, png):
    """Pareto PNG: |main error| against wall time, the front joined, the knee marked."""
    pts = [(r["num"]["wall_s"], abs(r["error"]["Fy"])) for r in study["pts"]]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(*zip(*pts), "o", color="0.6", label="runs")
    ax.plot(*zip(*[pts[i] for i in study["front"]]), "o-", color="C0", label="Pareto front")
    k = study["knee"]
    ax.plot([pts[k][0]], [pts[k][1]], "*", ms=16, color="C3",
            label=f"knee (next halving > {KNEE_FACTOR:g}x the wall time)")
    for p, row in zip(pts, study["pts"]):
        ax.annotate(run_label(row, study["grid_keys"]), p, textcoords="offset points",
                    xytext=(5, 5), fontsize=8)
    finish(fig, ax, png, ("wall time [s]", f"|{study['error_name']}|",
                          f"study {study['name']}: accuracy against cost"))


def plot_convergence(study, png):
    """Log-log PNG of |main error| against h0 per quantity and group, with the fitted orders."""
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for n, item in enumerate(study["convergence"]):
        for q, style in (("Fy", "o-"), ("Fy_ghost", "s--")):
            c, p = item["quantities"][q], item["quantities"][q]["ls_order"]
            tag = q + ("" if len(study["convergence"]) == 1 else f" ({item['group']})")
            if c["h0"]:
                ax.plot(c["h0"], [abs(e) for e in c["errors"]], style, color=f"C{n}",
                        label=tag + ("" if p is None else f": order {p:.2f}"))
    finish(fig, ax, png, ("h0 [m]", f"|{study['error_name']}|",
                          f"study {study['name']}: observed order of convergence"))


def analyse(study, args, ref):
    """Errors, Pareto front, knee and convergence of one study (added to its dict)."""
    for row in study["rows"]:
        row_errors(row, study, args.error, ref)
    study["error_name"] = f"Fy vs {PRIMARY_REF[study['kind']]}, {STATS[args.error]}"
    study["ok"] = [r for r in study["rows"] if r["status"] == "completed"]
    study["pts"] = [r for r in study["ok"]
                    if r["num"].get("wall_s") is not None and r["error"]["Fy"] is not None]
    points = [(r["num"]["wall_s"], abs(r["error"]["Fy"])) for r in study["pts"]]
    study["front"], study["factors"], at = front_and_knee(points)
    study["knee"] = study["front"][at] if points else None
    study["past_knee"] = at < len(study["factors"])  # a step past the knee costs > KNEE_FACTOR
    study["convergence"] = (convergence(study, args.ratio_tol)
                            if H0_KEY in study["grid_keys"] else None)


def study_source(study):
    """Markdown lines naming the folder, study file and commands a study section comes from."""
    sj = study["json"]
    out = [f"Source: `{rel(study['dir'] / 'study.csv')}` and the run folders "
           f"`{rel(study['dir'])}/runs/*` (column *run folder*).",
           f"Made by `build/bin/slamsph study {rel(sj['study_file'])}` (case "
           f"`{rel(sj.get('case', '?'))}`); metrics command per run: "
           f"`{' '.join(sj.get('metrics') or [])}`." if sj.get("study_file") else
           "No study.json: the study file and commands are not recorded."]
    out += [f"[{t}]: " + ", ".join(f"`{k}` = {json.dumps(v)}" for k, v in sj[t].items()) + "."
            for t in ("set", "grid") if sj.get(t)]
    return out


def study_table(study):
    """Markdown table of a study's rows."""
    names = list(dict.fromkeys(c for row in study["rows"] for c in row["cols"]))
    head = (["index", "run folder"] + study["grid_keys"] +
            ["status", "particles", "steps", "wall s", "particle-steps/s"] + names)
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in study["rows"]:
        n = row["num"]
        cells = ([str(row["index"]), f"`{row['folder'] or '—'}`"] +
                 [row["values"][k] for k in study["grid_keys"]] +
                 [row["status"], num(n.get("particles"), ".0f"), num(n.get("steps"), ".0f"),
                  num(n.get("wall_s"), ".1f"), num(n.get("particle_steps_per_s"), ".3g")] +
                 [num(row["cols"].get(c), ".2f") if c.startswith("mean Cv")
                  else num(row["cols"].get(c)) for c in names])
        out.append("| " + " | ".join(cells) + " |")
    return out


def pareto_lines(study):
    """Markdown lines on the front and the knee."""
    rows, keys = study["pts"], study["grid_keys"]
    if not rows:
        return ["No completed run with a wall time and an error: no Pareto front."]
    lab = [f"{rows[i]['index']} ({run_label(rows[i], keys)})" for i in study["front"]]
    out = [f"Pareto front (run index and varied value, by increasing wall time): {', '.join(lab)}."]
    if study["factors"]:
        out.append("Wall-time factor per halving of the error along the front: " + ", ".join(
            f"{a} → {b}: " + (f"{f:.3g}×" if f < 1e3 else "> 1000×")
            for a, b, f in zip(lab, lab[1:], study["factors"])) + ".")
    k = rows[study["knee"]]
    out.append(f"Knee: run {k['index']} (`{k['folder']}`, {run_label(k, keys)}, "
               f"{k['num']['wall_s']:.1f} s, |error| {100 * abs(k['error']['Fy']):.2f} %)" +
               (f"; past it, halving the error costs more than {KNEE_FACTOR:g}× the wall time."
                if study["past_knee"] else f": no step of the front costs more than "
                f"{KNEE_FACTOR:g}× per halving, so it is the most accurate run of the front."))
    return out


def convergence_lines(study):
    """Markdown table of the observed orders."""
    out = ["| group | quantity | h0 [mm] (run indices) | least-squares order | Richardson p "
           "(mean force) | extrapolated err of mean |", "|---|---|---|---|---|---|"]
    for item in study["convergence"]:
        for q, c in item["quantities"].items():
            ls = (num(c["ls_order"], ".2f") + (" (errors change sign)" if c["sign_change"] else "")
                  + (" (two levels)" if len(c["h0"]) == 2 else ""))
            rich = "; ".join(num(x["p"], ".2f") + f" ({x['note']})" for x in c["richardson"])
            ext = "; ".join(num(x["f_extrapolated"] and x["f_extrapolated"] - 1)
                            for x in c["richardson"])
            out.append(f"| {item['group']} | {q} | {', '.join(f'{h * 1e3:g}' for h in c['h0'])} "
                       f"({', '.join(map(str, item['indices']))}) | {ls} | "
                       f"{rich or '— (needs 3 levels)'} | {ext or '—'} |")
    return out


def field_plots(run_dir, dest, t0, args):
    """Pressure plots at the snapshots nearest t0 + each of args.times; markdown lines."""
    try:
        done = plot_fields.plot_after_contact(run_dir, args.times, dest, t0, "p", args.field_window)
    except plot_fields.FieldsFileError as err:
        return [f"* no pressure fields: {err}"]
    return [line for t, name, ts, png, late in done for line in (
        f"* t = {t * 1e3:g} ms after contact: nearest snapshot `{name}`, run time "
        f"{ts * 1e3:.3f} ms = {(ts - t0) * 1e3:.3f} ms after contact (used instead, "
        f"{(ts - t0 - t) * 1e3:+.3f} ms)"
        + (" — the run's fields end before this instant" if late else ""), "",
        f"  ![p]({rel(png, args.out)})")]


def run_section(name, run_dir, args):
    """Markdown lines of one single run (plots into OUT/runs/NAME/)."""
    if not (run_dir / "case.toml").is_file():
        raise StudyError(f"--runs {name}: no case.toml in {run_dir} (not a run folder)")
    (dest := Path(args.out) / "runs" / name).mkdir(parents=True, exist_ok=True)
    kind, case = args.run_reference, tomllib.loads((run_dir / "case.toml").read_text())
    if kind == "auto":  # the run's own metrics.json's, else from the case
        body = (case.get("body") or [{}])[0]
        kind = ("zhao" if "zhao" in case.get("name", "") else "similarity"
                if body.get("mode") == "imposed" and "vy_ms" in body else "none")
        if (run_dir / "plots" / "metrics.json").is_file():
            kind = load_json(run_dir / "plots" / "metrics.json").get("reference", kind)
    cmd = [str(TOOLS / "plot_bodies.py"), str(run_dir), "--out", str(dest), "--reference", kind,
           "--window", *map(str, WINDOWS[kind])]
    proc = subprocess.run([sys.executable] + cmd, capture_output=True, text=True, check=False)
    info = load_json(run_dir / "run.json") if (run_dir / "run.json").is_file() else {}
    shown = " ".join(rel(c) if c.startswith("/") else c for c in cmd)
    lines = [f"## Run {name}", "", f"Run folder `{rel(run_dir)}` (resolved case "
             f"`{rel(run_dir / 'case.toml')}`, run.json): status {info.get('status', '?')}, "
             f"{info.get('particles', '?')} particles, {info.get('steps', '?')} steps, "
             f"{num(info.get('wall_s'), '.1f')} s wall on {info.get('threads', '?')} thread(s), "
             f"simulated to {num(info.get('simulated_time_s'), '.4g')} s.", "",
             f"Figures and metrics ({rel(dest / 'metrics.json')}): `/usr/bin/python3 {shown}` "
             f"(exit status {proc.returncode}; its error table over the window):",
             "", "```", proc.stdout.strip(), proc.stderr.strip(), "```", ""]
    metrics = {}
    if proc.returncode == 0 and (dest / "metrics.json").is_file():
        metrics = load_json(dest / "metrics.json")
        lines += [f"![{Path(p).stem}]({rel(p, args.out)})" for p in metrics["plots"]] + [""]
    t0 = metrics.get("t_contact_s", 0.0)
    lines += [f"Pressure (kPa) of `{rel(run_dir / 'fields.h5')}` (tools/plot_fields.py, particles "
              f"in x, y = {list(args.field_window)} m); first contact at run time {t0 * 1e3:g} ms:",
              ""] + field_plots(run_dir, dest, t0, args) + [""]
    return lines


def findings_section(path):
    """The hand-written comparison with the paper, appended as it is. Every bullet (a "- " line
    and its indented continuation) must cite the run or study that shows it: a path in
    backquotes that exists in the repository or under out/. A claim without its run is an error."""
    text = path.read_text()
    bullets, current = [], None  # [first line number, text]
    for n, line in enumerate(text.splitlines(), start=1):
        if line.startswith("- "):
            current = [n, line]
            bullets.append(current)
        elif current is not None and line.startswith("  ") and line.strip():
            current[1] += " " + line.strip()
        else:
            current = None
    for n, bullet in bullets:
        cited = [c for c in bullet.split("`")[1::2] if "/" in c and " " not in c.strip()]
        if not cited:
            raise StudyError(f"{path}:{n}: a finding cites no run (a path in backquotes)")
        for c in cited:
            if not (TOOLS.parent / c).exists():
                raise StudyError(f"{path}:{n}: cited path not found: {c}")
    return ["", f"Source: `{rel(path)}` (written by hand; each point cites its run).", "",
            text.rstrip(), ""]


def build_report(args):
    """Read the studies and runs, write OUT/report.md and the PNGs."""
    studies = [read_study(d) for d in args.studies]
    runs = [(n, Path(p)) for n, _, p in (spec.partition("=") for spec in args.runs)]
    for spec, (name, path) in zip(args.runs, runs):
        if "=" not in spec or not name or "/" in name or not path.is_dir():
            raise StudyError(f"--runs {spec}: expected NAME=RUN_DIR with an existing RUN_DIR")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    head, row = [ln.split(",") for ln in SIMILARITY_CSV.read_text().splitlines()
                 if ln[:1] != "#"][:2]
    ref = float(row[head.index("Cv")]), float(row[head.index("Cp_max")])  # Cv, Cp_max
    cmd = " ".join(["tools/validation_report.py"] + args.argv)
    folders = ", ".join(f"`{rel(s['dir'])}`" for s in studies)
    run_dirs = ", ".join(f"`{rel(p)}`" for _, p in runs)
    lines = ["# Validation report: accuracy against cost", "",
             f"Made by `/usr/bin/python3 {cmd}` from the study folders {folders}"
             + (f" and the runs {run_dirs}" if runs else "") + ".", "",
             DEFINITIONS.format(cv=ref[0], cp=ref[1], stat=STATS[args.error], error=args.error,
                                knee=KNEE_FACTOR, tol=100 * args.ratio_tol)]
    tags = set()
    for n, study in enumerate(studies):
        analyse(study, args, ref)
        tag = study["name"] if study["name"] not in tags else f"{study['name']}_{n}"
        shutil.copyfile(study["dir"] / "study.csv", out / f"{tag}_study.csv")
        lines += [f"## Study {study['name']}", ""] + study_source(study) + [""]
        lines += [f"A copy of its study.csv: `{tag}_study.csv`.", ""]
        lines += study_table(study) + [""]
        if study["pts"]:
            plot_pareto(study, out / f"{tag}_pareto.png")
            lines += [f"![Pareto]({tag}_pareto.png)", ""]
        lines += pareto_lines(study) + [""]
        if study["convergence"] is not None:
            lines += [f"Observed order of convergence in h0 (error: {study['error_name']}; the "
                      "runs of the table above):", ""] + convergence_lines(study) + [""]
            plot_convergence(study, out / f"{tag}_convergence.png")
            lines += [f"![convergence]({tag}_convergence.png)", ""]
        tags.add(tag)
    for name, path in runs:
        lines += run_section(name, path, args)
    if args.findings:
        lines += findings_section(Path(args.findings))
    (out / "report.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'report.md'} ({len(studies)} studies, {len(runs)} runs)")
    return 0


def parse_args(argv):
    """Command-line options."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--studies", nargs="+", required=True, metavar="DIR",
                   help="study output folders (study.csv, study.json, runs/)")
    p.add_argument("--out", required=True, help="report folder (report.md and PNGs)")
    p.add_argument("--runs", nargs="+", default=[], metavar="NAME=RUN_DIR",
                   help="single runs to add a section for (figures, pressure fields)")
    p.add_argument("--findings", default="", metavar="FILE",
                   help="Markdown comparison with the paper to append; every bullet cites a run")
    p.add_argument("--error", choices=sorted(STATS), default="mean",
                   help="main error: error of the mean force (default), mean rel or mean |rel|")
    p.add_argument("--ratio-tol", type=float, default=0.03,
                   help="relative tolerance of a constant refinement ratio (default 0.03)")
    p.add_argument("--run-reference", choices=("auto", "zhao", "similarity", "none"),
                   default="auto", help="plot_bodies.py --reference for --runs (default auto)")
    p.add_argument("--times", type=float, nargs="+", default=list(PAPER_TIMES_S),
                   help="pressure-plot instants after first contact [s] (default the paper's)")
    p.add_argument("--field-window", type=float, nargs=4, default=list(FIELD_WINDOW),
                   metavar=("XMIN", "XMAX", "YMIN", "YMAX"), help="particle plot box [m]")
    return p.parse_args(argv)


def main(argv=None):
    """Entry point; exit status 2 on bad input."""
    args = parse_args(sys.argv[1:] if argv is None else argv)
    args.argv = sys.argv[1:] if argv is None else list(argv)
    try:
        return build_report(args)
    except (StudyError, OSError, json.JSONDecodeError, tomllib.TOMLDecodeError) as err:
        print(f"validation_report.py: error: {err}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
