#!/usr/bin/env python3
"""integration.tools.plot_run: the run plots (common/report/plot_run.py) on a real run folder.

GIVEN a 3 s copy of the paper scenario flown by heli-sim without plots
WHEN plot_run.py draws the folder
THEN it exits 0 with the five PNGs, each a real picture; AND given the same folder with one ESO
column all NaN, it exits non-zero naming the figure and the panel that would be empty (a plot
that looks empty is refused, not written).

Usage: plot_run_test.py HELI_SIM PLOT_SCRIPT DEPLOY_DIR WORK_DIR
"""
import csv
import os
import pathlib
import shutil
import subprocess
import sys

FIGURES = ("tracking.png", "actuators.png", "eso_roll.png", "eso_pitch.png", "eso_yaw.png")
MIN_PNG_BYTES = 20_000  # a 1100 x 800 figure with lines; an empty frame is far smaller


def fail(msg):
    print(f"integration.tools.plot_run: {msg}", file=sys.stderr)
    sys.exit(1)


def main():
    heli_sim, script, deploy, work = sys.argv[1:5]
    work = pathlib.Path(work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    paper = (pathlib.Path(deploy) / "scenarios" / "paper.yaml").read_text()
    scenario = work / "paper_3s.yaml"
    scenario.write_text(paper.replace("duration_s: 20.0", "duration_s: 3.0")
                        .replace("../config/", str(pathlib.Path(deploy) / "config") + "/"))
    run = work / "run"
    r = subprocess.run([heli_sim, "--scenario", str(scenario), "--out", str(run), "--no-plots",
                        "-q"], capture_output=True, text=True)
    if r.returncode not in (0, 3):
        fail(f"heli-sim exit {r.returncode}: {r.stderr}")

    r = subprocess.run(["/usr/bin/python3", script, str(run)], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"plot_run.py exit {r.returncode} on a good run: {r.stderr}")
    for name in FIGURES:
        size = (run / name).stat().st_size if (run / name).exists() else 0
        if size < MIN_PNG_BYTES:
            fail(f"{name}: {size} bytes, expected a picture of at least {MIN_PNG_BYTES}")

    broken = work / "broken"
    broken.mkdir()
    shutil.copy(run / "summary.json", broken / "summary.json")
    with open(run / "timeseries.csv") as src, open(broken / "timeseries.csv", "w", newline="") as dst:
        rows = csv.reader(src)
        out = csv.writer(dst)
        header = next(rows)
        out.writerow(header)
        col = header.index("angle_est_roll_rad")
        for row in rows:
            row[col] = "nan"
            out.writerow(row)
    r = subprocess.run(["/usr/bin/python3", script, str(broken)], capture_output=True, text=True)
    if r.returncode == 0:
        fail("plot_run.py drew a run whose roll ESO estimate is all NaN")
    for part in ("eso_roll.png", "estimation error [deg]"):
        if part not in r.stderr:
            fail(f"the refusal does not name {part!r}: {r.stderr}")
    if (broken / "eso_roll.png").exists():
        fail("eso_roll.png was written although its panel is empty")
    print("integration.tools.plot_run: five figures drawn; an all-NaN panel refused by name")


if __name__ == "__main__":
    main()
