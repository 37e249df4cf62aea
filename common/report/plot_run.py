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
# [s] the window of the mean drawn over noisy signals (actuator commands, z3): ~20 Hz of content.
COMMAND_MEAN_S = 0.05
# [deg] the least y range of an actuator panel: a trim held constant is a flat line, not noise.
MIN_SPAN_DEG = 1.0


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


def verdict(summary):
    """How the run ended and whether it met its criteria, as summary.json says."""
    status = summary.get("status", "?")
    criteria = summary.get("criteria", [])
    missed = sum(1 for c in criteria if not c.get("pass"))
    if not criteria:
        judged = "no criteria"
    elif missed:
        judged = f"FAIL: {missed} of {len(criteria)} criteria missed"
    else:
        judged = f"PASS: all {len(criteria)} criteria met"
    return f"{status}, {judged}"


def title(summary):
    return (f"{summary.get('scenario', '?')} — preset '{summary.get('preset', '?')}' "
            f"({verdict(summary)})")


def continuous_deg(angle_rad, ref_deg):
    """An angle [rad] wrapped to +-180 deg as one continuous line [deg] (a yaw that spins
    keeps counting instead of jumping by 360), on the branch of the reference's first value.
    Non-finite samples stay gaps and do not break the line after them."""
    a = np.full(angle_rad.shape, np.nan)
    finite = np.isfinite(angle_rad)
    a[finite] = np.unwrap(angle_rad[finite]) * DEG
    ref_finite = ref_deg[np.isfinite(ref_deg)]
    if finite.any() and ref_finite.size:
        a = a + 360.0 * np.round((ref_finite[0] - a[finite][0]) / 360.0)
    return a


