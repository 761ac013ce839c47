#!/usr/bin/env python3
"""A 30 deg wedge drop against Zhao, Faltinsen & Aarsnes (1996): plot_bodies.py --reference zhao.

    python3 tools/zhao_compare.py OUT_DIR [any other tools/plot_bodies.py option]

Forces against ZFA's nonlinear 2-D computation and the measured force (Fig. 15a, both divided by the
0.2 m measuring section), the velocity against the measured V(t) (Fig. 15b) and, for a free body,
the momentum-theory drop model; see tools/plot_bodies.py for the plots and metrics.json.

Then the point check, at the instants where ZFA's curve was read (t <= the end
of --window, 15 ms by default): the force averaged over +-0.25 ms (the SPH force carries an
acoustic ripple; the reference is a smooth line read by eye) against ZFA's nonlinear 2-D force,
within 10 % plus the reference's reading accuracy (+-250 N on the 0.2 m section, i.e.
+-1.25 kN/m, stated in the reference's header); and, as an independent check that does not
depend on that reading, against the momentum-theory force on the imposed V(t),
F = d(m_a V)/dt with m_a = C rho h^2 / 2 and C = 13.83 (tools/wagner.py, momentum_force).
Written to metrics.json as `zfa_points`, printed, and plotted in force_points.png.
"""

import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import plot_bodies  # noqa: E402
import run_outputs  # noqa: E402
import wagner  # noqa: E402

HALF_WINDOW_S = 0.25e-3  # +-0.25 ms: a 0.5 ms running mean, longer than the acoustic ripple
READING_N = 250.0  # ZFA Fig. 15a read by eye to +-250 N on the section (reference header)
REL_TOL = 0.10  # the force is held to 10 % + the reading of ZFA's curve


def point_check(out_dir, plot_dir, window_end):
    """The zfa_points record: per ZFA instant, the SPH means, ZFA, the model, and the verdict."""
    metrics_path = Path(plot_dir) / "metrics.json"
    metrics = json.loads(metrics_path.read_text())
    case = run_outputs.read_case(out_dir)
    body = run_outputs.body_config(case, metrics["body"])
    series = run_outputs.body_series(out_dir, body["name"])
    t = series["t"] - metrics["t_contact_s"]
    header, d = run_outputs.read_table(run_outputs.REFERENCE_DIR / run_outputs.ZHAO_FORCE_CSV)
    t_ref = d[:, 0]
    f_ref = d[:, header.index("F_nonlinear2D_N")] / run_outputs.ZHAO_SECTION_M
    reading = READING_N / run_outputs.ZHAO_SECTION_M
    history = wagner.VelocityHistory.from_csv(
        run_outputs.REFERENCE_DIR / run_outputs.ZHAO_VELOCITY_CSV)
    rho = case["fluid"]["rho0_kgm3"]
    points = []
    for tk, fk in zip(t_ref, f_ref):
        m = np.abs(t - tk) <= HALF_WINDOW_S
        if tk <= 0.0 or tk > window_end or t.max() < tk + HALF_WINDOW_S or not np.any(m):
            continue
        model = float(wagner.momentum_force(tk, history, rho)[0])
        row = {"t_s": float(tk), "F_zfa_Npm": float(fk), "F_model_Npm": model,
               "allowed_Npm": REL_TOL * fk + reading}
        for key in ("Fy", "Fy_ghost"):
            f = float(series[key][m].mean())
            row[f"{key}_Npm"] = f
            row[f"{key}_rel_zfa"] = f / fk - 1.0
            row[f"{key}_rel_model"] = f / model - 1.0
            row[f"{key}_within"] = bool(abs(f - fk) <= row["allowed_Npm"])
        points.append(row)
    record = {"half_window_s": HALF_WINDOW_S, "rel_tol": REL_TOL, "reading_Npm": reading,
              "points": points,
              "all_within": bool(points) and all(p["Fy_within"] and p["Fy_ghost_within"]
                                                 for p in points)}
    metrics["zfa_points"] = record
    metrics_path.write_text(json.dumps(metrics, indent=2) + "\n")
    return record, t, series, (t_ref, f_ref), history, rho


