#!/usr/bin/env python3
"""The hull's pressure peak of a constant-velocity wedge run instant by instant, and averaged.

    python3 tools/peak_series.py RUN [--window T0 T1]
    python3 tools/peak_series.py --study STUDY [--csv PATH]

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

The window is the second half of the run unless given. With --study, one row per completed run
of a study folder (its scene, ċ/c0, the jet-root thickness δ = ¼·V·t·tan β at the window's end
over h0, and both averages with their errors) goes to PATH, by default
docs/validation/deadrise/peak_study.csv, from which tools/accuracy_map.py fits the advisor's
peak-pressure model.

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
    constant speed: its value at wagner.peak_abscissa, the same at every instant."""
    beta, v, rho = math.radians(beta_deg), 1.0, 1.0
    c = wagner.wetted_half_width(v * 1.0, beta)
    cdot = wagner.wetted_half_width_rate(v, beta)
    x = wagner.peak_abscissa(v, 0.0, c, cdot, rho)
    return float(wagner.generalised_pressure(np.array([x]), v, 0.0, c, cdot, rho)[0]
                 / (0.5 * rho * v * v))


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


def face_profiles(csv_path, beta, v, t, h0, half_breadth, window_h0=accuracy_map.PEAK_WINDOW_H0):
    """[(zeta, cp)] of both bottom faces of one profile: the running mean over window_h0·h0 (2,
    as the map; 0: the sensors' own readings)."""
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
        half = 0.5 * window_h0 * h0
        mean = np.array([p[np.abs(s - sk) <= half].mean() for sk in s]) if half > 0.0 else p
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


def sensor_attenuation(beta_deg, v, times, h0, width, window_h0=accuracy_map.PEAK_WINDOW_H0):
    """How much the measurement itself moves a peak: the generalised Wagner pressure (tools/
    wagner.py, independent of SPH) at the given instants, averaged along the hull over a sensor
    of `width` [m] and then over the running mean of window_h0·h0, through mean_profile_peak as
    the runs are. Returns (that peak over the point peak less one, the shift of its height in
    z/(V t)), e.g. (-0.04, -0.014). The generalised Wagner peak is as narrow as the similarity
    solution's (both about δ wide) and as near the spray root, so this bounds the share of a
    run's error that comes from its sensor's width rather than its flow: a run's profile, already
    smoothed over its kernel, loses less to the same average."""
    beta = math.radians(beta_deg)
    point, filtered = [], []
    for t in times:
        c = wagner.wetted_half_width(v * t, beta)
        cdot = wagner.wetted_half_width_rate(v, beta)
        ds = min(width, window_h0 * h0 if window_h0 > 0.0 else width) / 40.0
        s = np.arange(0.5 * ds, c / math.cos(beta), ds)
        p = wagner.generalised_pressure(s * math.cos(beta), v, 0.0, c, cdot)
        zeta = (s * math.sin(beta) - v * t) / (v * t)
        scale = 0.5 * accuracy_map.RHO * v * v
        point.append((zeta, p / scale))
        for length in (width, window_h0 * h0):
            n = int(round(length / ds))
            if n > 1:
                p = np.convolve(p, np.ones(n) / n, mode="same")
        filtered.append((zeta, p / scale))
    (cp_f, eta_f), (cp_p, eta_p) = mean_profile_peak(filtered), mean_profile_peak(point)
    return cp_f / cp_p - 1.0, eta_f - eta_p


class RunError(Exception):
    """A run folder that cannot be summarised (missing or malformed input)."""


def summarise(run, window=None, window_h0=accuracy_map.PEAK_WINDOW_H0):
    """The peak of one run: its scene, the reference, every instant's peaks and both averages
    over `window` (T0, T1) [s], by default the second half of the run (end_s/2 to end_s), of the
    profiles' running mean over window_h0·h0 along the face."""
    try:
        case = run_outputs.read_case(run)
    except run_outputs.InputError as err:
        raise RunError(str(err)) from err
    try:
        body = case["body"][0]
        beta_deg = float(body["hull"]["deadrise_deg"])
        half_breadth = float(body["hull"]["half_breadth_m"])
        v = -float(body["vy_ms"])
        h0 = float(case["fluid"]["h0_m"])
        c0 = float(case["fluid"]["c0_ms"]) if "c0_ms" in case["fluid"] else math.nan
        end = float(case["time"]["end_s"]) if "end_s" in case.get("time", {}) else math.nan
        width = float(case.get("output", {}).get("profile_width_m", 0.004))
    except (KeyError, IndexError, TypeError, ValueError) as err:
        raise RunError(f"{run}/case.toml is not a wedge at constant velocity: {err}") from err
    if window is None:
        if not math.isfinite(end):
            raise RunError(f"{run}/case.toml has no time.end_s: give --window")
        window = (0.5 * end, end)
    table = accuracy_map.similarity_table()
    cp_ref, eta_ref, _ = table.get(beta_deg, (None, None, None))
    source = "similarity"
    if cp_ref is None or eta_ref is None:
        derived = derived_peak(beta_deg, table)
        if derived is not None:
            cp_ref, eta_ref = (round(x, 4) for x in derived)
            source = "similarity, interpolated between the table's angles (derived_peak)"
    profiles, instants = [], []
    for path in sorted((Path(run) / "profiles").glob("*.csv")):
        t = float(path.stem)
        if t < window[0] - 1e-9 or t > window[1] + 1e-9:
            continue
        faces = face_profiles(path, math.radians(beta_deg), v, t, h0, half_breadth, window_h0)
        tops = [int(np.argmax(cp)) for _, cp in faces]
        instants.append((t, [(float(cp[i]), float(zeta[i])) for (zeta, cp), i in zip(faces, tops)]))
        profiles.extend(faces)
    peaks = [p for _, faces in instants for p in faces]
    if not peaks:
        raise RunError(f"{run}/profiles has no wet profile in the window")
    beta = math.radians(beta_deg)
    cps = np.array([p[0] for p in peaks])
    return {"run": str(run), "beta_deg": beta_deg, "h0": h0, "v": v, "c0": c0, "window": window,
            "source": source, "cp_ref": cp_ref, "eta_ref": eta_ref, "instants": instants,
            "mean_peaks": (float(cps.mean()), float(np.mean([p[1] for p in peaks]))),
            "scatter": float(cps.std() / cps.mean()), "mean_profile": mean_profile_peak(profiles),
            "sensor_attenuation": sensor_attenuation(beta_deg, v, [t for t, _ in instants], h0,
                                                     width, window_h0),
            "mach": 0.5 * math.pi * v / math.tan(beta) / c0,
            "jet_root_over_h0": 0.25 * v * window[1] * math.tan(beta) / h0}


