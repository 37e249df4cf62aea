#!/usr/bin/python3
"""Per-thread CPU and context switches of the heli services during a run (README, Benchmarks).

Starts COMMAND (normally heli-launch in realtime), waits --settle seconds, then reads every
thread of the heli-plant, heli-sensors, heli-controller and heli-supervisor processes that
COMMAND started (not those of another run) from /proc over a
--window of seconds: CPU (utime + stime, % of one core) and context switches per second
(voluntary + involuntary). With --perf (needs perf and root or perf_event_paranoid <= 1) it
also records call stacks for a few seconds afterwards and names each thread's role from what
it runs: the loop thread (our code), a data-sharing listener, the event (timer) thread, a
transport receive thread.

  thread_cost.py [--settle S] [--window S] [--perf] -- COMMAND...
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys
import tempfile
import time

SERVICES = ("heli-plant", "heli-sensors", "heli-controller", "heli-supervisor")
# Fast DDS 2.9 symbols that identify a thread's role, by priority within one call stack: a
# listener or the loop also call into ResourceEvent (they restart deadline timers), the event
# thread never runs the listener or our code.
ROLES = (
    ("DataSharingListener", "data-sharing listener"),
    ("heli::", "loop"),
    ("SharedMemChannelResource", "SHM receive"),
    ("UDPChannelResource", "UDP receive"),
    ("ResourceEvent", "event (timers)"),
)


def parent_of(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return int(f.read().rsplit(")", 1)[1].split()[1])
    except (OSError, ValueError, IndexError):
        return 0


def descends_from(pid, root):
    while pid > 1:
        if pid == root:
            return True
        pid = parent_of(pid)
    return False


def pids_of(name, root):
    """The processes called `name` started by `root` (another run on the host is left out)."""
    out = subprocess.run(["pgrep", "-x", name], capture_output=True, text=True).stdout
    return [int(p) for p in out.split() if descends_from(int(p), root)]


def read_threads(root):
    """{(service, pid, tid): (switches, cpu_ticks)} for every thread of the services."""
    snap = {}
    for name in SERVICES:
        for pid in pids_of(name, root):
            for task in glob.glob(f"/proc/{pid}/task/*"):
                tid = int(os.path.basename(task))
                try:
                    with open(task + "/stat") as f:
                        fields = f.read().rsplit(")", 1)[1].split()
                    with open(task + "/status") as f:
                        status = dict(
                            line.split(":\t", 1) for line in f.read().splitlines() if ":\t" in line
                        )
                except OSError:
                    continue  # the thread ended between listing and reading
                switches = int(status["voluntary_ctxt_switches"]) + int(
                    status["nonvoluntary_ctxt_switches"]
                )
                snap[(name, pid, tid)] = (switches, int(fields[11]) + int(fields[12]))
    return snap


def roles_from_perf(pids, seconds):
    """{tid: role} from a short perf record of the services' threads."""
    if shutil.which("perf") is None:
        print("thread_cost: perf not found, roles left out", file=sys.stderr)
        return {}
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "perf.data")
        subprocess.run(
            ["perf", "record", "-q", "-F", "2000", "-g", "-p", ",".join(map(str, pids)),
             "-o", data, "--", "sleep", str(seconds)],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False,
        )
        script = subprocess.run(
            ["perf", "script", "-i", data, "-F", "tid,ip,sym"],
            capture_output=True, text=True, check=False,
        ).stdout
    votes = {}  # tid -> {role: stacks}

    def vote(tid, stack):
        for needle, role in ROLES:
            if any(needle in frame for frame in stack):
                counts = votes.setdefault(tid, {})
                counts[role] = counts.get(role, 0) + 1
                return

    tid, stack = None, []
    for line in script.splitlines() + [""]:
        head = line.strip()
        if head.isdigit() or not head:
            if tid is not None:
                vote(tid, stack)
            tid, stack = (int(head), []) if head.isdigit() else (None, [])
        else:
            stack.append(head)
    roles = {t: max(c, key=c.get) for t, c in votes.items()}
    return roles


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--settle", type=float, default=6.0, help="[s] wait before measuring")
    ap.add_argument("--window", type=float, default=5.0, help="[s] measurement window")
    ap.add_argument("--perf", action="store_true", help="name each thread's role with perf")
    ap.add_argument("command", nargs="+", help="the run, e.g. build/bin/heli-launch ...")
    args = ap.parse_args()
    if args.window <= 0 or args.settle < 0:
        ap.error(f"--window must be > 0 and --settle >= 0, got {args.window} and {args.settle}")

    run = subprocess.Popen(args.command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(args.settle)
        before = read_threads(run.pid)
        t0 = time.monotonic()
        time.sleep(args.window)
        after = read_threads(run.pid)
        wall = time.monotonic() - t0
        if not after:
            sys.exit("thread_cost: no heli service was running during the window")
        pids = sorted({pid for (_, pid, _) in after})
        roles = roles_from_perf(pids, 3) if args.perf else {}
    finally:
        run.wait()

    ticks = os.sysconf("SC_CLK_TCK")
    totals = {}
    print(f"{'service':16s} {'tid':>7s} {'role':22s} {'switches/s':>10s} {'CPU % core':>10s}")
    for key in sorted(after):
        if key not in before:
            continue
        name, _, tid = key
        sw = (after[key][0] - before[key][0]) / wall
        cpu = 100.0 * (after[key][1] - before[key][1]) / ticks / wall
        tot = totals.setdefault(name, [0.0, 0.0])
        tot[0] += sw
        tot[1] += cpu
        if sw < 20 and cpu < 0.1:
            continue  # idle threads (discovery, logging)
        print(f"{name:16s} {tid:7d} {roles.get(tid, '-'):22s} {sw:10.0f} {cpu:10.1f}")
    for name, (sw, cpu) in totals.items():
        print(f"{name:16s} {'total':>7s} {'':22s} {sw:10.0f} {cpu:10.1f}")
    return run.returncode


if __name__ == "__main__":
    sys.exit(main())