def moving_mean(x, n):
    """Mean of the finite samples among the last n (NaN where there are none)."""
    if n <= 1 or x.size < 2:
        return x
    finite = np.isfinite(x)
    sums = np.cumsum(np.insert(np.where(finite, x, 0.0), 0, 0.0))
    counts = np.cumsum(np.insert(finite.astype(float), 0, 0.0))
    k = np.arange(1, x.size + 1)
    lo = np.maximum(k - n, 0)
    got = counts[k] - counts[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(got > 0, (sums[k] - sums[lo]) / got, np.nan)


def check_panels(fig, name):
    """Refuses a figure with a panel that has nothing to show (no line with two finite
    points): a plot that looks empty is worse than none."""
    for ax in fig.axes:
        lines = ax.get_lines()
        if not any(np.isfinite(np.asarray(l.get_ydata(), dtype=float)).sum() >= 2 for l in lines):
            label = ax.get_ylabel().replace("\n", " ") or "(unlabelled)"
            raise SystemExit(f"plot_run.py: {name}: panel '{label}' has no finite data")


def save(fig, out, name):
    check_panels(fig, name)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def plot_tracking(d, s, out):
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    t = d["t_s"]
    for ax, ch in zip(axes, CHANNELS):
        ref = d[f"ref_{ch}_rad"] * DEG
        ax.plot(t, ref, "k--", lw=1.0, label="reference")
        ax.plot(t, continuous_deg(d[f"ref_shaped_{ch}_rad"], ref), color="tab:orange", lw=1.0,
                label="TD v1")
        ax.plot(t, continuous_deg(d[f"measured_{ch}_rad"], ref), color="0.7", lw=0.6,
                label="measured (AHRS)")
        ax.plot(t, continuous_deg(d[f"angle_{ch}_rad"], ref), color="tab:blue", lw=1.4,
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
    save(fig, out, "tracking.png")


def plot_actuators(d, s, out):
    fig, axes = plt.subplots(4, 1, figsize=(10, 8), sharex=True)
    t = d["t_s"]
    dt = np.median(np.diff(t)) if t.size > 1 else 0.0
    # The command's content below ~20 Hz: what the servos and the rotor can follow. The raw
    # command of a high-bandwidth loop is mostly sensor noise at the sample rate.
    n_mean = max(1, int(round(COMMAND_MEAN_S / dt))) if dt > 0 else 1
    names = (("pedal", "tail-rotor pitch θ_t"), ("lon_cyclic", "longitudinal cyclic θ_z"),
             ("lat_cyclic", "lateral cyclic θ_h"), ("collective", "collective (held at trim)"))
    for ax, (key, label) in zip(axes, names):
        cmd = d[f"cmd_{key}_rad"] * DEG
        ax.plot(t, cmd, color="tab:red", lw=0.5, alpha=0.25, label="command (every sample)")
        ax.plot(t, moving_mean(cmd, n_mean), color="tab:red", lw=1.0,
                label=f"command, {COMMAND_MEAN_S * 1000:.0f} ms mean")
        mean = moving_mean(cmd, n_mean)
        servo = d[f"servo_{key}_rad"] * DEG
        ax.plot(t, servo, color="tab:blue", lw=1.2, label="servo")
        ax.set_ylabel(f"{label}\n[deg]", fontsize=8)
        ax.grid(True, alpha=0.3)
        # Scaled to what the servo and the mean do; the raw samples' noise may leave the panel.
        both = np.concatenate([mean, servo])
        both = both[np.isfinite(both)]
        if both.size:
            lo, hi = both.min(), both.max()
            pad = max(0.15 * (hi - lo), 0.5 * MIN_SPAN_DEG)
            ax.set_ylim(lo - pad, hi + pad)
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Controller outputs to the actuators (cf. paper Fig 6) — " + title(s),
                 fontsize=10)
    save(fig, out, "actuators.png")


def plot_eso(d, s, out, ch):
    fig, axes = plt.subplots(4, 1, figsize=(10, 9), sharex=True)
    t = d["t_s"]
    angle = continuous_deg(d[f"angle_{ch}_rad"], d[f"ref_{ch}_rad"] * DEG)
    z1 = continuous_deg(d[f"angle_est_{ch}_rad"], angle)
    axes[0].plot(t, z1, color="tab:orange", lw=0.9, label="ESO z1")
    axes[0].plot(t, angle, color="tab:blue", lw=1.0, label="true angle")
    axes[0].set_ylabel("angle [deg]")
    # z2 under the true rate: its sensor noise would hide the true line on top of it.
    axes[1].plot(t, d[f"rate_est_{ch}_radps"] * DEG, color="tab:orange", lw=0.6, alpha=0.6,
                 label="ESO z2")
    axes[1].plot(t, d[f"euler_rate_{ch}_radps"] * DEG, color="tab:blue", lw=1.2,
                 label="true Euler rate")
    axes[1].set_ylabel("rate [deg/s]")
    axes[2].plot(t, z1 - angle, color="tab:red", lw=0.8, label="z1 - angle")
    axes[2].set_ylabel("estimation\nerror [deg]")
    axes[3].plot(t, d[f"disturbance_est_{ch}_radps2"], color="tab:green", lw=0.5, alpha=0.6,
                 label="z3 (total disturbance)")
    dt = np.median(np.diff(t)) if t.size > 1 else 0.0
    n_mean = max(1, int(round(COMMAND_MEAN_S / dt))) if dt > 0 else 1
    axes[3].plot(t, moving_mean(d[f"disturbance_est_{ch}_radps2"], n_mean), color="darkgreen",
                 lw=1.0, label=f"z3, {COMMAND_MEAN_S * 1000:.0f} ms mean")
    axes[3].set_ylabel("z3 [rad/s²]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8, ncol=2)
    rms = s.get(ch, {}).get("eso_rms_error_deg")
    sub = f" — ESO RMS error {rms:.3f}°" if rms is not None else ""
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"ESO estimate vs actual, {ch} channel (cf. paper Figs 7-9){sub}\n" + title(s),
                 fontsize=10)
    save(fig, out, f"eso_{ch}.png")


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