def versus(cp, eta, cp_ref, eta_ref):
    """Cp and eta, with their errors where there is a reference."""
    if cp_ref is None:
        return f"Cp {cp:.2f} at eta {eta:+.3f}"
    return f"Cp {cp:.2f} ({cp / cp_ref - 1:+.1%}) at eta {eta:+.3f} ({eta - eta_ref:+.3f})"


def print_run(r):
    print(f"{r['run']}: deadrise {r['beta_deg']:g}°, h0 = {r['h0'] * 1e3:g} mm, V = {r['v']:g} "
          f"m/s; {r['source']} Cp_max = {r['cp_ref']}, eta_max = {r['eta_ref']}")
    for t, faces in r["instants"]:
        cells = [f"Cp {cp:7.2f} at {zeta:+.3f}" for cp, zeta in faces]
        print(f"  t = {t * 1e3:5.2f} ms  " + "   ".join(cells))
    n = sum(len(faces) for _, faces in r["instants"])
    print(f"mean of the instants' peaks ({n}): " + versus(*r["mean_peaks"], r["cp_ref"],
                                                           r["eta_ref"])
          + f"; their scatter (std / mean) {r['scatter']:.1%}")
    print("peak of the mean profile: " + versus(*r["mean_profile"], r["cp_ref"], r["eta_ref"]))
    cp_att, eta_att = r["sensor_attenuation"]
    print(f"of which the sensor's width and the running mean (at most; on the generalised "
          f"Wagner pressure): Cp {cp_att:+.1%}, eta {eta_att:+.3f}")


STUDY_COLUMNS = ["deadrise_deg", "h0_m", "c0_ms", "window_start_s", "window_end_s", "mach",
                 "jet_root_over_h0", "peaks", "cp_ref", "eta_ref", "cp_mean_profile",
                 "cp_mean_profile_err", "eta_mean_profile", "eta_mean_profile_err",
                 "cp_mean_peaks", "cp_mean_peaks_err", "eta_mean_peaks", "eta_mean_peaks_err",
                 "scatter", "cp_sensor_attenuation", "eta_sensor_shift"]


def study_row(r):
    """One row of peak_study.csv (errors empty without a reference)."""
    cp_p, eta_p = r["mean_profile"]
    cp_m, eta_m = r["mean_peaks"]
    ref = r["cp_ref"] is not None
    rel = (lambda x: x / r["cp_ref"] - 1.0) if ref else (lambda x: math.nan)
    off = (lambda x: x - r["eta_ref"]) if ref else (lambda x: math.nan)
    return [r["beta_deg"], r["h0"], r["c0"], r["window"][0], r["window"][1], r["mach"],
            r["jet_root_over_h0"], sum(len(f) for _, f in r["instants"]),
            r["cp_ref"] if ref else math.nan, r["eta_ref"] if ref else math.nan, cp_p, rel(cp_p),
            eta_p, off(eta_p), cp_m, rel(cp_m), eta_m, off(eta_m), r["scatter"],
            *r["sensor_attenuation"]]


def write_study(study, out_csv):
    """peak_study.csv of every completed run of a study folder (STUDY/runs/*), in grid order."""
    runs = sorted((Path(study) / "runs").iterdir(), key=lambda p: int(p.name.split("_")[0]))
    rows = []
    for run in runs:
        try:
            rows.append(study_row(summarise(run)))
        except RunError as err:
            print(f"peak_series: skipped: {err}", file=sys.stderr)
    if not rows:
        raise RunError(f"{study}/runs holds no run with profiles")
    text = ",".join(STUDY_COLUMNS) + "\n"
    text += "".join(",".join("" if isinstance(x, float) and math.isnan(x) else f"{x:.7g}"
                             for x in row) + "\n" for row in rows)
    Path(out_csv).write_text(text)
    return len(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", nargs="?")
    ap.add_argument("--window", nargs=2, type=float, default=None, metavar=("T0", "T1"),
                    help="default: the second half of the run")
    ap.add_argument("--running-mean-h0", type=float, default=accuracy_map.PEAK_WINDOW_H0,
                    help="running mean along the face, in h0 (default 2, the map's; 0: none)")
    ap.add_argument("--study", help="a study folder: write its runs' rows to --csv")
    ap.add_argument("--csv", default=str(accuracy_map.TOOLS.parent / "docs" / "validation" /
                                         "deadrise" / "peak_study.csv"))
    args = ap.parse_args()
    if (args.run is None) == (args.study is None):
        print("peak_series: give one RUN or --study STUDY", file=sys.stderr)
        return 2
    try:
        if args.study:
            n = write_study(args.study, args.csv)
            print(f"wrote {n} rows to {args.csv}")
        else:
            print_run(summarise(Path(args.run), args.window, args.running_mean_h0))
    except RunError as err:
        print(f"peak_series: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
