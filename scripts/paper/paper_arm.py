#!/usr/bin/env python3
"""The paper-calibrated arm beside the datasheet arm and the paper (issue 11 item 6).

Runs, for each parameter set, the experiments of docs/results.md section 9 through `pamsim run` on
dist/rehab-ilc.ssp (plant + controller, robust ILC as the calibration ran it) with the controller on
Table 9's gains and learning rates AS PRINTED (axis 1 K_p 0.055, K_i 0.003), and writes a Markdown
section with the fitted and the held-out rows marked.

  paper_arm.py --pamsim BIN --data DIR --report OUT.md [--set NAME=FILE.ssv]... [--trials N]

A set named `datasheet` with FILE `-` runs the plant's own defaults. Fitted rows (examples/calibrate/
paper-arm.toml): Table 4 real arm, Table 10 trajectory 1 no load. Held out (never fitted): Table 10 with
load, trajectory 2 axis 1, the Cartesian error; and the qualitative claims (Fig. 14 over-learning at
L = 0.8, Fig. 15 LMS-PID better than PID, the optimum at trials 12-19, the load's effect).
"""
import argparse
import csv
import math
import os
import subprocess
import sys

import numpy as np

import pamcsv

AXES = (1, 2, 3, 4)
TABLE9_AXIS1 = ["--param", "controller.axis[1].kp=0.055", "--param", "controller.axis[1].ki=0.003"]
# The seeds of the calibration's experiments (examples/calibrate/paper-arm.toml).
SEEDS = ["--param", "plant.sensor_noise=true", "--param", "plant.noise_seed=7"]
GS = ["--algorithm", "gauss-seidel", "--no-progress"]
T_REHAB, T_SINE = 30.0, 15.15


def run(args, pamsim, system, out, params, stop, decimate=2):
    cmd = [pamsim, "run", system, *GS, "--decimate", str(decimate), "--stop-time", f"{stop:.2f}", *params, "--out", out]
    if args.verbose:
        print("  " + " ".join(cmd)[:200], file=sys.stderr)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"paper_arm.py: pamsim failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout}\n{r.stderr}")
    return pamcsv.Results(out)


def window_err_deg(res, axis, t0, t1):
    t = res.time
    sel = (t >= t0) & (t <= t1)
    e = np.degrees(res[f"controller.reference[{axis}].angle"][sel] - res[f"plant.joint[{axis}].angle"][sel])
    return math.sqrt(np.mean(e**2)), np.abs(e).max()


