#!/usr/bin/python3
"""Figures of a heli-study folder (stats.json + series/), written to FOLDER/figures/:

  step_responses.png        the tracking cell: every controller's attitude over the reference
  eso_estimates.png         the ADRC's ESO estimates against the truth (cf. the paper's Figs 7-9)
  disturbance_rejection.png the torque-step cell: attitude error after each body-torque step
  robustness_GROUP.png      each sweep: mean +- std of disturbance IAE and overshoot per value

Usage: plot_study.py STUDY_DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CHANNELS = ("roll", "pitch", "yaw")
DEG = 180.0 / np.pi
COLORS = {"tuned": "tab:blue", "ladrc": "tab:green", "pid": "tab:red", "paper": "0.55",
          "paper_literal": "tab:brown"}


def color(label, i):
    return COLORS.get(label, f"C{i}")


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def save(fig, out, name, title):
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def load_series(study, cell, controller):
    path = os.path.join(study, "series", cell, f"{controller}.csv")
    if not os.path.exists(path):
        return None
    return np.genfromtxt(path, delimiter=",", names=True)


def angle_on_ref(d, ch):
    ref = d[f"ref_{ch}"] * DEG
    return ref, ref + wrap_deg(d[f"angle_{ch}"] * DEG - ref)


def step_responses(study, stats, out):
    cell = stats["targets"]["tracking_cell"]
    fig, axes = plt.subplots(3, 1, figsize=(11, 9), sharex=True)
    drawn_ref = False
    for i, c in enumerate(stats["controllers"]):
        d = load_series(study, cell, c)
        if d is None:
            continue
        for ax, ch in zip(axes, CHANNELS):
            ref, ang = angle_on_ref(d, ch)
            if not drawn_ref:
                ax.plot(d["t_s"], ref, "k--", lw=1.0, label="reference")
            ax.plot(d["t_s"], ang, color=color(c, i), lw=1.2, label=c)
            span = np.ptp(ref)
            ax.set_ylim(ref.min() - 0.4 * span - 1.0, ref.max() + 0.4 * span + 1.0)
        drawn_ref = True
    for ax, ch in zip(axes, CHANNELS):
        ax.set_ylabel(f"{ch} [deg]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", ncol=5, fontsize=8)
    axes[-1].set_xlabel("time [s]")
    save(fig, out, "step_responses.png",
         f"Step responses, cell '{cell}' (run 0 of each controller; axes clipped)")


def eso_estimates(study, stats, out):
    cell = stats["targets"]["tracking_cell"]
    adrc = stats["targets"]["adrc"]
    d = load_series(study, cell, adrc)
    if d is None:
        return
    fig, axes = plt.subplots(3, 3, figsize=(13, 9), sharex=True)
    t = d["t_s"]
    for row, ch in enumerate(CHANNELS):
        ref, ang = angle_on_ref(d, ch)
        z1 = ref + wrap_deg(d[f"angle_est_{ch}"] * DEG - ref)
        axes[row][0].plot(t, ang, color="k", lw=1.0, label="true angle")
        axes[row][0].plot(t, z1, color="tab:orange", lw=0.8, label="z1")
        axes[row][0].set_ylabel(f"{ch} [deg]")
        # The estimate first, the truth on top: z2 carries the sensor noise the ESO passes on.
        axes[row][1].plot(t, d[f"rate_est_{ch}"] * DEG, color="tab:orange", lw=0.6, label="z2")
        axes[row][1].plot(t, d[f"euler_rate_{ch}"] * DEG, color="k", lw=1.0, label="true rate")
        axes[row][1].set_ylabel(f"{ch} rate [deg/s]")
        axes[row][2].plot(t, d[f"disturbance_est_{ch}"], color="tab:purple", lw=0.8, label="z3")
        axes[row][2].set_ylabel(f"{ch} z3 [rad/s^2]")
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    save(fig, out, "eso_estimates.png",
         f"ESO of '{adrc}' in '{cell}': z1, z2 against the truth, z3 the total disturbance")


def disturbance_rejection(study, stats, out):
    cell = stats["targets"]["disturbance_cell"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    peaks = [[] for _ in CHANNELS]
    for i, c in enumerate(stats["controllers"]):
        d = load_series(study, cell, c)
        if d is None:
            continue
        for ax, ch, axis in zip(axes, CHANNELS, ("x", "y", "z")):
            torque = d[f"dist_{axis}_nm"]
            on = np.nonzero(np.abs(torque) > 0)[0]
            if on.size == 0:
                continue
            t0 = d["t_s"][on[0]]
            sel = (d["t_s"] >= t0 - 0.2) & (d["t_s"] <= t0 + 2.5)
            ref, ang = angle_on_ref(d, ch)
            err = (ang - ref)[sel]
            ax.plot(d["t_s"][sel] - t0, err, color=color(c, i), lw=1.2, label=c)
            peaks[CHANNELS.index(ch)].append(np.max(np.abs(err)))
            ax.set_title(f"{ch}: {torque[on[0]]:g} N·m about {axis} at t = {t0:g} s", fontsize=9)
    for ax, p in zip(axes, peaks):
        # A controller that does not hold attitude at all (the paper preset) would flatten the
        # others into a line: the axis follows the median controller, the rest leaves the plot.
        if p:
            lim = 1.5 * float(np.median(p)) + 0.5
            ax.set_ylim(-lim, lim)
        ax.axhspan(-0.5, 0.5, color="0.9", zorder=0)
        ax.set_xlabel("time after the torque step [s]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("attitude error [deg]")
    axes[0].legend(fontsize=8)
    save(fig, out, "disturbance_rejection.png",
         f"Body-torque step rejection, cell '{cell}' (run 0; grey: the 0.5 deg band; axes clipped)")


def robustness(stats, out):
    groups = {}
    for cell in stats["cells"]:
        if cell["change"] in ("none", "random_mismatch"):
            continue
        groups.setdefault(cell["group"], []).append(cell)
    for group, cells in groups.items():
        cells.sort(key=lambda c: c["value"])
        metrics = ["dist_iae_deg_s", "overshoot_pct"]
        fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True)
        for i, ctrl in enumerate(stats["controllers"]):
            for row, m in enumerate(metrics):
                for col, ch in enumerate(CHANNELS):
                    xs, ys, es = [], [], []
                    for cell in cells:
                        s = cell.get("controllers", {}).get(ctrl, {}).get(ch, {}).get(m)
                        if s is None or s["mean"] is None:
                            continue
                        xs.append(cell["value"])
                        ys.append(s["mean"])
                        es.append(s["std"] or 0.0)
                    if xs:
                        axes[row][col].errorbar(xs, ys, yerr=es, marker="o", capsize=3,
                                                color=color(ctrl, i), label=ctrl)
        for col, ch in enumerate(CHANNELS):
            axes[0][col].set_title(ch)
            axes[1][col].set_xlabel(f"{cells[0]['change']}")
        axes[0][0].set_ylabel("torque-step IAE [deg·s]")
        axes[1][0].set_ylabel("step overshoot [%]")
        for ax in axes.flat:
            ax.grid(True, alpha=0.3)
        axes[0][0].legend(fontsize=8)
        save(fig, out, f"robustness_{group}.png",
             f"Sweep '{group}': mean ± std over the runs of each value")


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__,
             f"Sweep '{group}': mean ± std over the runs of each value")
    study = sys.argv[1]
    with open(os.path.join(study, "stats.json")) as f:
        stats = json.load(f)
    out = os.path.join(study, "figures")
    os.makedirs(out, exist_ok=True)
    t = stats.get("targets", {})
    if t.get("tracking_cell"):
        step_responses(study, stats, out)
        eso_estimates(study, stats, out)
    if t.get("disturbance_cell"):
        disturbance_rejection(study, stats, out)
    robustness(stats, out)


if __name__ == "__main__":
    main()
