#!/usr/bin/python3
"""integration.study.report: runs heli-study on a tiny plan, then checks that the report has its
sections and files, and that every number in its tables is what runs.csv (one row per run)
gives when recomputed here: completed and stable counts, mean and standard deviation (n - 1)
formatted as report.md formats them. Exit 0 on success; each failure is printed."""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys

STABLE_RESIDUAL_DEG = 1.0  # study::kStableResidualDeg
CHANNELS = ("roll", "pitch", "yaw")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def fmt_stats(values):
    """study::format_stats on study::stats_of, with the same float operations in the same
    order (sum in run order, then the sum of squared deviations), so the text is identical."""
    vals = [v for v in values if v is not None and math.isfinite(v)]
    if not vals:
        return "—"
    total = 0.0
    for v in vals:
        total += v
    mean = total / len(vals)
    out = "%.3g" % mean
    if len(vals) > 1:
        sq = 0.0
        for v in vals:
            sq += (v - mean) * (v - mean)
        out += " ± " + "%.2g" % math.sqrt(sq / (len(vals) - 1))
    return out


def number(text):
    return float(text) if text != "" else None


def pair_runs(runs, controller, cell):
    return [r for r in runs if r["controller"] == controller and r["cell"] == cell]


def completed(rows):
    return [r for r in rows if r["completed"] == "1"]


def stable_count(rows):
    n = 0
    for r in completed(rows):
        ok = True
        for ch in CHANNELS:
            if number(r[f"{ch}.overshoot_pct"]) is not None:
                sse = number(r[f"{ch}.steady_state_error_deg"])
                ok = ok and sse is not None and sse <= STABLE_RESIDUAL_DEG
            final = number(r[f"{ch}.final_error_deg"])
            ok = ok and final is not None and final <= STABLE_RESIDUAL_DEG
        n += 1 if ok else 0
    return n


def metric_values(rows, channel, metric):
    return [number(r[f"{channel}.{metric}"]) for r in completed(rows)]