def experiments(args, name, ssv):
    """All runs of one parameter set; returns a dict of numbers."""
    pamsim, data, n = args.pamsim, args.data, args.trials
    base = [] if ssv == "-" else ["--parameter-set", ssv]
    rehab = args.system
    stop = n * T_REHAB + 0.05
    ilc = ["--param", "controller.mode=3", "--param", f"controller.ilc.max_trials={n}"]
    dist_seed = ["--param", "plant.disturbance.seed=11"]
    r = {}
    f = lambda tag: os.path.join(data, f"{name}-{tag}.csv")  # noqa: E731
    # Fitted: Table 10, trajectory 1, no load (the calibration's experiment), and a repeat with another
    # disturbance seed (the run-to-run spread of the learning floor).
    res = run(args, pamsim, rehab, f("traj1-noload"), base + TABLE9_AXIS1 + SEEDS + dist_seed + ilc, stop)
    r["noload"] = pamcsv.trial_stats(res, n)
    r["tip"] = [1000 * e for e in pamcsv.tip_rmse_m(res)]
    res = run(args, pamsim, rehab, f("traj1-noload-seed12"), base + TABLE9_AXIS1 + SEEDS + ilc
              + ["--param", "plant.disturbance.seed=12"], stop)
    r["noload12"] = pamcsv.trial_stats(res, n)
    # Held out: Table 10 with load.
    load = ["--param", "plant.load.upper_arm=0.6", "--param", "plant.load.forearm=0.9"]
    res = run(args, pamsim, rehab, f("traj1-load"), base + TABLE9_AXIS1 + SEEDS + dist_seed + ilc + load, stop)
    r["load"] = pamcsv.trial_stats(res, n)
    # Held out: trajectory 2 (Table 8 posture 0/39/0/57 deg held, plant from rest at the path's start).
    t2 = ["--param", "controller.trajectory=4", "--param", "controller.axis[1].hold_angle=0",
          "--param", f"controller.axis[2].hold_angle={math.radians(39)!r}",
          "--param", "controller.axis[3].hold_angle=0", "--param", f"controller.axis[4].hold_angle={math.radians(57)!r}"]
    probe = run(args, pamsim, rehab, f("traj2-probe"), base + t2, 0.01, decimate=1)
    init = []
    for i in AXES:
        init += ["--param", f"plant.axis[{i}].initial_angle={float(probe[f'controller.reference[{i}].angle'][0])!r}"]
    os.remove(f("traj2-probe"))
    res = run(args, pamsim, rehab, f("traj2-noload"), base + TABLE9_AXIS1 + SEEDS + dist_seed + ilc + t2 + init, stop)
    r["traj2"] = pamcsv.trial_stats(res, n)
    # Fitted: Table 4 real arm (PID on axis 4, sine from rest at 20 deg, period 2 scored).
    sine = ["--param", "controller.trajectory=2", "--param", "controller.sine.axis=4",
            "--param", f"plant.axis[4].initial_angle={math.radians(20)!r}"]
    t4 = ["--param", "controller.mode=1", "--param", "controller.axis[4].kp=0.5341",
          "--param", "controller.axis[4].kd=0.6164", "--param", "controller.axis[4].ki=4.6958"]
    periods = max(2, min(5, n))
    res = run(args, pamsim, rehab, f("table4"), base + TABLE9_AXIS1 + SEEDS + dist_seed + sine + t4,
              periods * T_SINE + 0.05)
    r["table4"] = window_err_deg(res, 4, T_SINE, 2 * T_SINE)
    r["pid_last"] = window_err_deg(res, 4, (periods - 1) * T_SINE, periods * T_SINE)
    r["pid_periods"] = periods
    # Fig. 15 setting: LMS-PID from W = 0 (Table 6 set 1), LMS on axis 4 only, n periods.
    lms = ["--param", "controller.mode=2", "--param", "controller.axis[4].eta_p=2e-6",
           "--param", "controller.axis[4].eta_i=2e-6", "--param", "controller.axis[4].eta_d=2e-6"]
    for i in (1, 2, 3):
        lms += ["--param", f"controller.axis[{i}].lms_enabled=false"]
    res = run(args, pamsim, rehab, f("fig15-lms"), base + TABLE9_AXIS1 + SEEDS + dist_seed + sine + lms,
              n * T_SINE + 0.05, decimate=3)
    r["lms_last"] = window_err_deg(res, 4, (n - 1) * T_SINE, n * T_SINE)
    # Fig. 14: P-type ILC (Eq. 46) at L = 0.8 with the internal gains 1.21/0.042/0.02, n trials.
    il = ["--param", "controller.mode=3", "--param", "controller.ilc.robust=false",
          "--param", f"controller.ilc.max_trials={n}", "--param", "controller.axis[4].learning_rate=0.8",
          "--param", "controller.axis[4].kp=1.21", "--param", "controller.axis[4].kd=0.042",
          "--param", "controller.axis[4].ki=0.02"]
    res = run(args, pamsim, rehab, f("fig14-L08"), base + TABLE9_AXIS1 + SEEDS + dist_seed + sine + il,
              n * T_SINE + 0.05, decimate=3)
    rm = np.asarray(res.trial_rmse_deg(4))[:n]
    r["L08"] = (rm[0], rm.min(), int(np.argmin(rm)) + 1, rm[-1])
    return r


