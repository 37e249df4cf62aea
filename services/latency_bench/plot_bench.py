#!/usr/bin/python3
"""Figures of one heli-bench output folder (bench.json + its CSVs).

Usage: plot_bench.py OUT_DIR     (writes OUT_DIR/latency_cdf.png, latency_hist.png, jitter.png)

  latency_cdf.png   complementary CDF (1 - F, log y) of the one-way latency, one panel per rate:
                    every baseline transport (ping one way) and, of the realtime system runs,
                    every hop and sensor_to_actuator; colour = transport, line style = quantity.
  latency_hist.png  at the highest rate, one panel per transport: log-binned histograms of the
                    baseline one-way latency and of the realtime system run's hops.
  jitter.png        over time, per rate (rows) and transport (columns): the realtime plant's tick
                    lateness and the baseline pinger's send lateness, and the plant's tick period.

Samples come from the CSVs; a latency whose CSV is missing is drawn from the histogram in
bench.json (marked "hist"). Absent sections (no system runs, a missing hop) are left out.
Exit 0 with the files written printed; 1 if bench.json is missing or invalid; 2 on bad usage;
3 if matplotlib (python3-matplotlib) is missing.
"""
import math
import os
import sys
import textwrap

try:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display needed
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    import numpy as np
except ImportError as _e:
    print(f"plot_bench: {sys.executable} cannot import {_e.name or _e}: install "
          "python3-matplotlib", file=sys.stderr)
    sys.exit(3)

# bench_data.py stands beside this script, which may also be loaded as a module (its tests).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_data import (  # noqa: E402 (after the matplotlib check above)
    QUANTITIES, Invalid, load_report, Data, run_summary, transports_of, colours_for, labels_for,
    same_rate, rates_of, realtime_runs, pick, fmt_rate, fmt_us, header, ccdf_from_samples,
    ccdf_from_histogram, positive, decimate, latency_series)

HIST_COLOUR = {"baseline": "black", "plant_to_sensors": "tab:blue",
               "sensors_to_controller": "tab:green", "controller_to_plant": "tab:red",
               "supervisor_to_controller": "tab:purple", "sensor_to_actuator": "tab:orange"}

DPI = 110
# latency_cdf.png layout [in]: the least width, a legend entry's width, a legend row's and a
# legend title's height; and how many title characters fit in an inch at 10 pt.
MIN_CDF_WIDTH_IN = 11.0
LEGEND_ENTRY_IN = 3.6
LEGEND_ROW_IN = 0.2
LEGEND_TITLE_IN = 0.3
TITLE_CHARS_PER_IN = 13


def no_data(ax, text):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.4",
            fontsize=9)
    ax.set_xticks([])
    ax.set_yticks([])


def no_data_figure(out_path):
    """A figure that says it has nothing to show, for a bench.json without the runs it needs."""
    fig, ax = plt.subplots(figsize=(8, 4))
    no_data(ax, "no baseline or realtime system runs in bench.json")
    fig.savefig(out_path, dpi=DPI)
    plt.close(fig)


# ---------------------------------------------------------------- figures

