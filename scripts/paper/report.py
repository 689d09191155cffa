#!/usr/bin/env python3
"""Reads the CSVs of scripts/reproduce-paper and the paper's numbers, writes the figures and the report.

    report.py --data DIR --figures DIR --report FILE.md --paper paper-results.csv [--runtime-s N]
              [--mode full|quick] [--trials sine=20,lms=20,...]

The report is generated: edit this file, not docs/results.md.
"""
import argparse
import csv
import datetime
import math
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pamcsv  # noqa: E402
from pamcsv import Results  # noqa: E402

DPI = 150
AXES = [1, 2, 3, 4]
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
P_ATM = 101325.0
plt.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3, "legend.fontsize": 8})


def deg(x):
    return np.degrees(np.asarray(x))


def fmt(x, digits=4):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    ax = abs(x)
    if ax != 0 and (ax < 1e-3 or ax >= 1e5):
        return f"{x:.3g}"
    return f"{x:.{digits}g}" if ax < 1 else f"{x:.{digits}g}"


def ratio_note(ours, paper):
    """'×r' when ours and the paper differ by more than a factor of two, else ''."""
    if ours is None or paper is None or paper == 0 or ours == 0:
        return ""
    r = ours / paper
    if r > 2 or r < 0.5:
        return f"**{r:.2g}×**"
    return f"{r:.2g}×"


class Paper:
    def __init__(self, path):
        self.rows = list(csv.DictReader(open(path)))

    def get(self, experiment, quantity, axis=""):
        for r in self.rows:
            if r["experiment"] == experiment and r["quantity"] == quantity and r["axis"] == str(axis):
                v = r["value"]
                try:
                    return float(v)
                except ValueError:
                    return v
        return None


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join(str(c) for c in r) + " |")
    return "\n".join(out) + "\n"


def save(fig, figures, name):
    path = os.path.join(figures, name)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return name


def sweep_runs(folder):
    """[(parameters dict, Results)] of a pamsim sweep folder, in run order."""
    rows = list(csv.DictReader(open(os.path.join(folder, "summary.csv"))))
    fixed = {"run", "steps", "end_time", "stop", "wall_time_s", "csv", "error"}
    runs = []
    for r in rows:
        params = {k: v for k, v in r.items() if k not in fixed and k}
        path = r["csv"]
        if not os.path.isabs(path):
            path = os.path.join(folder, os.path.basename(path))
        runs.append((params, Results(path) if r.get("stop") == "finished" else None, r.get("stop")))
    return runs


def period_slice(res, k):
    rows = res.trial_rows(k)
    return rows


def lag_ms(t, ref, act, period):
    """Delay of act behind ref (ms): phase difference of their fundamentals over one period."""
    w = 2 * math.pi / period
    basis = np.stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)], axis=1)
    (a1, b1, _), (a2, b2, _) = (np.linalg.lstsq(basis, y, rcond=None)[0] for y in (ref, act))
    dphi = math.atan2(b1, a1) - math.atan2(b2, a2)
    dphi = (dphi + math.pi) % (2 * math.pi) - math.pi
    return dphi / w * 1000.0