class Paper:
    """docs/paper/paper-results.csv: value by (experiment, quantity, axis)."""

    def __init__(self, path):
        with open(path, newline="") as f:
            self.rows = list(csv.DictReader(f))

    def get(self, experiment, quantity, axis=""):
        for r in self.rows:
            if r["experiment"] == experiment and r["quantity"] == quantity and r["axis"] == str(axis):
                return float(r["value"])
        sys.exit(f"paper_arm.py: {experiment}/{quantity}/axis {axis!r} not in the paper's results")


def shown(path):
    """A path as the report shows it: relative to the checkout when inside it."""
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    rel = os.path.relpath(os.path.abspath(path), root)
    return path if rel.startswith("..") else rel


def fmt(x):
    return f"{x:.4g}"


def ratio(ours, paper):
    q = ours / paper
    s = f"{q:.2f}×"
    return s if 1 / 1.5 <= q <= 1.5 else f"**{s}**"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pamsim", required=True)
    ap.add_argument("--system", default="dist/rehab-ilc.ssp")
    ap.add_argument("--data", required=True)
    ap.add_argument("--report", required=True)
    ap.add_argument("--paper", default="docs/paper/paper-results.csv")
    ap.add_argument("--set", action="append", default=[], help="NAME=FILE.ssv (FILE - for the defaults)")
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--notes", help="a hand-written Markdown file appended after the tables")
    ap.add_argument("--verbose", action="store_true")
    args = ap.parse_args()
    sets = [s.split("=", 1) for s in (args.set or ["datasheet=-"])]
    os.makedirs(args.data, exist_ok=True)
    paper = Paper(args.paper)
    res = {name: experiments(args, name, ssv) for name, ssv in sets}
    names = [n for n, _ in sets]
    n = args.trials
    md = []
    md.append("## 9. The paper-calibrated arm beside the datasheet arm (issue 11 item 6)\n")
    md.append(
        "Generated by `scripts/paper/paper_arm.py` (run by `scripts/reproduce-paper`). Parameter sets: "
        + ", ".join(f"`{nm}` ({'the plant defaults' if f == '-' else '`' + shown(f) + '`'})" for nm, f in sets)
        + ". `paper-arm` is fitted by `scripts/calibrate-paper` (`examples/calibrate/paper-arm.toml`) to the "
        "rows marked **fitted** only; the rows marked **held out** were never in the fit. Every run: "
        f"`dist/rehab-ilc.ssp`, robust ILC (the demo's), {n} trials, the controller on Table 9's gains and "
        "learning rates **as printed** (axis 1 K_p = 0.055, K_i = 0.003: the controller defaults' axis-1 "
        "exception removed), encoder noise on (seed 7), disturbance seed 11 (the fit's); `seed 12` repeats "
        "the fitted experiment with another draw of the disturbances. Ratio = ours / paper, **bold** outside "
        "1.5×.\n"
    )
    hdr = ["row", "axis", "paper"] + [f"{nm}" for nm in names] + [f"ratio {nm}" for nm in names]

    def rows_for(key, exp_paper, label, axes=AXES, extra=None):
        out = []
        for what, idx, q in (("initial RMSE (°)", 0, "rmse_initial"), ("optimal RMSE (°)", 1, "rmse_optimal"),
                             ("optimal trial", 2, "optimal_trial")):
            for a in axes:
                p = paper.get(exp_paper, q, str(a))
                vals = [res[nm][key][a][idx] for nm in names]
                cells = [fmt(v) if idx < 2 else str(v) for v in vals]
                rats = [ratio(v, p) if idx < 2 else "" for v in vals]
                out.append([f"{label}: {what}", str(a), fmt(p)] + cells + rats)
        return out

    def table(header, rows):
        s = "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
        return s + "".join("| " + " | ".join(r) + " |\n" for r in rows)

    md.append("**Fitted: Table 4, real arm (PID on axis 4, Table 4 gains, period 2 of the 0.066 Hz sine)**\n")
    p_r, p_m = paper.get("pid_single_axis", "rmse_actual", "4"), paper.get("pid_single_axis", "max_error_actual", "4")
    md.append(table(["row", "paper", *names, *[f"ratio {nm}" for nm in names]], [
        ["RMSE (°)", fmt(p_r)] + [fmt(res[nm]["table4"][0]) for nm in names] + [ratio(res[nm]["table4"][0], p_r) for nm in names],
        ["max error (°)", fmt(p_m)] + [fmt(res[nm]["table4"][1]) for nm in names] + [ratio(res[nm]["table4"][1], p_m) for nm in names],
    ]))
    md.append("\n**Fitted: Table 10, trajectory 1, no load**\n")
    md.append(table(hdr, rows_for("noload", "traj1_noload", "no load")))
    md.append("\nThe same, disturbance seed 12 (not fitted; the spread of one experiment):\n")
    md.append(table(hdr, rows_for("noload12", "traj1_noload", "no load, seed 12")))
    md.append("\n**Held out: Table 10, trajectory 1, load 0.6 kg upper arm + 0.9 kg forearm**\n")
    md.append(table(hdr, rows_for("load", "traj1_load", "load")))
    md.append("\n**Held out: trajectory 2, axis 1 (Section 3.3: 1.4162° → 0.2853°, trial 14)**\n")
    md.append(table(hdr, rows_for("traj2", "traj2_noload", "trajectory 2", axes=(1,))))
    cb = paper.get("traj1_endpoint", "cartesian_rmse_before") * 1000
    ca = paper.get("traj1_endpoint", "cartesian_rmse_after_15") * 1000
    md.append("\n**Held out: Cartesian end-point RMSE, trajectory 1, no load (mm; trial 1, and trial 16 = after the 15th learning)**\n")
    md.append(table(["row", "paper", *names, *[f"ratio {nm}" for nm in names]], [
        ["before learning (trial 1)", fmt(cb)] + [fmt(res[nm]["tip"][0]) for nm in names] + [ratio(res[nm]["tip"][0], cb) for nm in names],
        ["after the 15th learning (trial 16)", fmt(ca)] + [fmt(res[nm]["tip"][15]) if len(res[nm]["tip"]) > 15 else "-" for nm in names]
        + [ratio(res[nm]["tip"][15], ca) if len(res[nm]["tip"]) > 15 else "" for nm in names],
    ]))
    md.append("\n**Held out: the paper's qualitative claims**\n")
    claims = []
    for nm in names:
        r = res[nm]
        better = r["lms_last"][0] < r["pid_last"][0]
        opt = [r["noload"][a][2] for a in AXES] + [r["load"][a][2] for a in AXES]
        in_range = sum(12 <= t <= 19 for t in opt)
        d_load = [r["load"][a][0] - r["noload"][a][0] for a in AXES]
        ol = r["L08"][3] > 1.5 * r["L08"][1]
        claims.append([
            nm,
            f"{'yes' if better else 'no'}: LMS-PID period {n} {fmt(r['lms_last'][0])}° vs PID period {r['pid_periods']} {fmt(r['pid_last'][0])}°",
            f"{in_range} of 8 (no load, load: {', '.join(map(str, opt))})",
            ", ".join(f"{d:+.3f}" for d in d_load),
            f"{'yes' if ol else 'no'}: min {fmt(r['L08'][1])}° (trial {r['L08'][2]}), last {fmt(r['L08'][3])}°",
        ])
    md.append(table(["set", "Fig. 15: LMS-PID better than PID (axis 4 sine RMSE)", "optimum at trials 12-19 (axes 1-4)",
                     "load's effect on initial RMSE, axes 1-4 (°; paper +0.120, -0.087, -0.009, +0.163)",
                     "Fig. 14: over-learning at L = 0.8 (P-type; last > 1.5 × min)"], claims))
    md.append("")
    if args.notes:
        with open(args.notes) as fi:
            md.append(fi.read())
    with open(args.report, "w") as fo:
        fo.write("\n".join(md) + "\n")
    print(f"paper_arm.py: wrote {args.report}", file=sys.stderr)


if __name__ == "__main__":
    main()