def plot_points(plot_dir, record, t, series, ref, history, rho):
    """force_points.png: 0.5 ms means, ZFA with its allowance, the momentum-theory force."""
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, style in (("Fy", "-"), ("Fy_ghost", "--")):
        ax.plot(t, run_outputs.smooth(t, series[key], 2 * HALF_WINDOW_S) / 1e3, style, lw=1,
                label=f"{key} (mean over 0.5 ms)")
    pts = record["points"]
    tk = np.array([p["t_s"] for p in pts])
    fk = np.array([p["F_zfa_Npm"] for p in pts])
    err = np.array([p["allowed_Npm"] for p in pts])
    ax.errorbar(tk, fk / 1e3, yerr=err / 1e3, fmt="o", ms=4, capsize=3, color="C2",
                label="ZFA nonlinear 2-D / 0.2 m, +-(10 % + reading)")
    ax.plot(ref[0], ref[1] / 1e3, ":", color="C2", lw=1)
    tm = np.linspace(0.0, max(t.max(), 1e-4), 400)
    ax.plot(tm, wagner.momentum_force(tm, history, rho) / 1e3, "k-.", lw=1,
            label="momentum theory, C = 13.83, imposed V(t)")
    ax.set_xlim(0.0, 1.1 * max(tk.max(), 1e-4) if tk.size else t.max())
    ax.set_xlabel("t since first contact [s]")
    ax.set_ylabel("vertical force [kN/m]")
    ax.set_title("force at ZFA's read instants")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(Path(plot_dir) / "force_points.png", dpi=120)
    plt.close(fig)


def main(argv=None):
    """Run plot_bodies with --reference zhao (a --reference given here is an error), then the
    point check (its verdict is printed and in metrics.json; the exit status is 0 either way)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if any(a == "--reference" or a.startswith("--reference=") for a in argv):
        print("error: zhao_compare.py sets --reference zhao itself", file=sys.stderr)
        return run_outputs.EXIT_USAGE
    status = plot_bodies.main(argv + ["--reference", "zhao"])
    if status != 0:
        return status
    args = plot_bodies.parse_args(argv + ["--reference", "zhao"])
    plot_dir = Path(args.out) if args.out else Path(args.out_dir) / "plots"
    record, t, series, ref, history, rho = point_check(args.out_dir, plot_dir, args.window[1])
    if not record["points"]:
        print("point check: no ZFA instant inside the run and the window")
        return 0
    plot_points(plot_dir, record, t, series, ref, history, rho)
    print(f"point check (0.5 ms means; allowed: 10 % + {record['reading_Npm'] / 1e3:g} kN/m "
          "reading):")
    print(f"{'t [ms]':>6s} {'ZFA':>7s} {'model':>7s} {'Fy':>7s} {'rel':>7s} {'Fy_gh':>7s} "
          f"{'rel':>7s} {'Fy/mdl':>7s} {'gh/mdl':>7s}  kN/m")
    for p in record["points"]:
        ok = "ok" if p["Fy_within"] and p["Fy_ghost_within"] else "OUTSIDE"
        print(f"{p['t_s'] * 1e3:6.1f} {p['F_zfa_Npm'] / 1e3:7.2f} {p['F_model_Npm'] / 1e3:7.2f} "
              f"{p['Fy_Npm'] / 1e3:7.2f} {p['Fy_rel_zfa']:+7.3f} {p['Fy_ghost_Npm'] / 1e3:7.2f} "
              f"{p['Fy_ghost_rel_zfa']:+7.3f} {p['Fy_rel_model']:+7.3f} "
              f"{p['Fy_ghost_rel_model']:+7.3f}  {ok}")
    print("point check: every instant within its allowance" if record["all_within"] else
          "point check: some instants outside their allowance")
    return 0


if __name__ == "__main__":
    sys.exit(main())