def plot_cdf(data, out_path):
    runs = data.baselines + realtime_runs(data)
    rates = rates_of(runs)
    transports = transports_of(runs)
    colour = colours_for(transports)
    label = labels_for(data.baselines + data.system)
    style = {q[0]: q for q in QUANTITIES}
    n = max(1, len(rates))
    ncols = min(n, 3)
    nrows = math.ceil(n / ncols)
    # One panel (heli-bench --quick) still gets the width its two legends and title need.
    width = max(6.2 * ncols, MIN_CDF_WIDTH_IN)
    legend_cols = max(2, int(width // LEGEND_ENTRY_IN))
    n_t, n_q = len(transports), len(QUANTITIES) + 1
    legend_rows = math.ceil(n_t / legend_cols) + math.ceil(n_q / legend_cols)
    # The legends stacked under the panels, each with its title [in].
    legend_in = LEGEND_ROW_IN * legend_rows + 2 * LEGEND_TITLE_IN
    height = 5.2 * nrows + 0.8 + legend_in
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False,
                             sharex=True, sharey=True)
    flat = axes.ravel()
    used_t, used_q, from_hist = set(), set(), False
    for ax in flat[len(rates):]:
        ax.set_visible(False)
    if not rates:
        flat[0].set_visible(True)
        no_data(flat[0], "no baseline or realtime system runs in bench.json")
    ymin = 1.0
    for ax, rate in zip(flat, rates):
        period_us = 1e6 / rate
        notes = []
        drawn = 0
        for t, key, x, s, run in latency_series(data, rate):
            curve = ccdf_from_samples(positive(x)) if x is not None else None
            hist = curve is None
            if hist:
                curve = ccdf_from_histogram(s)
            if curve is None:
                continue
            _k, _l, ls, lw = style[key]
            ax.step(curve[0], curve[1], where="post", color=colour[t], ls=ls, lw=lw,
                    alpha=0.55 if hist else 0.95)
            ymin = min(ymin, float(curve[1].min()))
            used_t.add(t)
            used_q.add(key)
            drawn += 1
            if hist:
                from_hist = True
                notes.append(f"{key} of {t}: from histogram (no CSV)")
            if key == "baseline" and run.get("lost"):
                notes.append(f"{t}: {run['lost']} of {run.get('pings', '?')} pings lost "
                             "(not in the curve)")
        if drawn == 0:
            no_data(ax, f"no latency data at {fmt_rate(rate)}")
            continue
        ax.set_xscale("log")
        ax.set_yscale("log")
        for frac, name in ((0.5, "p50"), (1e-2, "p99"), (1e-3, "p99.9")):
            ax.axhline(frac, color="0.6", lw=0.7, ls="--", zorder=0)
            ax.annotate(name, (1.0, frac), xycoords=("axes fraction", "data"), fontsize=7,
                        color="0.4", ha="right", va="bottom")
        ax.axvline(period_us, color="tab:orange", lw=1.0, ls="--", zorder=0)
        ax.annotate(f"1 period = {fmt_us(period_us)} µs", (period_us, 1.0),
                    xycoords=("data", "axes fraction"), rotation=90, fontsize=7,
                    color="tab:orange", ha="right", va="top")
        ax.set_title(f"{fmt_rate(rate)} loop / ping rate", fontsize=10)
        ax.set_xlabel("one-way latency [µs] (log)")
        ax.tick_params(labelbottom=True)  # also above a hidden panel of a ragged grid
        ax.grid(True, which="both", alpha=0.25)
        if notes:
            ax.text(0.01, 0.01, "\n".join(notes), transform=ax.transAxes, fontsize=6.5,
                    va="bottom", bbox=dict(facecolor="white", alpha=0.75, lw=0))
    for row in axes:
        if row[0].get_visible():
            row[0].set_ylabel("fraction of samples ≥ latency  (1 − F, log)")
    if used_t:
        flat[0].set_ylim(bottom=max(ymin * 0.5, 1e-7), top=1.5)
    handles_t = [Line2D([], [], color=colour[t], lw=2.2, label=label.get(t, t))
                 for t in transports if t in used_t]
    handles_q = [Line2D([], [], color="0.25", ls=ls, lw=lw, label=lab)
                 for key, lab, ls, lw in QUANTITIES if key in used_q]
    if from_hist:
        handles_q.append(Line2D([], [], color="0.25", alpha=0.5, lw=1.3,
                                label="faint: from bench.json histogram (no CSV)"))
    if handles_t:
        # Stacked, each centred across the figure: side by side they overlap on one panel.
        q_rows = math.ceil(len(handles_q) / legend_cols)
        q_top = (LEGEND_ROW_IN * q_rows + LEGEND_TITLE_IN) / height
        fig.legend(handles=handles_t, title="colour: transport", loc="lower center",
                   bbox_to_anchor=(0.5, q_top), fontsize=8, title_fontsize=8,
                   ncol=min(legend_cols, len(handles_t)), frameon=False)
        fig.legend(handles=handles_q, title="line: quantity (system: realtime runs)",
                   loc="lower center", bbox_to_anchor=(0.5, 0.0), fontsize=8, title_fontsize=8,
                   ncol=min(legend_cols, len(handles_q)), frameon=False)
    fig.suptitle("One-way latency, complementary CDF (1 − F, log y: the tail) — heli-bench\n"
                 + "\n".join(textwrap.wrap(header(data.rep), int(width * TITLE_CHARS_PER_IN))),
                 fontsize=10)
    fig.tight_layout(rect=(0, legend_in / height, 1, 1))
    fig.savefig(out_path, dpi=DPI)
    plt.close(fig)


def plot_hist(data, out_path):
    runs = data.baselines + realtime_runs(data)
    rates = rates_of(runs)
    label = labels_for(data.baselines + data.system)
    style = {q[0]: q for q in QUANTITIES}
    if not rates:
        return no_data_figure(out_path)
    rate = rates[-1]
    series = latency_series(data, rate)
    transports = transports_of(runs)
    transports = [t for t in transports if any(s[0] == t for s in series)] or transports
    n = len(transports)
    ncols = 1 if n == 1 else 2
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(7.5 * ncols, 3.8 * nrows + 0.8),
                             squeeze=False, sharex=True)
    flat = axes.ravel()
    for ax in flat[n:]:
        ax.set_visible(False)
    # One set of log-spaced bins (20 per decade) for every panel, so the shapes compare.
    lo, hi = math.inf, 0.0
    for _t, _k, _x, s, _r in series:
        if s.get("count", 0) > 0 and s["max"] > 0:
            lo = min(lo, s["min"] if s["min"] > 0 else s["max"] / 1e3)
            hi = max(hi, s["max"])
    if hi <= 0:
        lo, hi = 1.0, 10.0
    d0, d1 = math.floor(math.log10(lo) * 20) / 20, math.ceil(math.log10(hi) * 20) / 20 + 0.05
    edges = np.logspace(d0, d1, max(2, int(round((d1 - d0) * 20)) + 1))
    for ax, t in zip(flat, transports):
        mine = [s for s in series if s[0] == t]
        if not mine:
            no_data(ax, f"{label.get(t, t)}: nothing at {fmt_rate(rate)}")
            continue
        for _t, key, x, s, _r in mine:
            _k, lab, ls, lw = style[key]
            stats = f"p50 {fmt_us(s['p50'])}, p99 {fmt_us(s['p99'])}, max {fmt_us(s['max'])} µs"
            if x is not None and positive(x).size:
                x = positive(x)
                ax.hist(x, bins=edges, weights=np.full(x.size, 1.0 / x.size), histtype="step",
                        color=HIST_COLOUR[key], ls=ls, lw=lw, label=f"{lab}: {stats}")
            else:
                bins = [b for b in s.get("histogram_lo_hi_count", []) if b[2] > 0]
                total = sum(b[2] for b in bins)
                if total <= 0:
                    continue
                e = [bins[0][0]] + [b[1] for b in bins]
                w = [b[2] / total for b in bins]
                ax.stairs(w, e, color=HIST_COLOUR[key], ls=ls, lw=lw, alpha=0.6,
                          label=f"{lab} (bench.json histogram): {stats}")
        ax.axvline(1e6 / rate, color="tab:orange", lw=1.0, ls="--")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(label.get(t, t), fontsize=10)
        ax.set_ylabel("fraction of samples per bin (log)")
        ax.grid(True, which="both", alpha=0.25)
        lo_y, hi_y = ax.get_ylim()
        ax.set_ylim(lo_y, hi_y * 10 ** (0.13 * (1 + len(mine))))  # headroom for the legend
        ax.legend(loc="upper right", fontsize=7)
    for ax in flat[max(0, n - ncols):n]:
        ax.set_xlabel("one-way latency [µs] (log; 20 bins per decade; dashed: 1 period)")
        ax.tick_params(labelbottom=True)
    fig.suptitle(f"Latency histograms at {fmt_rate(rate)}: baseline one-way ping vs the realtime "
                 "system run's hops and end to end — heli-bench\n" + header(data.rep),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out_path, dpi=DPI)
    plt.close(fig)


