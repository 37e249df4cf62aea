#!/usr/bin/env python3
"""integration.study.resume: a study stopped part-way and resumed writes what one
uninterrupted study writes.

GIVEN the tiny study flown once through (the reference runs.csv)
WHEN the same study is stopped by SIGINT once its first progress line is logged
THEN it exits 130 with the runs it began in runs.csv (more than none, fewer than all) and no
report; AND --resume exits 0, its runs.csv equals the reference byte for byte and its
stats.json the reference's (wall time aside), its command without --resume; AND a runs.csv
cut to its first rows by hand resumes to the same file; AND --resume without a runs.csv exits 1
naming it.

Usage: resume_test.py HELI_STUDY STUDY_YAML WORK_DIR
"""
import json
import pathlib
import shutil
import signal
import subprocess
import sys

RUNS = "12"  # seeds per cell: runs enough that SIGINT lands while they fly
WAIT_S = 300  # safety net only


def fail(msg):
    print(f"integration.study.resume: {msg}", file=sys.stderr)
    sys.exit(1)


JOBS = "2"  # fixed: with one run under way per core, SIGINT must land before the last begins


def study(exe, plan, out, *extra):
    return subprocess.run([exe, "--study", plan, "--out", str(out), "--runs", RUNS, "--jobs",
                           JOBS, "--no-plots", *extra], capture_output=True, text=True,
                          timeout=WAIT_S)


def stats_of(folder):
    """stats.json less what differs between two runs of a study: the wall time, and the
    command (its --out differs here)."""
    s = json.loads((folder / "stats.json").read_text())
    s.pop("wall_time_s", None)
    return s, s.pop("command", "")


def main():
    exe, plan, work = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    ref = work / "reference"
    r = study(exe, plan, ref)
    if r.returncode != 0:
        fail(f"reference study exit {r.returncode}: {r.stderr}")
    reference = (ref / "runs.csv").read_bytes()
    total = reference.count(b"\n") - 1

    # Stopped by SIGINT once its first progress line is on its terminal (stderr).
    out = work / "stopped"
    p = subprocess.Popen([exe, "--study", plan, "--out", str(out), "--runs", RUNS, "--jobs", JOBS,
                          "--no-plots"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    err = ""
    for line in p.stderr:
        err += line
        if " runs (" in line:
            break
    p.send_signal(signal.SIGINT)
    err += p.stderr.read()
    p.wait(timeout=WAIT_S)
    if p.returncode != 130:
        fail(f"stopped study exit {p.returncode}, expected 130: {err}")
    kept = (out / "runs.csv").read_bytes().count(b"\n") - 1
    if not 0 < kept < total:
        fail(f"the stopped study kept {kept} of {total} runs: expected some, not all")
    if (out / "report.md").exists():
        fail("a stopped study wrote a report")
    if "--resume" not in err:
        fail(f"the stopped study does not say how to continue: {err}")
    r = study(exe, plan, out, "--resume")
    if r.returncode != 0:
        fail(f"--resume exit {r.returncode}: {r.stderr}")
    if (out / "runs.csv").read_bytes() != reference:
        fail("runs.csv after --resume differs from the uninterrupted study's")
    (resumed, command), (reference_stats, _) = stats_of(out), stats_of(ref)
    if resumed != reference_stats:
        fail("stats.json after --resume differs from the uninterrupted study's (wall time aside)")
    if "--resume" in command:
        fail(f"the resumed report gives '{command}' as the command that regenerates it")

    # A runs.csv cut by hand to its header and first rows.
    cut = work / "cut"
    cut.mkdir()
    lines = reference.splitlines(keepends=True)
    (cut / "runs.csv").write_bytes(b"".join(lines[: 1 + total // 3]))
    r = study(exe, plan, cut, "--resume")
    if r.returncode != 0 or (cut / "runs.csv").read_bytes() != reference:
        fail(f"a cut runs.csv did not resume to the reference (exit {r.returncode}): {r.stderr}")

    # Nothing to resume.
    empty = work / "empty"
    r = study(exe, plan, empty, "--resume")
    if r.returncode != 1 or "runs.csv" not in r.stderr:
        fail(f"--resume without runs.csv: exit {r.returncode}, {r.stderr}")
    print(f"integration.study.resume: stopped with {kept} of {total} runs, resumed to the "
          "reference byte for byte; a cut file likewise")


if __name__ == "__main__":
    main()