def tables(text):
    """(heading, header cells, rows of cells) for every markdown table, with the nearest
    '### ' heading above it."""
    out = []
    heading = None
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):
            heading = line.lstrip("#").strip()
        if line.startswith("|") and i + 1 < len(lines) and lines[i + 1].startswith("|---"):
            header = [c.strip() for c in line.strip("|").split("|")]
            rows = []
            i += 2
            while i < len(lines) and lines[i].startswith("|"):
                rows.append([c.strip() for c in lines[i].strip("|").split("|")])
                i += 1
            out.append((heading, header, rows))
            continue
        i += 1
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--heli-study", required=True)
    ap.add_argument("--study", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)

    # GIVEN the tiny plan WHEN heli-study runs it with 3 seeds per cell on 2 threads
    cmd = [a.heli_study, "--study", a.study, "--out", a.out, "--runs", "3", "--jobs", "2", "-q"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    check(res.returncode == 0, f"heli-study exit {res.returncode}: {res.stderr}")
    if res.returncode != 0:
        return report()

    # THEN its files exist and the report names the figures it drew
    for f in ("report.md", "runs.csv", "stats.json", "heli-study.log",
              "series/torque_step/tuned.csv", "series/noise_1/pid.csv"):
        check(os.path.exists(os.path.join(a.out, f)), f"missing {f}")
    with open(os.path.join(a.out, "report.md")) as f:
        text = f.read()
    for fig in re.findall(r"\]\((figures/[^)]+\.png)\)", text):
        check(os.path.getsize(os.path.join(a.out, fig)) > 10000, f"figure {fig} missing or empty")
    check(len(re.findall(r"\]\((figures/[^)]+\.png)\)", text)) == 4, "expected 4 figures")
    for part in ("# Control study: tiny", "## Controllers", "## Targets", "## Sweeps",
                 "## All cells", "--runs 3"):
        check(part in text, f"report lacks '{part}'")

    with open(os.path.join(a.out, "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    # 2 controllers x (3 torque + 1 noise-free + 3 noisy) runs
    check(len(runs) == 14, f"runs.csv has {len(runs)} rows, expected 14")
    check(len(pair_runs(runs, "pid", "noise_0")) == 1, "noise-free cell must run once")

    checked = 0
    for heading, header, rows in tables(text):
        if header[:4] == ["controller", "channel", "completed", "stable"]:
            # an "All cells" table: heading is the cell's name
            cell = heading
            for row in rows:
                pr = pair_runs(runs, row[0], cell)
                check(row[2] == f"{len(completed(pr))}/{len(pr)}", f"{cell} {row[:2]} completed")
                check(row[3] == f"{stable_count(pr)}/{len(pr)}", f"{cell} {row[:2]} stable")
                for col, cell_text in zip(header[4:], row[4:]):
                    metric = col.split(" [")[0]
                    want = fmt_stats(metric_values(pr, row[1], metric))
                    check(cell_text == want, f"{cell} {row[0]} {row[1]} {metric}: {cell_text} != {want}")
                    checked += 1
        elif header[:2] == ["controller", "channel"] and heading.startswith("noise ("):
            # a sweep table: columns are the values of group 'noise'
            metric = heading.split("): ")[1].split(" [")[0]
            for row in rows:
                for value, cell_text in zip(header[2:], row[2:]):
                    pr = pair_runs(runs, row[0], f"noise_{value}")
                    want = (f"{stable_count(pr)}/{len(pr)}" if row[1] == "stable runs"
                            else fmt_stats(metric_values(pr, row[1], metric)))
                    check(cell_text == want, f"sweep {metric} {row[:2]} {value}: {cell_text} != {want}")
                    checked += 1
        elif header[:2] == ["channel", "pid IAE [deg·s]"]:
            for row in rows:
                p = metric_values(pair_runs(runs, "pid", "torque_step"), row[0], "dist_iae_deg_s")
                t = metric_values(pair_runs(runs, "tuned", "torque_step"), row[0], "dist_iae_deg_s")
                check(row[1] == fmt_stats(p) and row[2] == fmt_stats(t), f"targets IAE {row[0]}")
                ratio = (sum(p) / len(p)) / (sum(t) / len(t))
                check(row[3] == "%.3g" % ratio, f"targets ratio {row[0]}: {row[3]} != {ratio:.3g}")
                check((row[4] == "met") == (ratio >= 2.0), f"targets verdict {row[0]}")
                checked += 4
        elif header == ["value", "tuned stable", "pid stable", "verdict"]:
            # the robustness verdict over the 'noise' group
            for row in rows:
                a = pair_runs(runs, "tuned", f"noise_{row[0]}")
                p = pair_runs(runs, "pid", f"noise_{row[0]}")
                sa, sp = stable_count(a), stable_count(p)
                check(row[1] == f"{sa}/{len(a)}" and row[2] == f"{sp}/{len(p)}",
                      f"stability {row[0]}: {row[1]} {row[2]}")
                want = ("PID not stable here: not judged" if sp != len(p)
                        else "met" if sa == len(a) else "**not met**")
                check(row[3] == want, f"stability verdict {row[0]}: {row[3]} != {want}")
                checked += 3
        elif header[:1] == ["controller"] and header[1:] == ["roll [s]", "pitch [s]", "yaw [s]"]:
            for row in rows:
                pr = pair_runs(runs, row[0], "noise_1")
                for ch, cell_text in zip(CHANNELS, row[1:]):
                    want = fmt_stats(metric_values(pr, ch, "rise_time_s"))
                    check(cell_text == want, f"rise {row[0]} {ch}: {cell_text} != {want}")
                    checked += 1
    # 3 cells x 2 controllers x 3 channels x >= 8 metrics (242 in all with the sweeps and targets)
    check(checked > 200, f"only {checked} numbers checked: the tables were not found")
    print(f"{checked} numbers of report.md recomputed from runs.csv")
    return report()


def report():
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
