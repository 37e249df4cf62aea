#!/usr/bin/env python3
"""Checks what ./deploy/run.sh printed against the summary.json of the same run.

Usage: results_table_check.py OUTPUT.txt SUMMARY.json EXIT_CODE

The output must be at most 40 lines and end with the results table; every cell of the table
must equal summary.json's figure at the decimals shown (the criterion's value, limit and pass
where the scenario has one), the verdict and status must be summary.json's, and the exit code
0 exactly when the summary says pass (3 otherwise). Exits 1 naming each mismatch.
"""
import json
import re
import sys

MAX_LINES = 40
CHANNELS = ("roll", "pitch", "yaw")
# The table's row labels and the summary.json metric each one shows.
LABELS = {
    "overshoot [%]": "overshoot_pct",
    "settling, 2 % [s]": "settling_time_s",
    "steady-state error [deg]": "steady_state_error_deg",
    "ESO rms error [deg]": "eso_rms_error_deg",
    "rise 10-90 % [s]": "rise_time_s",
    "coupling [%]": "coupling_pct",
    "rms error [deg]": "rms_error_deg",
    "max error [deg]": "max_error_deg",
    "disturbance peak [deg]": "disturbance_peak_deg",
    "disturbance recovery [s]": "disturbance_recovery_s",
    "disturbance IAE [deg s]": "disturbance_iae_deg_s",
}
# Per-disturbance fields whose worst a disturbance row shows when no criterion names it.
DISTURBANCE_FIELDS = {"disturbance_peak_deg": "peak_deviation_deg",
                      "disturbance_iae_deg_s": "iae_deg_s"}
CELL = re.compile(r"(-?\d+\.\d+|never|-)(?: \(<=([^)]+)\) (pass|FAIL))?")
ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")

errors = []


def fail(msg):
    errors.append(msg)


def decimals(metric):
    return 2 if metric.endswith("_pct") else 3


def expected_plain(summary, channel, metric):
    ch = summary.get(channel, {})
    if metric in DISTURBANCE_FIELDS:
        values = [d[DISTURBANCE_FIELDS[metric]] for d in ch.get("disturbances", [])
                  if d.get(DISTURBANCE_FIELDS[metric]) is not None]
        return max(values) if values else None
    return ch.get(metric)


def check_value(where, shown, want, metric):
    if want is None:
        if shown not in ("-", "never"):
            fail(f"{where}: table shows {shown}, summary.json has none")
        return
    if shown in ("-", "never"):
        fail(f"{where}: table shows {shown}, summary.json has {want}")
        return
    tol = 0.5 * 10 ** -decimals(metric) + 1e-9
    if abs(float(shown) - want) > tol:
        fail(f"{where}: table shows {shown}, summary.json has {want}")


def main():
    out_file, summary_file, rc = sys.argv[1], sys.argv[2], int(sys.argv[3])
    lines = [ANSI.sub("", line).rstrip("\r") for line in open(out_file).read().splitlines()]
    summary = json.load(open(summary_file))
    if len(lines) > MAX_LINES:
        fail(f"{len(lines)} lines printed, at most {MAX_LINES} expected")
    starts = [i for i, line in enumerate(lines) if line.startswith("run '")]
    if not starts:
        fail("no results table (no line starting \"run '\")")
        return
    table = lines[starts[-1]:]
    if not table[-1].startswith("logs:"):
        fail(f"the output does not end with the table's last line (logs:), but with: {table[-1]}")
    if table[0] != f"run '{summary['scenario']}', preset '{summary['preset']}'":
        fail(f"title {table[0]!r} does not name scenario {summary['scenario']} and preset "
             f"{summary['preset']}")
    if table[1].split() != list(CHANNELS):
        fail(f"column header {table[1]!r}")
    criteria = {(c["channel"], c["metric"]): c for c in summary["criteria"]}
    shown_metrics = set()
    for line in table[2:]:
        label = line[:26].strip()
        if label not in LABELS:
            break
        metric = LABELS[label]
        shown_metrics.add(metric)
        cells = CELL.findall(line[26:])
        if len(cells) != len(CHANNELS):
            fail(f"row {label!r}: {len(cells)} cells in {line!r}")
            continue
        for channel, (value, limit, mark) in zip(CHANNELS, cells):
            where = f"{channel} {metric}"
            crit = criteria.get((channel, metric))
            if crit is None:
                if mark:
                    fail(f"{where}: marked {mark} but the scenario has no such criterion")
                check_value(where, value, expected_plain(summary, channel, metric), metric)
                continue
            if not mark:
                fail(f"{where}: criterion <= {crit['max']} not shown")
                continue
            if float(limit) != crit["max"]:
                fail(f"{where}: limit {limit} shown, summary.json's is {crit['max']}")
            if (mark == "pass") != crit["pass"]:
                fail(f"{where}: {mark} shown, summary.json's pass is {crit['pass']}")
            check_value(where, value, crit["value"], metric)
    for channel, metric in criteria:
        if metric not in shown_metrics:
            fail(f"criterion {channel}.{metric} has no row in the table")
    verdict = next((line for line in table if line.startswith("verdict:")), "")
    if verdict.startswith("verdict: PASS") != summary["pass"]:
        fail(f"{verdict!r} but summary.json's pass is {summary['pass']}")
    missed = sum(1 for c in summary["criteria"] if not c["pass"])
    if missed and f"{missed} of {len(summary['criteria'])} criteria missed" not in verdict:
        fail(f"{verdict!r} does not count {missed} of {len(summary['criteria'])} missed")
    status = next((line for line in table if line.startswith("status:")), "")
    if not status.startswith(f"status:  {summary['status']}"):
        fail(f"{status!r} but summary.json's status is {summary['status']}")
    if (rc == 0) != summary["pass"] or (rc != 0 and rc != 3):
        fail(f"exit code {rc} for pass = {summary['pass']} (0 when passed, 3 otherwise)")


main()
if errors:
    print(f"{sys.argv[1]}:", file=sys.stderr)
    for e in errors:
        print("  " + e, file=sys.stderr)
    sys.exit(1)
print(f"{sys.argv[1]}: table equals {sys.argv[2]}")
