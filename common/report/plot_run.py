#!/usr/bin/python3
"""Plots of one run folder (timeseries.csv + summary.json), in the spirit of the paper's
Figures 4-9: attitude tracking per channel, actuator outputs, ESO estimate vs actual.

Usage: plot_run.py RUN_DIR      (writes RUN_DIR/*.png)
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CHANNELS = ("roll", "pitch", "yaw")
SYMBOL = {"roll": "phi", "pitch": "theta", "yaw": "psi"}
DEG = 180.0 / np.pi


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def load(run_dir):
    path = os.path.join(run_dir, "timeseries.csv")
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.size < 2:
        raise SystemExit(f"{path}: fewer than two rows, nothing to plot")
    summary = {}
    spath = os.path.join(run_dir, "summary.json")
    if os.path.exists(spath):
        with open(spath) as f:
            summary = json.load(f)
    return data, summary


def title(summary):
    return f"{summary.get('scenario', '?')} — preset '{summary.get('preset', '?')}' ({summary.get('status', '?')})"


def unwrap_like(angle, ref):
    """The angle on the reference's branch, so a yaw across +-180 deg plots continuously."""
    return ref + wrap_deg(angle - ref)


def plot_tracking(d, s, out):
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    t = d["t_s"]
    for ax, ch in zip(axes, CHANNELS):
        ref = d[f"ref_{ch}_rad"] * DEG
        ax.plot(t, ref, "k--", lw=1.0, label="reference")
        ax.plot(t, unwrap_like(d[f"ref_shaped_{ch}_rad"] * DEG, ref), color="tab:orange", lw=1.0,
                label="TD v1")
        ax.plot(t, unwrap_like(d[f"measured_{ch}_rad"] * DEG, ref), color="0.7", lw=0.6,
                label="measured (AHRS)")
        ax.plot(t, unwrap_like(d[f"angle_{ch}_rad"] * DEG, ref), color="tab:blue", lw=1.4,
                label="true angle")
        m = s.get(ch, {})
        txt = []
        for key, fmt in (("rms_error_deg", "RMS err {:.2f}°"),
                         ("overshoot_pct", "worst OS {:.1f} %"),
                         ("settling_time_s", "worst ts {:.2f} s"),
                         ("coupling_pct", "coupling {:.1f} %")):
            if m.get(key) is not None:
                txt.append(fmt.format(m[key]))
        ax.set_ylabel(f"{ch} {SYMBOL[ch]} [deg]")
        ax.grid(True, alpha=0.3)
        if txt:
            ax.text(0.01, 0.95, ", ".join(txt), transform=ax.transAxes, va="top", fontsize=8,
                    bbox=dict(facecolor="white", alpha=0.7, lw=0))
    axes[0].legend(loc="upper right", fontsize=8, ncol=4)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Attitude tracking (cf. paper Figs 4-5) — " + title(s), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tracking.png"), dpi=110)
    plt.close(fig)


def plot_actuators(d, s, out):
    fig, axes = plt.subplots(4, 1, figsize=(10, 8), sharex=True)
    t = d["t_s"]
    names = (("pedal", "tail-rotor pitch θ_t"), ("lon_cyclic", "longitudinal cyclic θ_z"),
             ("lat_cyclic", "lateral cyclic θ_h"), ("collective", "collective (held at trim)"))
    for ax, (key, label) in zip(axes, names):
        ax.plot(t, d[f"cmd_{key}_rad"] * DEG, color="tab:red", lw=0.8, label="command")
        ax.plot(t, d[f"servo_{key}_rad"] * DEG, color="tab:blue", lw=1.2, label="servo")
        ax.set_ylabel(f"{label}\n[deg]", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Controller outputs to the actuators (cf. paper Fig 6) — " + title(s),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "actuators.png"), dpi=110)
    plt.close(fig)


def plot_eso(d, s, out, ch):
    fig, axes = plt.subplots(3, 1, figsize=(10, 7), sharex=True)
    t = d["t_s"]
    angle = d[f"angle_{ch}_rad"] * DEG
    z1 = unwrap_like(d[f"angle_est_{ch}_rad"] * DEG, angle)
    axes[0].plot(t, angle, color="tab:blue", lw=1.4, label="true angle")
    axes[0].plot(t, z1, color="tab:orange", lw=0.9, label="ESO z1")
    axes[0].set_ylabel("angle [deg]")
    axes[1].plot(t, d[f"euler_rate_{ch}_radps"] * DEG, color="tab:blue", lw=1.4,
                 label="true Euler rate")
    axes[1].plot(t, d[f"rate_est_{ch}_radps"] * DEG, color="tab:orange", lw=0.9, label="ESO z2")
    axes[1].set_ylabel("rate [deg/s]")
    axes[2].plot(t, z1 - angle, color="tab:red", lw=0.8, label="z1 - angle")
    axes[2].set_ylabel("estimation\nerror [deg]")
    ax3 = axes[2].twinx()
    ax3.plot(t, d[f"disturbance_est_{ch}_radps2"], color="tab:green", lw=0.8, alpha=0.7,
             label="z3 (total disturbance)")
    ax3.set_ylabel("z3 [rad/s²]", color="tab:green")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    ax3.legend(loc="lower right", fontsize=8)
    rms = s.get(ch, {}).get("eso_rms_error_deg")
    sub = f" — ESO RMS error {rms:.3f}°" if rms is not None else ""
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"ESO estimate vs actual, {ch} channel (cf. paper Figs 7-9){sub}\n" + title(s),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"eso_{ch}.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    run_dir = sys.argv[1]
    d, s = load(run_dir)
    plot_tracking(d, s, run_dir)
    plot_actuators(d, s, run_dir)
    for ch in CHANNELS:
        plot_eso(d, s, run_dir, ch)
    return 0


if __name__ == "__main__":
    sys.exit(main())
