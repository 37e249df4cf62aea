#!/usr/bin/python3
"""A deployed run against the local lockstep run of the same scenario (the deploy tests).

  same_as_local.py RUN_DIR LOCAL_DIR NAME [--criteria] [--plots]

RUN_DIR's summary.json must say completed, with roll/pitch/yaw metrics and steps equal to
LOCAL_DIR's and a byte-identical timeseries.csv: the exact equality integration.distributed.
lockstep_paper holds heli-sim and lockstep to. --criteria: every criterion passed; --plots:
PNG plots written. Prints one ok or FAIL line per check; exit 1 on any FAIL.
"""
import argparse
import filecmp
import json
import pathlib
import sys

ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("run", type=pathlib.Path)
ap.add_argument("local", type=pathlib.Path)
ap.add_argument("name")
ap.add_argument("--criteria", action="store_true")
ap.add_argument("--plots", action="store_true")
args = ap.parse_args()

bad = []
try:
    run = json.loads((args.run / "summary.json").read_text())
    local = json.loads((args.local / "summary.json").read_text())
except (OSError, ValueError) as e:
    sys.exit(f"FAIL {args.name}: summary.json: {e}")
if run.get("status") != "completed":
    bad.append(f"status {run.get('status')!r}, expected 'completed'")
if args.criteria and not run.get("pass"):
    bad.append("criteria missed: " + ", ".join(f"{x['channel']}.{x['metric']}={x['value']}"
                                               for x in run.get("criteria", []) if not x.get("pass")))
for ch in ("roll", "pitch", "yaw"):
    if run.get(ch) != local.get(ch):
        bad.append(f"{ch} metrics differ from the local lockstep run: {run.get(ch)} vs {local.get(ch)}")
if run.get("steps") != local.get("steps"):
    bad.append(f"steps {run.get('steps')} vs {local.get('steps')} locally")
csv = args.run / "timeseries.csv"
if not csv.exists() or not filecmp.cmp(csv, args.local / "timeseries.csv", shallow=False):
    bad.append("timeseries.csv differs from the local lockstep run's")
pngs = sorted(p.name for p in args.run.glob("*.png"))
if args.plots and not pngs:
    bad.append("no plots (*.png) in the report")
for b in bad:
    print(f"FAIL {args.name}: {b}")
if not bad:
    extra = (", criteria passed" if args.criteria else "") + (f", plots {pngs}" if args.plots else "")
    print(f"ok   {args.name}: completed, {run['steps']} steps{extra}; metrics and timeseries.csv "
          f"identical to the local lockstep run (real-time factor {run.get('real_time_factor', 0):.2f}, "
          f"locally {local.get('real_time_factor', 0):.2f})")
sys.exit(1 if bad else 0)