def plot_jitter(data, out_path):
    rt = realtime_runs(data)
    runs = data.baselines + rt
    rates = rates_of(runs)
    transports = transports_of(runs)
    colour = colours_for(transports)
    label = labels_for(data.baselines + data.system)
    rows = []  # (rate, "lateness" | "period")
    for rate in rates:
        rows.append((rate, "lateness"))
        if any(same_rate(r["rate_hz"], rate) and run_summary(r, "plant_period") for r in rt):
            rows.append((rate, "period"))
    if not rows:
        return no_data_figure(out_path)
    ncols = len(transports)
    fig, axes = plt.subplots(len(rows), ncols, squeeze=False,
                             figsize=(4.3 * ncols + 0.6, 2.4 * len(rows) + 1.0))
    for i, (rate, what) in enumerate(rows):
        period_us = 1e6 / rate
        for j, t in enumerate(transports):
            ax = axes[i][j]
            b = pick(data.baselines, t, rate, "baseline") if what == "lateness" else None
            r = pick(rt, t, rate, "realtime system")
            notes, drawn = [], 0
            if what == "lateness":
                tv = data.baseline_send_lateness(b) if b is not None else None
                if tv is not None:
                    x, y, thinned = decimate(*tv)
                    ax.scatter(x, y, s=2, color="0.55", lw=0, rasterized=True,
                               label="baseline send lateness (sent − planned)")
                    drawn += 1
                    s = b.get("send_lateness_us")
                    if s:
                        notes.append(f"send: p99 {fmt_us(s['p99'])}, max {fmt_us(s['max'])} µs")
                    if thinned:
                        notes.append(f"send: min/max-decimated from {tv[0].size} points")
                elif b is not None:
                    notes.append("baseline CSV missing")
            chan = "plant_tick_lateness" if what == "lateness" else "plant_period"
            s = run_summary(r, chan) if r is not None else None
            if s is not None:
                tv = data.system_channel(r, chan, s.get("count"))
                if tv is not None:
                    x, y, thinned = decimate(*tv)
                    ax.scatter(x, y, s=2.5, color=colour[t], lw=0, rasterized=True,
                               label=f"system {chan.replace('_', ' ')}")
                    drawn += 1
                    if thinned:
                        notes.append(f"plant: min/max-decimated from {tv[0].size} points")
                else:
                    notes.append(f"{chan}: no samples CSV")
                notes.append(f"plant: p99 {fmt_us(s['p99'])}, max {fmt_us(s['max'])} µs")
            if drawn == 0:
                why = "\n".join(notes) or ("no baseline or realtime system run"
                                           if what == "lateness" else "no realtime system run")
                no_data(ax, f"{fmt_rate(rate)} {chan.replace('_', ' ')}:\n{why}")
            else:
                if what == "lateness":
                    ax.set_yscale("symlog", linthresh=1.0, linscale=0.5)
                    ax.axhline(period_us, color="tab:orange", lw=0.9, ls="--",
                               label=f"1 period ({fmt_us(period_us)} µs)")
                    ax.set_ylabel(f"{fmt_rate(rate)}: lateness\n[µs] (symlog)", fontsize=8)
                else:
                    ax.axhline(period_us, color="tab:orange", lw=0.9, ls="--",
                               label=f"nominal {fmt_us(period_us)} µs")
                    ax.set_ylabel(f"{fmt_rate(rate)}: tick\nperiod [µs]", fontsize=8)
                ax.grid(True, which="both", alpha=0.25)
                ax.legend(loc="upper right", fontsize=6.5, markerscale=3)
                if notes:
                    ax.text(0.01, 0.02, "\n".join(notes), transform=ax.transAxes, fontsize=6.5,
                            va="bottom", bbox=dict(facecolor="white", alpha=0.75, lw=0))
                ax.set_xlabel("time since run start [s]", fontsize=8)
            ax.tick_params(labelsize=7)
            if i == 0:
                ax.set_title(label.get(t, t), fontsize=9)
    fig.suptitle("Timing jitter over time: realtime plant tick lateness and period (colour), "
                 "baseline pinger send lateness (grey);\nseparate runs, each from its own start; "
                 "dashed: one period — heli-bench\n" + header(data.rep),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out_path, dpi=DPI)
    plt.close(fig)


FIGURES = (("latency_cdf.png", plot_cdf), ("latency_hist.png", plot_hist),
           ("jitter.png", plot_jitter))


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__, file=sys.stderr if len(argv) != 2 else sys.stdout)
        return 0 if len(argv) == 2 else 2
    out_dir = argv[1]
    try:
        rep = load_report(out_dir)
    except Invalid as e:
        print(f"plot_bench: {e}", file=sys.stderr)
        return 1
    data = Data(out_dir, rep)
    for name, fn in FIGURES:
        path = os.path.join(out_dir, name)
        fn(data, path)
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