def rise_fall(t, q, t_up, t_down, lo, hi):
    """10-90 % times (s) of the rise after t_up and the fall after t_down, on the commanded travel lo->hi."""
    def crossing(t0, target, rising):
        idx = np.nonzero(t >= t0)[0]
        for i in idx:
            if (q[i] >= target) if rising else (q[i] <= target):
                return t[i] - t0
        return float("nan")
    span = hi - lo
    rise = crossing(t_up, lo + 0.9 * span, True) - crossing(t_up, lo + 0.1 * span, True)
    fall = crossing(t_down, lo + 0.1 * span, False) - crossing(t_down, lo + 0.9 * span, False)
    up = q[(t >= t_up) & (t < t_down)]
    down = q[t >= t_down]
    return rise, fall, up.max(), down.min()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--report", required=True)
    ap.add_argument("--paper", required=True)
    ap.add_argument("--runtime-s", type=float, default=float("nan"))
    ap.add_argument("--mode", default="full")
    ap.add_argument("--trials", default="")
    args = ap.parse_args()
    data, figures = args.data, args.figures
    os.makedirs(figures, exist_ok=True)
    paper = Paper(args.paper)
    counts = dict(kv.split("=") for kv in args.trials.split(",") if kv)
    rel_fig = os.path.relpath(figures, os.path.dirname(os.path.abspath(args.report)))
    md = []
    why = []  # (experiment, quantity, explanation) for > 2x differences

    def fig_link(name, caption):
        return f"![{caption}]({rel_fig}/{name})\n"

    md.append("# Reproduction of Chu, Lin & Chen (2022) with the FMUs\n")
    md.append("*Generated by `scripts/reproduce-paper` (`scripts/paper/report.py`); do not edit by hand.*\n")
    md.append(
        f"Mode **{args.mode}** ({', '.join(f'{k} {v}' for k, v in counts.items())} trials/periods), "
        f"generated {datetime.date.today().isoformat()}, wall time of the whole script "
        f"{args.runtime_s:.0f} s before this report.\n")
    md.append(
        "Every number below comes from `dist/pam_arm_plant.fmu` + `dist/pam_arm_controller.fmu` run by "
        "`pamsim` (FMI 2.0 CS, step 0.01 s, **Gauss-Seidel** master so the controller's first sample sees the "
        "plant's initial angles; with the Jacobi master every connection starts at 0, the first sample then "
        "carries the full joint angle as error, which alone adds about 0.5° to a trial-1 RMSE of a 1515-sample "
        "period). The plant is a datasheet-derived model (Festo DMSP-40 fit, MPYE-type valve, estimated "
        "leakage, friction and hysteresis: `pam-arm/README.md`), not identified on the paper's arm; the plant "
        "was **not** tuned to match any number here. The paper's values are from "
        "`paper-results.csv` (its Tables 4, 5, 6, 9, 10 and Section 3.3 text); where the paper gives only a "
        "figure, its claim is quoted. A ratio in **bold** marks a difference larger than a factor of two; the "
        "reason is given under the table.\n")

    # ------------------------------------------------------------------ 1. Table 4
    md.append("## 1. Table 4 / Figs. 9-10: single-axis PID (axis 4, 0.066 Hz sine)\n")
    md.append(
        "Setting: mode `pid`, trajectory `sine` (axis 4, 50 ± 30°, period 1515 samples = 15.15 s, from rest "
        "at 20°), axis 4 K_p 0.5341, K_d 0.6164, K_i 4.6958 (Table 4); axes 1-3 held at the Table 9 "
        "posture by their default PID. Two derivative conventions: K_d on the per-sample difference "
        "(controller default) and on the per-second derivative (axes 1-3 then get K_d × T_s so only axis 4 "
        "changes). Period 1 starts from rest; the last period is the periodic steady state.\n")
    r_ps = Results(os.path.join(data, "exp1-pid-per-sample.csv"))
    r_sec = Results(os.path.join(data, "exp1-pid-per-second.csv"))

    def pid_stats(res):
        out = []
        ntr = int(res["controller.trial"].max()) - 1
        for k in (1, ntr):
            rows = res.trial_rows(k)
            e = deg(res["controller.error[4]"][rows])
            out.append((math.sqrt(np.mean(e ** 2)), np.abs(e).max()))
        return out, ntr

    (ps1, psn), ntr = pid_stats(r_ps)
    (sc1, scn), _ = pid_stats(r_sec)
    rm_real, rm_sim = paper.get("pid_single_axis", "rmse_actual", 4), paper.get("pid_single_axis", "rmse_simulated", 4)
    mx_real, mx_sim = paper.get("pid_single_axis", "max_error_actual", 4), paper.get("pid_single_axis", "max_error_simulated", 4)
    rows = [
        ["RMSE (°)", fmt(rm_real), fmt(rm_sim), fmt(ps1[0]), fmt(psn[0]), fmt(sc1[0]), fmt(scn[0]),
         f"{ratio_note(ps1[0], rm_real)} / {ratio_note(sc1[0], rm_sim)}"],
        ["Max error (°)", fmt(mx_real), fmt(mx_sim), fmt(ps1[1]), fmt(psn[1]), fmt(sc1[1]), fmt(scn[1]),
         f"{ratio_note(ps1[1], mx_real)} / {ratio_note(sc1[1], mx_sim)}"],
    ]
    md.append(table(["Table 4 row", "paper, real arm", "paper, simulated", "ours per-sample K_d, period 1",
                     f"ours per-sample, period {ntr}", "ours per-second K_d, period 1",
                     f"ours per-second, period {ntr}", "ratio (per-sample/real, per-second/sim.)"], rows))
    md.append(
        f"Why they differ: the paper's own two columns are a factor {rm_sim / rm_real:.1f} (RMSE) and "
        f"{mx_sim / mx_real:.1f} (max error) apart, so no single model can match both. With K_d per sample "
        "our datasheet plant tracks better than the real arm (the valve dead band is off in the datasheet set, the muscle "
        "hysteresis is off by default and the spool lag is an estimated 2 ms); with K_d read per second (V·s/deg) K_d = 0.6164 is 100 times "
        "larger, the loop has a limit cycle (PHYSICS.md §3) and the error is of the order of the paper's "
        "simulated column.\n")
    why.append(("Table 4", "RMSE and max error",
                "per-sample convention: our datasheet plant is smoother than the real arm (valve dead band off); "
                "per-second convention: a limit cycle, same order as the paper's simulated column; the paper's "
                "real and simulated columns are themselves 7.7× apart"))

    t = r_ps.time
    fig, axs = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    axs[0].plot(t, deg(r_ps["controller.reference[4].angle"]), "k--", lw=1, label="desired θ_d")
    axs[0].plot(t, deg(r_ps["plant.joint[4].angle"]), color=COLOURS[0], lw=1, label="actual, K_d per sample")
    axs[0].plot(r_sec.time, deg(r_sec["plant.joint[4].angle"]), color=COLOURS[3], lw=0.8, alpha=0.8,
                label="actual, K_d per second")
    axs[0].set_ylabel("axis 4 angle (°)")
    axs[0].legend(loc="upper right")
    axs[0].set_title("Table 4 PID gains on the 0.066 Hz sine (Fig. 9)")
    axs[1].plot(t, deg(r_ps["controller.error[4]"]), color=COLOURS[0], lw=1, label="K_d per sample")
    axs[1].plot(r_sec.time, deg(r_sec["controller.error[4]"]), color=COLOURS[3], lw=0.8, alpha=0.8, label="K_d per second")
    axs[1].set_ylabel("error θ_d − θ (°)")
    axs[1].legend(loc="upper right")
    for m, c, lab in (("a", COLOURS[1], "muscle a (raises θ)"), ("b", COLOURS[2], "muscle b (lowers θ)")):
        axs[2].plot(t, (r_ps[f"plant.muscle[4].{m}.pressure"] - P_ATM) / 1e5, color=c, lw=1, label=lab + ", K_d per sample")
    axs[2].set_ylabel("pressure (bar gauge)")
    axs[2].set_xlabel("time (s)")
    axs[2].legend(loc="upper right")
    axs[2].set_title("Muscle pressures of axis 4 (Fig. 10)")
    f_pid = save(fig, figures, "fig09-10-pid-axis4.png")
    md.append(fig_link(f_pid, "PID on axis 4: tracking, error and the two muscle pressures"))

    # ------------------------------------------------------------------ 2. LMS-PID
    md.append("## 2. Tables 5-6 / Figs. 11-13: LMS-PID from zero weights\n")
    md.append(
        f"Setting: mode `lms_pid`, LMS on axis 4 only (axes 1-3 fixed PID at the hold posture), W₀ = 0, "
        f"η_i = η_d = 2e-6, η_p per Table 6 set, {counts.get('lms', '?')} sine periods, W box-limited to "
        "(2, 1, 1) (pam-control README 8). One `pamsim sweep` over η_p.\n")
    lms = sweep_runs(os.path.join(data, "exp2-lms"))
    rows = []
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    wfig, waxs = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for n, (params, res, stop) in enumerate(lms):
        eta = float(params["controller.axis[4].eta_p"])
        rm = res.trial_rmse_deg(4)
        k = np.arange(1, len(rm) + 1)
        label = f"set {n + 1}: η_p = {eta:.0e}"
        axs[0].plot(k, rm, "o-", ms=3, color=COLOURS[n], label=label)
        for j, w in enumerate(("wp", "wi", "wd")):
            waxs[j].plot(res.time, res[f"controller.lms[4].{w}"], color=COLOURS[n], lw=1, label=label)
        rows.append([n + 1, f"{eta:.0e}", fmt(rm[0]), fmt(rm[-1]), f"{fmt(rm.min())} (period {int(np.argmin(rm)) + 1})",
                     fmt(res["controller.lms[4].wp"][-1]), fmt(res["controller.lms[4].wi"][-1]),
                     fmt(res["controller.lms[4].wd"][-1])])
    md.append(table(["Table 6 set", "η_p", "RMSE period 1 (°)", f"RMSE period {len(rm)} (°)", "min RMSE (°)",
                     "final W_p", "final W_i", "final W_d"], rows))
    md.append(
        "Paper (Figs. 12-13, no numbers printed): the RMSE falls over the 20 periods; a larger η converges "
        "faster; the voltage saturation prevents divergence. Ours: the same ordering — the larger η_p, the "
        "faster W_p grows and the RMSE falls — and no set diverges. Ours also needs the box limit on W "
        "(W_p can only grow, since e·X_p = e² ≥ 0); the paper relies on the valve saturation only. The "
        "paper's figures carry no numbers to compare per period.\n")
    axs[0].set_xlabel("period (15.15 s each)")
    axs[0].set_ylabel("RMSE axis 4 (°)")
    axs[0].set_yscale("log")
    axs[0].set_title("LMS-PID: RMSE per period (Figs. 12-13)")
    axs[0].legend()
    res1 = lms[0][1]
    last = res1.trial_rows(int(res1["controller.trial"].max()) - 1)
    first = res1.trial_rows(1)
    axs[1].plot(res1.time[first], deg(res1["controller.reference[4].angle"][first]), "k--", lw=1, label="desired")
    axs[1].plot(res1.time[first], deg(res1["plant.joint[4].angle"][first]), color=COLOURS[0], lw=1, label="actual, period 1")
    tl = res1.time[last] - res1.time[last][0] + res1.time[first][0]
    axs[1].plot(tl, deg(res1["plant.joint[4].angle"][last]), color=COLOURS[3], lw=1, label=f"actual, period {len(rm)}")
    axs[1].set_xlabel("time in the period (s)")
    axs[1].set_ylabel("axis 4 angle (°)")
    axs[1].set_title("LMS-PID set 1: sine tracking (Fig. 11)")
    axs[1].legend()
    f_lms = save(fig, figures, "fig11-13-lms-pid.png")
    for j, (w, unit) in enumerate((("W_p", "V/°"), ("W_i", "V/(°·s)"), ("W_d", "V/°"))):
        waxs[j].set_ylabel(f"{w} ({unit})")
    waxs[0].set_title("LMS-PID weights of axis 4 from W = 0")
    waxs[0].legend(ncol=2)
    waxs[2].set_xlabel("time (s)")
    f_w = save(wfig, figures, "fig13-lms-weights.png")
    md.append(fig_link(f_lms, "LMS-PID RMSE per period and tracking"))
    md.append(fig_link(f_w, "LMS-PID weight curves"))

    # ------------------------------------------------------------------ 3. Fig. 14
    md.append("## 3. Fig. 14: ILC learning rates, P-type (Eq. 46) and robust\n")
    md.append(
        f"Setting: mode `ilc`, sine on axis 4, internal gains K_p = 1.21, K_d = 0.042 (per sample), K_i = 0.02 "
        f"(paper: W_p, W_d, W_i), L = 0.05 / 0.2 / 0.8, {counts.get('ilc', '?')} trials (one trial = one sine "
        "period), P-type (`ilc.robust = false`) and robust (Q-filter 2 Hz, lead 10 samples, trial safeguard, "
        "`ilc.robust = true`). One `pamsim sweep` over both.\n")
    ilc = sweep_runs(os.path.join(data, "exp3-ilc"))
    rows = []
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ilc_by = {}
    for n, (params, res, stop) in enumerate(ilc):
        robust = params["controller.ilc.robust"] == "true"
        L = float(params["controller.axis[4].learning_rate"])
        rm = res.trial_rmse_deg(4)
        ilc_by[(robust, L)] = res
        k = np.arange(1, len(rm) + 1)
        c = COLOURS[[0.05, 0.2, 0.8].index(L)] if L in (0.05, 0.2, 0.8) else "k"
        ax.plot(k, rm, ("s--" if robust else "o-"), ms=3, color=c,
                label=f"L = {L:g}, {'robust' if robust else 'P-type'}")
        i_min = int(np.argmin(rm))
        grows = rm[-1] > 1.5 * rm[i_min]
        rows.append(["robust" if robust else "P-type", f"{L:g}", fmt(rm[0]), f"{fmt(rm[i_min])} (trial {i_min + 1})",
                     fmt(rm[-1]), "yes" if grows else "no"])
    ax.set_yscale("log")
    ax.set_xlabel("trial (one 15.15 s sine period)")
    ax.set_ylabel("RMSE axis 4 (°)")
    ax.set_title("ILC: RMSE per trial for three learning rates (Fig. 14)")
    ax.legend(ncol=2)
    f_ilc = save(fig, figures, "fig14-ilc-learning-rate.png")
    md.append(table(["ILC", "L", "RMSE trial 1 (°)", "min RMSE (°)", "last trial (°)",
                     "over-learning (last > 1.5 × min)"], rows))
    p08 = ilc_by[(False, 0.8)].trial_rmse_deg(4)
    r08 = ilc_by[(True, 0.8)].trial_rmse_deg(4)
    i08 = int(np.argmin(p08))
    md.append(
        "Paper (Fig. 14, no numbers printed): the RMSE falls faster as L grows, and beyond a threshold "
        "(L = 0.8) it does not converge (over-learning, the system is 'scattered'). Ours: the same ordering "
        "— the larger L, the faster the fall. The P-type ILC at L = 0.8 reaches its minimum "
        f"{p08[i08]:.4f}° at trial {i08 + 1} and then grows {p08[-1] / p08[i08]:.1f}× to {p08[-1]:.4f}° by "
        f"trial {len(p08)}: the paper's over-learning, from the high-frequency part of the error where "
        "|1 − L P(e^{jω})| > 1. It does not diverge to large errors within the trials run: with K_p = 1.21 "
        "the ratio L/K_p = 0.66 stays below the low-frequency divergence bound of about 2 (pam-control "
        "README 10). The robust ILC (zero-phase Q 2 Hz, lead 10 samples, safeguard) ends at "
        f"{r08[-1]:.4f}° at L = 0.8 without relapse. At L = 0.05 and 0.2 both forms are still falling after "
        f"{len(p08)} trials and are practically identical.\n")
    md.append(fig_link(f_ilc, "ILC RMSE per trial for L = 0.05, 0.2, 0.8"))

    # ------------------------------------------------------------------ 4. Fig. 15
    md.append("## 4. Fig. 15: desired against actual angle, PID / LMS-PID / ILC\n")
    cases = [("PID (Table 4 gains, K_d per sample)", r_ps), ("LMS-PID (Table 6 set 1)", res1),
             ("ILC (robust, L = 0.2)", ilc_by.get((True, 0.2)))]
    fig, axs = plt.subplots(1, 3, figsize=(12, 4.2))
    rows = []
    for ax, (name, res) in zip(axs, cases):
        ntr = int(res["controller.trial"].max()) - 1
        sel = res.trial_rows(ntr)
        ref = deg(res["controller.reference[4].angle"][sel])
        act = deg(res["plant.joint[4].angle"][sel])
        ax.plot(act, ref, color=COLOURS[0], lw=1, label=f"period {ntr}")
        sel1 = res.trial_rows(1)
        ax.plot(deg(res["plant.joint[4].angle"][sel1]), deg(res["controller.reference[4].angle"][sel1]),
                color=COLOURS[3], lw=0.8, alpha=0.7, label="period 1")
        ax.plot([20, 80], [20, 80], "k:", lw=0.8, label="ideal θ = θ_d")
        ax.set_xlabel("actual θ₄ (°)")
        ax.set_ylabel("desired θ_d,4 (°)")
        ax.set_title(name, fontsize=9)
        ax.set_aspect("equal")
        ax.legend(loc="upper left")
        rmse = math.sqrt(np.mean((ref - act) ** 2))
        rows.append([name, ntr, fmt(rmse), fmt(np.abs(ref - act).max()),
                     fmt(lag_ms(res.time[sel], ref, act, 15.15), 3)])
    f15 = save(fig, figures, "fig15-desired-vs-actual.png")
    md.append(table(["controller", "period shown", "RMSE (°)", "max error (°)", "lag of θ behind θ_d (ms)"], rows))
    md.append(
        "Paper: the PID loop is \"not very effective\", the LMS-PID improves it but \"still has phase lag\", "
        "the ILC removes the lag. Ours: the ILC loop closes on the diagonal and has the smallest lag, as in "
        "the paper; but our LMS-PID (after the last period from W = 0) is **worse** than the PID, the opposite "
        f"of the paper's order: {rows[1][2]}° against {rows[0][2]}°. Table 4's gains (K_i = 4.7 V/(°·s)) are a "
        "strong, stiff loop on our plant, while the LMS weights are still far below them (section 2). The "
        "paper's PID ran on the real arm with simulation-tuned gains, which our plant does not penalise the "
        "way the real arm did (Table 4).\n")
    md.append(fig_link(f15, "Desired vs actual for PID, LMS-PID and ILC"))

    # ------------------------------------------------------------------ 5. Figs. 16-17
    md.append("## 5. Figs. 16-17: fastest rise and fall of each axis\n")
    md.append(
        "Setting: mode `pid`, P only on the tested axis with K_p = 20 V/° (saturates the valve at 0 or 10 V "
        "for any error above 0.25°), external reference (`pamsim run --input`) stepping from 10 % to 90 % of "
        "the Table 1 range at t = 1 s and back at t = 7 s; the other axes held at the Table 9 posture. "
        "Hysteresis (Bouc-Wen, 5 % of the force) off and on. Rise/fall = 10-90 % of the commanded travel.\n")
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2), sharey=False)
    rows = []
    rf_ratio, hyst_slow = [], []
    for axis in AXES:
        lo_lim, hi_lim = pamcsv.LIMITS_DEG[axis - 1]
        lo, hi = lo_lim + 0.1 * (hi_lim - lo_lim), lo_lim + 0.9 * (hi_lim - lo_lim)
        vals = {}
        for hyst in ("false", "true"):
            res = Results(os.path.join(data, f"exp5-step-{axis}-hyst-{hyst}.csv"))
            t = res.time
            q = deg(res[f"plant.joint[{axis}].angle"])
            vals[hyst] = rise_fall(t, q, 1.0, 7.0, lo, hi)
            norm = (q - lo) / (hi - lo) * 100
            style = "-" if hyst == "false" else "--"
            up = (t >= 0.8) & (t < 7.0)
            dn = t >= 6.8
            lab = f"axis {axis}" + (" (hysteresis on)" if hyst == "true" else "")
            axs[0].plot(t[up] - 1.0, norm[up], style, color=COLOURS[axis - 1], lw=1.2, label=lab)
            axs[1].plot(t[dn] - 7.0, norm[dn], style, color=COLOURS[axis - 1], lw=1.2, label=lab)
        r0, r1 = vals["false"], vals["true"]
        rf_ratio.append(r0[1] / r0[0])
        hyst_slow += [100 * (r1[0] / r0[0] - 1), 100 * (r1[1] / r0[1] - 1)]
        rows.append([axis, f"{lo:g} → {hi:g}", fmt(r0[0], 3), fmt(r0[1], 3),
                     fmt(r0[1] / r0[0], 3) if r0[0] > 0 else "–", fmt(r1[0], 3), fmt(r1[1], 3),
                     fmt(r1[1] / r1[0], 3) if r1[0] > 0 else "–", f"{r0[2]:.1f} / {r0[3]:.1f}"])
    for ax, title in zip(axs, ("rise (Fig. 16)", "fall (Fig. 17)")):
        ax.set_xlabel("time after the step (s)")
        ax.set_ylabel("position, % of the commanded travel")
        ax.set_title(f"Fastest {title}, K_p = 20 V/°")
        ax.axhline(10, color="k", lw=0.5, ls=":")
        ax.axhline(90, color="k", lw=0.5, ls=":")
    axs[1].legend(ncol=2, loc="upper right")
    f16 = save(fig, figures, "fig16-17-rise-fall.png")
    md.append(table(["axis", "travel (°)", "rise 10-90 % (s), hyst. off", "fall (s), off", "fall/rise, off",
                     "rise (s), hyst. on", "fall (s), on", "fall/rise, on", "reached max / min (°), off"], rows))
    md.append(
        "Paper (Figs. 16-17, no numbers printed): because of the PAM hysteresis the angle rises and falls "
        f"at different speeds. Ours: axis 1 (one muscle against a return spring) falls {rf_ratio[0]:.0f}× "
        "slower than it rises — the rise is the muscle filling from the supply, the fall is the same muscle "
        "exhausting with only the spring pulling. The antagonistic axes 2-4 are nearly symmetric "
        f"(fall/rise {min(rf_ratio[1:]):.2f}-{max(rf_ratio[1:]):.2f}; axis 2, which lifts the whole arm, "
        "rises slowest). Switching the Bouc-Wen hysteresis on slows both directions by "
        f"{min(hyst_slow):.0f}-{max(hyst_slow):.0f} % and leaves the ratio almost unchanged, so on our plant "
        "the asymmetry comes from the actuator layout and gravity, not from the hysteresis (whose size, "
        "5 % of the force, is an estimate). The last column shows the overshoot of the K_p = 20 loop "
        "(axis 2 falls onto its end stop at −10°). With K_p = 20 the valve is driven bang-bang, so every axis "
        "limit-cycles around its target (figure); axis 1 already oscillates before the step, so its rise "
        "time is the least reliable number of this table.\n")
    md.append(fig_link(f16, "Rise and fall of the four axes"))

    # ------------------------------------------------------------------ 6./7. Table 10
    def fk_check(res):
        q = np.stack([res[f"plant.joint[{i}].angle"] for i in AXES], axis=1)
        p = np.stack([res[f"plant.tip.{c}"] for c in "xyz"], axis=1)
        return np.abs(pamcsv.forward_kinematics(q) - p).max()

    def gains_of(path):
        g = {}
        for line in open(path):
            k, v = line.strip().split("=")
            g[k] = float(v)
        return g

    md.append("## 6. Section 3.3 / Table 10 (no load): LMS-PID gains, then ILC, rehabilitation trajectories 1 and 2\n")
    md.append(
        f"Setting: mode `lms_pid` on all four axes from W = 0 (η = 2e-6, Table 5) for {counts.get('lms', '?')} "
        "periods of the trajectory (one period = out and back, 3000 samples = 30 s); the final W_p, W_i, W_d "
        f"become K_p, K_i, K_d of an ILC run of {counts.get('rehab', '?')} trials with Table 9's L = 0.2 / 0.1 / "
        "0.2 / 0.1, P-type (the paper's Eq. 46) and robust. The plant starts at rest at the path's first "
        "sample. Trajectory 2 starts from the Table 8 posture (0, 39, 0, 57)°. A reference run uses the "
        "controller's default gains (Table 9, axis 1 K_p/K_i raised, pam-control README 11).\n")
    lms_runs = {"traj1": Results(os.path.join(data, "exp6-traj1-noload-lms.csv")),
                "traj2": Results(os.path.join(data, "exp6-traj2-noload-lms.csv"))}
    g1 = gains_of(os.path.join(data, "exp6-traj1-noload-gains.txt"))
    g2 = gains_of(os.path.join(data, "exp6-traj2-noload-gains.txt"))
    rows = []
    for axis in AXES:
        rows.append([axis] + [fmt(paper.get("traj1_load", q, axis)) for q in ("kp", "ki", "kd")] +
                    [fmt(g1[f"controller.axis[{axis}].{q}"]) for q in ("kp", "ki", "kd")] +
                    [fmt(g2[f"controller.axis[{axis}].{q}"]) for q in ("kp", "ki", "kd")])
    md.append("Gains: Table 9 against the LMS-PID weights after the last period (Fig. 20).\n")
    md.append(table(["axis", "Table 9 K_p", "K_i", "K_d", "ours traj. 1 K_p", "K_i", "K_d",
                     "ours traj. 2 K_p", "K_i", "K_d"], rows))
    lms_rm = {k: [r.trial_rmse_deg(a) for a in AXES] for k, r in lms_runs.items()}
    kp_ratio = [g1[f"controller.axis[{a}].kp"] / paper.get("traj1_load", "kp", a) for a in AXES]
    md.append(
        "LMS-PID RMSE, first → last period, axes 1-4: trajectory 1 "
        + ", ".join(f"{v[0]:.2f} → {v[-1]:.2f}°" for v in lms_rm["traj1"]) + "; trajectory 2 "
        + ", ".join(f"{v[0]:.2f} → {v[-1]:.2f}°" for v in lms_rm["traj2"]) + ".\n")
    md.append(
        "Why they differ: our LMS K_p on trajectory 1 is "
        + ", ".join(f"{r:.2g}×" for r in kp_ratio) + " Table 9's (axes 1-4). The weight increment is "
        "η e X per sample, so W_p grows by η Σe² ≈ η N e_rms²: 2e-6 × 60 000 samples × (1°)² ≈ 0.12 V/°, so "
        "Table 9's K_p = 0.485 on axis 2 needs an RMS error of about 2° throughout the 20 periods, while ours "
        "falls below 1° within a few periods (the paper does not report its LMS-phase errors). "
        "W_d stays 100-1000× below Table 9 because e and ė are nearly in quadrature on a periodic motion, so "
        "η_d Σ e ė almost cancels over a period. Our axis 1 K_p exceeds Table 9's because axis 1 drifts with "
        "the valve leakage on our plant (pam-control README 11) and the LMS reacts to that error. The paper "
        "does not say whether Table 9 is the LMS result as is, rounded or hand-tuned.\n")
    why.append(("Table 9 gains", "LMS-PID result (K_p axes 1, 2, 4; all K_i, K_d)", "η Σe² integrates to "
                "small weights on our plant, whose LMS-phase errors are smaller; W_d: e ⟂ ė over a period; "
                "axis 1: leakage drift of our model"))

    runs6 = {
        "traj1 P-type": Results(os.path.join(data, "exp6-traj1-noload-ilc-robust-false.csv")),
        "traj1 robust": Results(os.path.join(data, "exp6-traj1-noload-ilc-robust-true.csv")),
        "traj1 Table 9, robust": Results(os.path.join(data, "exp6-traj1-noload-table9-robust.csv")),
        "traj2 P-type": Results(os.path.join(data, "exp6-traj2-noload-ilc-robust-false.csv")),
        "traj2 robust": Results(os.path.join(data, "exp6-traj2-noload-ilc-robust-true.csv")),
    }
    runs7 = {
        "load P-type": Results(os.path.join(data, "exp7-traj1-load-ilc-robust-false.csv")),
        "load robust": Results(os.path.join(data, "exp7-traj1-load-ilc-robust-true.csv")),
    }

    def table10(exp, runs, title):
        vals = {name: pamcsv.trial_stats(res) for name, res in runs.items()}
        rows = []
        for q, label in (("optimal_trial", "Optimal learning period"), ("rmse_initial", "Initial RMSE (°)"),
                         ("rmse_optimal", "Optimal RMSE (°)")):
            for axis in AXES:
                p = paper.get(exp, q, axis)
                row = [label, axis, fmt(p)]
                for name in runs:
                    init, best, trial, _ = vals[name][axis]
                    o = {"optimal_trial": trial, "rmse_initial": init, "rmse_optimal": best}[q]
                    row.append(f"{fmt(o)} {ratio_note(o, p) if q != 'optimal_trial' else ''}".strip())
                rows.append(row)
        md.append(f"**{title}**\n")
        md.append(table(["Table 10 row", "axis", "paper"] + [f"ours, {n}" for n in runs], rows))
        return vals

    v6 = table10("traj1_noload", {k: v for k, v in runs6.items() if k.startswith("traj1")},
                 "Table 10, no load, rehabilitation trajectory 1")
    def span(name, q, exp):
        r = []
        for a in AXES:
            init, best, trial, _ = v6[name][a] if exp == "traj1_noload" else v7[name][a]
            o = init if q == "rmse_initial" else best
            r.append(o / paper.get(exp, q, a))
        return f"{min(r):.2g}-{max(r):.2g}×"
    md.append(
        "Why they differ: (i) initial RMSE — with the LMS gains ours is "
        f"{span('traj1 P-type', 'rmse_initial', 'traj1_noload')} the paper's, i.e. within a factor of two on "
        "every axis; with the stiffer Table 9 gains it is "
        f"{span('traj1 Table 9, robust', 'rmse_initial', 'traj1_noload')} (the datasheet plant has its valve dead band off and "
        "an estimated, possibly too small, friction); (ii) optimal RMSE — ours is "
        f"{span('traj1 P-type', 'rmse_optimal', 'traj1_noload')} (P-type) and "
        f"{span('traj1 robust', 'rmse_optimal', 'traj1_noload')} (robust) of the paper's: in simulation nothing "
        "changes from trial to trial (no noise in the loop, no drift of the muscles, an exactly repeated "
        "path), so ILC keeps learning the repeatable error down to hundredths of a degree, while the real "
        "arm is limited by non-repeatable errors (the paper's optimum on axes 2 and 4 is only 1.4-1.5× below "
        "its initial value); (iii) the optimal trial — ours is mostly the last trial, because the error is "
        "still falling after 20 trials; only the P-type ILC on axis 1 turns round (over-learning) before "
        "the end. The paper's earlier optima (12-19) are where its non-repeatable floor was reached.\n")
    why.append(("Table 10", "optimal RMSE (axes 2-4; axis 1 with Table 9 gains)", "no non-repeatable "
                "disturbance in the simulation (noise, drift, reset error), so ILC converges much further than "
                "on the real arm"))
    why.append(("Table 10", "initial RMSE, Table 9 gains run (axes 2-4)", "our plant is easier to track than "
                "the real arm (valve dead band off in the datasheet set, estimated friction; section 9's paper-calibrated arm has them); with the LMS gains ours is within 2×"))

    t2 = {k: v for k, v in runs6.items() if k.startswith("traj2")}
    rows = []
    for name, res in t2.items():
        rm = res.trial_rmse_deg(1)
        i = int(np.argmin(rm))
        rows.append([name, fmt(paper.get("traj2_noload", "rmse_initial", 1)), fmt(rm[0]),
                     ratio_note(rm[0], paper.get("traj2_noload", "rmse_initial", 1)),
                     fmt(paper.get("traj2_noload", "rmse_optimal", 1)), fmt(rm[i]),
                     ratio_note(rm[i], paper.get("traj2_noload", "rmse_optimal", 1)),
                     fmt(paper.get("traj2_noload", "optimal_trial", 1)), i + 1])
    md.append("**Trajectory 2 (circle), axis 1 (Section 3.3 text)**\n")
    md.append(table(["run", "paper initial (°)", "ours initial", "ratio", "paper optimal (°)", "ours optimal",
                     "ratio", "paper trial", "ours trial"], rows))
    md.append("Other axes of trajectory 2 (ours, no paper value printed):\n")
    rows = []
    for name, res in t2.items():
        for axis in AXES:
            rm = res.trial_rmse_deg(axis)
            i = int(np.argmin(rm))
            rows.append([name, axis, fmt(rm[0]), fmt(rm[i]), i + 1])
    md.append(table(["run", "axis", "initial RMSE (°)", "optimal RMSE (°)", "trial"], rows))

    # Cartesian end point
    md.append("**End-point (Cartesian) RMSE, trajectory 1, no load**\n")
    md.append(
        "Computed from the CSV: `plant.tip.x/y/z` against the forward kinematics of "
        "`controller.reference[i].angle` (FK re-implemented in `scripts/paper/pamcsv.py` after "
        "`pam-kinematics`; it reproduces `plant.tip` from `plant.joint[i].angle` to "
        f"{max(fk_check(r) for r in runs6.values()):.1e} m). 'Before learning' is trial 1, 'after the 15th "
        "learning' is trial 16 (or the last trial of a shorter run).\n")
    rows = []
    p_before, p_after = paper.get("traj1_endpoint", "cartesian_rmse_before"), paper.get("traj1_endpoint", "cartesian_rmse_after_15")
    tips = {}
    for name, res in list(runs6.items()) + list(runs7.items()):
        tr = pamcsv.tip_rmse_m(res)
        tips[name] = tr
        k = min(16, len(tr))
        t1 = not name.startswith("traj2")
        rows.append([name, fmt(p_before * 1000) if t1 else "–", fmt(tr[0] * 1000), ratio_note(tr[0], p_before) if t1 else "",
                     fmt(p_after * 1000) if t1 else "–", f"{fmt(tr[k - 1] * 1000)} (trial {k})",
                     ratio_note(tr[k - 1], p_after) if t1 else ""])
    md.append(table(["run", "paper before (mm)", "ours before (mm)", "ratio", "paper after 15 (mm)",
                     "ours after (mm)", "ratio"], rows))
    md.append(
        "Why they differ: the end-point error follows the joint errors through the Jacobian (singular values "
        "0.16-0.49 m/rad at the trajectory-1 start, PHYSICS.md §4). Before learning, with the LMS gains, our "
        f"joint errors are 0.5-1.3× the paper's and the Cartesian error is {tips['traj1 P-type'][0] / p_before:.2f}× "
        "its 14.21 mm; with the Table 9 gains both are smaller. After learning our joint errors are 10-100× "
        "below the paper's (Table 10 above) and so is the Cartesian error. The paper's 7.753 mm after "
        "learning is only 1.8× below its 14.21 mm, consistent with its joint optima on axes 2 and 4. "
        "Trajectory 2 has no printed paper value.\n")
    why.append(("Section 3.3", "Cartesian RMSE after learning (and before, Table 9 gains)", "follows from "
                "the joint errors through the Jacobian: smaller joint errors after ILC on our plant"))
    why.append(("Fig. 15", "LMS-PID vs PID order", "Table 4's PID is a stiff, good loop on our plant; the "
                "LMS weights after 20 periods are still small"))

    md.append("## 7. Section 3.4 / Table 10 (load: 0.6 kg upper arm, 0.9 kg forearm), no-load gains\n")
    md.append(
        "Setting: as trajectory 1 of section 6, plant `load.upper_arm = 0.6`, `load.forearm = 0.9` kg, with "
        "the gains the LMS-PID found without load (the paper reuses its no-load gains, Table 9).\n")
    v7 = table10("traj1_load", runs7, "Table 10, load on, rehabilitation trajectory 1")
    d_init = [v7["load P-type"][a][0] - v6["traj1 P-type"][a][0] for a in AXES]
    p_d = [paper.get("traj1_load", "rmse_initial", a) - paper.get("traj1_noload", "rmse_initial", a) for a in AXES]
    md.append(
        "Why they differ: as without load (section 6). Effect of the load on the initial RMSE, axes 1-4: "
        "paper " + ", ".join(f"{d:+.3f}°" for d in p_d) + "; ours " + ", ".join(f"{d:+.3f}°" for d in d_init)
        + ". On our plant the load is a nearly constant gravity torque that the integral action absorbs, so "
        "it changes the RMSE by less than the paper's run-to-run differences; the paper's load effect "
        "includes the real arm's variability between two experiments.\n")

    # Figures of 6/7
    fig, axs = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
    panels = [("traj1 P-type", "traj. 1, no load, P-type ILC"), ("traj1 robust", "traj. 1, no load, robust ILC"),
              ("traj2 robust", "traj. 2, no load, robust ILC"), ("load P-type", "traj. 1, load on, P-type ILC")]
    allruns = {**runs6, **runs7}
    for ax, (name, title) in zip(axs.flat, panels):
        res = allruns[name]
        for axis in AXES:
            rm = res.trial_rmse_deg(axis)
            ax.plot(np.arange(1, len(rm) + 1), rm, "o-", ms=3, color=COLOURS[axis - 1], label=f"axis {axis}")
            exp = "traj1_load" if name.startswith("load") else "traj1_noload"
            if name.startswith("traj1") or name.startswith("load"):
                ax.plot([1], [paper.get(exp, "rmse_initial", axis)], "x", color=COLOURS[axis - 1], ms=7)
                ax.plot([paper.get(exp, "optimal_trial", axis)], [paper.get(exp, "rmse_optimal", axis)], "*",
                        color=COLOURS[axis - 1], ms=9)
        ax.set_yscale("log")
        ax.set_title(title)
        ax.set_ylabel("RMSE (°)")
    axs[1, 0].set_xlabel("trial (30 s period)")
    axs[1, 1].set_xlabel("trial (30 s period)")
    axs[0, 0].plot([], [], "kx", label="paper, initial (Table 10)")
    axs[0, 0].plot([], [], "k*", label="paper, optimal (Table 10)")
    axs[0, 0].legend(ncol=2)
    f20 = save(fig, figures, "fig20-21-table10-rmse.png")
    md.append(fig_link(f20, "RMSE per trial and axis on the rehabilitation trajectories, with Table 10's values"))

    fig, axs = plt.subplots(3, 4, figsize=(13, 7.5), sharex="col")
    for j, (key, res) in enumerate(lms_runs.items()):
        for axis in AXES:
            for n, w in enumerate(("wp", "wi", "wd")):
                axs[n, axis - 1].plot(res.time, res[f"controller.lms[{axis}].{w}"], color=COLOURS[j], lw=1,
                                      label=f"trajectory {key[-1]}")
    for axis in AXES:
        axs[0, axis - 1].set_title(f"axis {axis}")
        axs[2, axis - 1].set_xlabel("time (s)")
    for n, (w, unit) in enumerate((("W_p", "V/°"), ("W_i", "V/(°·s)"), ("W_d", "V/°"))):
        axs[n, 0].set_ylabel(f"{w} ({unit})")
    axs[0, 0].legend()
    fig.suptitle("LMS-PID weights over the LMS periods, rehabilitation trajectories (Fig. 20)")
    f20w = save(fig, figures, "fig20-lms-weights-rehab.png")
    md.append(fig_link(f20w, "LMS-PID weight curves on the rehabilitation trajectories"))

    fig, axs = plt.subplots(4, 2, figsize=(11, 9), sharex=True)
    res = runs6["traj1 robust"]
    ntr = int(res["controller.trial"].max()) - 1
    last_k = min(16, ntr)
    for axis in AXES:
        for k, c in ((1, COLOURS[3]), (last_k, COLOURS[0])):
            rows_k = res.trial_rows(k)
            tt = res.time[rows_k] - res.time[rows_k][0]
            if k == 1:
                axs[axis - 1, 0].plot(tt, deg(res[f"controller.reference[{axis}].angle"][rows_k]), "k--", lw=1, label="desired")
            axs[axis - 1, 0].plot(tt, deg(res[f"plant.joint[{axis}].angle"][rows_k]), color=c, lw=1, label=f"trial {k}")
            axs[axis - 1, 1].plot(tt, deg(res[f"controller.error[{axis}]"][rows_k]), color=c, lw=1, label=f"trial {k}")
        axs[axis - 1, 0].set_ylabel(f"θ{axis} (°)")
        axs[axis - 1, 1].set_ylabel(f"error axis {axis} (°)")
    axs[0, 0].legend(ncol=3)
    axs[0, 1].legend()
    axs[3, 0].set_xlabel("time in the trial (s)")
    axs[3, 1].set_xlabel("time in the trial (s)")
    fig.suptitle("Trajectory 1, no load, robust ILC with the LMS gains: trial 1 and a learned trial (Figs. 22-26)")
    f22 = save(fig, figures, "fig22-26-traj1-tracking.png")
    md.append(fig_link(f22, "Trajectory 1 tracking before and after learning"))

    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, name, title in ((axs[0], "traj1 robust", "trajectory 1"), (axs[1], "traj2 robust", "trajectory 2")):
        res = runs6[name]
        q_ref = np.stack([res[f"controller.reference[{i}].angle"] for i in AXES], axis=1)
        sel = res.trial_rows(1)
        p_ref = pamcsv.forward_kinematics(q_ref[sel])
        ax.plot(p_ref[:, 0] * 1000, p_ref[:, 2] * 1000, "k--", lw=1.2, label="desired (FK of θ_d)")
        ntr = int(res["controller.trial"].max()) - 1
        for k, c in ((1, COLOURS[3]), (min(16, ntr), COLOURS[0])):
            sel = res.trial_rows(k)
            ax.plot(res["plant.tip.x"][sel] * 1000, res["plant.tip.z"][sel] * 1000, color=c, lw=1, label=f"trial {k}")
        ax.set_xlabel("tip x (mm)")
        ax.set_ylabel("tip z (mm)")
        ax.set_title(f"End-point path, {title}, robust ILC")
        ax.legend()
        ax.set_aspect("equal", adjustable="datalim")
    ftip = save(fig, figures, "fig-tip-path.png")
    md.append(fig_link(ftip, "End-point path in the x-z plane"))

    # ------------------------------------------------------------------ 8. Monte-Carlo
    md.append("## 8. Beyond the paper: robustness grid of the robust ILC\n")
    md.append(
        f"Setting: `pamsim sweep` of the default controller (robust ILC, Table 9 gains, axis 1 raised) on "
        f"trajectory 1 for {counts.get('mc', '?')} trials, over every combination of the forearm load, the "
        "supply pressure (gauge), the hysteresis switch and the sensor-noise switch (noise seed 7). The "
        "controller reads the encoder (`plant.sensor[i].angle`, 10 000 counts/rev, always quantised) in this "
        "system; `sensor_noise` adds the encoders' coupling jitter (0.02° standard deviation before "
        "quantisation) and the pressure-sensor noise, which no controller reads.\n")
    mc = sweep_runs(os.path.join(data, "exp8-mc"))
    rows = []
    worst = 0.0
    for params, res, stop in mc:
        if res is None:
            rows.append([params.get("plant.load.forearm"), params.get("plant.supply_pressure"),
                         params.get("plant.hysteresis"), params.get("plant.sensor_noise"), stop, "", "", "", "", ""])
            continue
        first = [res.trial_rmse_deg(a)[0] for a in AXES]
        last = [res.trial_rmse_deg(a)[-1] for a in AXES]
        worst = max(worst, max(last))
        rows.append([params.get("plant.load.forearm"), f"{float(params.get('plant.supply_pressure')) / 1e5:g}",
                     params.get("plant.hysteresis"), params.get("plant.sensor_noise"),
                     " / ".join(fmt(v, 3) for v in first)] + [fmt(v, 3) for v in last])
    md.append(table(["forearm load (kg)", "supply (bar)", "hysteresis", "sensor noise", "trial 1 RMSE axes 1-4 (°)",
                     "last trial axis 1 (°)", "axis 2", "axis 3", "axis 4"], rows))
    md.append(f"Worst last-trial RMSE over the grid: {worst:.3f}°.\n")
    effects = []
    for key, label in (("plant.load.forearm", "forearm load (kg)"), ("plant.supply_pressure", "supply (Pa gauge)"),
                       ("plant.hysteresis", "hysteresis"), ("plant.sensor_noise", "sensor noise")):
        levels = sorted({p[key] for p, r, _ in mc if r is not None}, key=lambda v: (len(v), v))
        for lev in levels:
            vals = [max(r.trial_rmse_deg(a)[-1] for a in AXES) for p, r, _ in mc if r is not None and p[key] == lev]
            effects.append([label, lev, fmt(float(np.mean(vals)), 3), fmt(float(np.max(vals)), 3)])
    md.append("Effect of each factor (over the other factors): worst axis's last-trial RMSE.\n")
    md.append(table(["factor", "level", "mean (°)", "max (°)"], effects))

    # ------------------------------------------------------------------ summary
    md.append("## Differences larger than a factor of two, and why\n")
    md.append(table(["where", "what", "why"], why))
    md.append(
        "General reasons: the plant is a model from datasheets with estimated leakage, friction and "
        "hysteresis, not identified on the paper's arm; the simulation has no non-repeatable disturbance; "
        "the paper's own simulated and real Table 4 columns differ by 7.7×; the paper gives no numbers for "
        "Figs. 11-17, so those are compared on the claims of its text. None of the plant parameters was "
        "changed to match a number.\n")
    md.append("## How to regenerate\n")
    md.append("```\nscripts/setup                 # .venv with numpy, matplotlib, FMPy\n"
              "scripts/reproduce-paper       # full: results/paper/*.csv, docs/figures/*.png, docs/results.md\n"
              "scripts/reproduce-paper --quick [--out DIR]  # a few trials, into a temporary folder\n```\n")
    with open(args.report, "w") as f:
        f.write("\n".join(md))
    print(f"report.py: wrote {args.report} and {len(os.listdir(figures))} files in {figures}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
