#!/usr/bin/python3
"""bench.json of one heli-bench output folder, for plot_bench.py: loading and validation, the
runs it holds (transports, rates, summaries) and the latency curves drawn from their samples
(complementary CDFs, min/max decimation). Needs numpy; draws nothing."""
import csv
import json
import math
import os
import sys

import numpy as np

# Transports in the order heli-bench runs them; others (future ones) follow, sorted.
TRANSPORT_ORDER = ("udp_socket", "dds_shm_datasharing", "dds_shm_copy", "dds_udp_loopback")
TRANSPORT_COLOUR = {"udp_socket": "black", "dds_shm_datasharing": "tab:blue",
                    "dds_shm_copy": "tab:green", "dds_udp_loopback": "tab:red"}
SPARE_COLOURS = ("tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")

# Latency quantities of the CDF and histogram figures: key, label, line style, width.
BASELINE_Q = ("baseline", "baseline one-way (ping)", "-", 1.3)
HOP_QS = (
    ("plant_to_sensors", "hop plant → sensors", (0, (5, 2)), 1.3),
    ("sensors_to_controller", "hop sensors → controller", "-.", 1.3),
    ("controller_to_plant", "hop controller → plant", ":", 1.7),
    ("supervisor_to_controller", "hop supervisor → controller", (0, (3, 1, 1, 1, 1, 1)), 1.3),
)
E2E_Q = ("sensor_to_actuator", "end to end sensor → actuator", (0, (10, 2)), 2.4)
QUANTITIES = (BASELINE_Q,) + HOP_QS + (E2E_Q,)

MAX_SCATTER = 100_000  # points per time series before min/max decimation
MAX_CDF_POINTS = 4_000  # vertices per CDF curve (tail kept in full)

class Invalid(Exception):
    """bench.json is not what heli-bench writes; the message says where and what."""


# ---------------------------------------------------------------- loading and validation

def _num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_summary(s, where):
    if not isinstance(s, dict):
        raise Invalid(f"{where}: a latency summary must be an object, got {type(s).__name__}")
    for key in ("count", "min", "p50", "p99", "max"):
        if not _num(s.get(key)):
            raise Invalid(f"{where}.{key}: missing or not a number")
    hist = s.get("histogram_lo_hi_count", [])
    if not isinstance(hist, list):
        raise Invalid(f"{where}.histogram_lo_hi_count: must be a list of [lo, hi, count]")
    for i, b in enumerate(hist):
        if not (isinstance(b, list) and len(b) == 3 and all(_num(x) for x in b)):
            raise Invalid(f"{where}.histogram_lo_hi_count[{i}]: must be [lo, hi, count] numbers")


def check_run(r, where, section_keys):
    if not isinstance(r, dict):
        raise Invalid(f"{where}: must be an object, got {type(r).__name__}")
    if not isinstance(r.get("transport"), str) or not r["transport"]:
        raise Invalid(f"{where}.transport: missing or not a string")
    if not _num(r.get("rate_hz")) or r["rate_hz"] <= 0:
        raise Invalid(f"{where}.rate_hz: missing or not a positive number")
    for key in section_keys:
        if key not in r:
            continue
        sec = r[key]
        if not isinstance(sec, dict):
            raise Invalid(f"{where}.{key}: must be an object")
        for name, s in sec.items():
            check_summary(s, f"{where}.{key}.{name}")


def load_report(out_dir):
    path = os.path.join(out_dir, "bench.json")
    if not os.path.isfile(path):
        raise Invalid(f"{path}: not found (is {out_dir} a heli-bench output folder?)")
    try:
        with open(path, encoding="utf-8") as f:
            rep = json.load(f)
    except json.JSONDecodeError as e:
        raise Invalid(f"{path}: not valid JSON: {e}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise Invalid(f"{path}: cannot read: {e}") from None
    try:
        if not isinstance(rep, dict):
            raise Invalid(f"top level must be an object, got {type(rep).__name__}")
        if rep.get("tool", "heli-bench") != "heli-bench":
            raise Invalid(f"tool is {rep.get('tool')!r}, expected 'heli-bench'")
        for section in ("baselines", "system"):
            if section in rep and not isinstance(rep[section], list):
                raise Invalid(f"{section}: must be a list")
        for i, b in enumerate(rep.get("baselines", [])):
            check_run(b, f"baselines[{i}]", ())
            for key in ("one_way_ping_us", "send_lateness_us"):
                if key in b:
                    check_summary(b[key], f"baselines[{i}].{key}")
        for i, r in enumerate(rep.get("system", [])):
            check_run(r, f"system[{i}]", ("hops", "end_to_end", "loop"))
            if "samples_csv" in r and not isinstance(r["samples_csv"], dict):
                raise Invalid(f"system[{i}].samples_csv: must be an object service -> path")
    except Invalid as e:
        raise Invalid(f"{path}: {e}") from None
    return rep


def warn(msg):
    print(f"plot_bench: warning: {msg}", file=sys.stderr)


def read_baseline_csv(path):
    """Columns of a baseline CSV as int64 arrays, or None (with a warning) if unusable."""
    if not os.path.isfile(path):
        return None
    want = ("seq", "planned_ns", "sent_ns", "echo_recv_ns", "echo_sent_ns", "recv_ns")
    try:
        with open(path, encoding="utf-8") as f:
            header = f.readline().strip().split(",")
            if tuple(header) != want:
                warn(f"{path}: header {','.join(header)!r}, expected {','.join(want)!r}; ignored")
                return None
            data = np.loadtxt(f, delimiter=",", dtype=np.int64, ndmin=2)
    except (OSError, ValueError) as e:
        warn(f"{path}: unreadable ({e}); ignored")
        return None
    if data.shape[0] == 0:
        return None
    return {k: data[:, i] for i, k in enumerate(want)}


def read_samples_csv(path):
    """{channel: (t_s, value_us)} of a system samples CSV, or None if unusable."""
    if not os.path.isfile(path):
        return None
    chans = {}
    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = csv.reader(f)
            header = next(rows, None)
            if header != ["channel", "t_ns", "value_ns"]:
                warn(f"{path}: header {header!r}, expected channel,t_ns,value_ns; ignored")
                return None
            for n, row in enumerate(rows, start=2):
                if not row:
                    continue
                if len(row) != 3:
                    warn(f"{path}:{n}: {len(row)} fields, expected 3; row ignored")
                    continue
                try:
                    t, v = int(row[1]), int(row[2])
                except ValueError:
                    warn(f"{path}:{n}: not integers; row ignored")
                    continue
                ts, vs = chans.setdefault(row[0], ([], []))
                ts.append(t)
                vs.append(v)
    except (OSError, UnicodeDecodeError) as e:
        warn(f"{path}: unreadable ({e}); ignored")
        return None
    return {c: (np.asarray(ts, dtype=np.float64) * 1e-9, np.asarray(vs, dtype=np.float64) * 1e-3)
            for c, (ts, vs) in chans.items()}


class Data:
    """bench.json plus the samples of its CSVs, each read once."""

    def __init__(self, out_dir, rep):
        self.out_dir = out_dir
        self.rep = rep
        self.baselines = rep.get("baselines", [])
        self.system = rep.get("system", [])
        self._base_csv = {}
        self._samples = {}

    def baseline_csv(self, b):
        name = b.get("csv")
        if not isinstance(name, str) or not name:
            return None
        if name not in self._base_csv:
            self._base_csv[name] = read_baseline_csv(os.path.join(self.out_dir, name))
        return self._base_csv[name]

    def baseline_one_way(self, b):
        """One-way ping latency [us] of every answered ping (as heli-bench counts it)."""
        d = self.baseline_csv(b)
        if d is None:
            return None
        ok = (d["recv_ns"] != 0) & (d["echo_recv_ns"] != 0)
        return (d["echo_recv_ns"][ok] - d["sent_ns"][ok]).astype(np.float64) * 1e-3

    def baseline_send_lateness(self, b):
        """(planned time since the first ping [s], sent - planned [us]) of every ping."""
        d = self.baseline_csv(b)
        if d is None:
            return None
        t = (d["planned_ns"] - d["planned_ns"][0]).astype(np.float64) * 1e-9
        return t, (d["sent_ns"] - d["planned_ns"]).astype(np.float64) * 1e-3

    def system_channel(self, r, channel, expected_count=None):
        """(t_s, value_us) of one channel of a system run, from whichever samples CSV has it."""
        found = []
        for _service, rel in (r.get("samples_csv") or {}).items():
            if not isinstance(rel, str):
                continue
            if rel not in self._samples:
                self._samples[rel] = read_samples_csv(os.path.join(self.out_dir, rel))
            chans = self._samples[rel]
            if chans and channel in chans and chans[channel][0].size:
                found.append(chans[channel])
        if not found:
            return None
        if expected_count is not None:  # two services recording it: the one bench.json counted
            return min(found, key=lambda tv: abs(tv[0].size - expected_count))
        return found[0]


def run_summary(r, channel):
    for sec in ("hops", "end_to_end", "loop"):
        s = (r.get(sec) or {}).get(channel)
        if s is not None:
            return s
    return None


def transports_of(runs):
    names = {r["transport"] for r in runs}
    known = [t for t in TRANSPORT_ORDER if t in names]
    return known + sorted(names - set(known))


def colours_for(transports):
    spare = iter(SPARE_COLOURS * 4)
    return {t: TRANSPORT_COLOUR.get(t) or next(spare) for t in transports}


def labels_for(runs):
    lab = {}
    for r in runs:
        lab.setdefault(r["transport"], r.get("transport_label") or r["transport"])
    return lab


def same_rate(a, b):
    return abs(a - b) <= 1e-6 * max(a, b)


def rates_of(runs):
    rates = []
    for r in runs:
        if not any(same_rate(r["rate_hz"], x) for x in rates):
            rates.append(float(r["rate_hz"]))
    return sorted(rates)


def realtime_runs(data):
    return [r for r in data.system if r.get("mode") == "realtime"]


def pick(runs, transport, rate, what):
    """The run of that transport and rate (the first one if there are several)."""
    match = [r for r in runs if r["transport"] == transport and same_rate(r["rate_hz"], rate)]
    if len(match) > 1:
        warn(f"{len(match)} {what} runs of {transport} at {rate:g} Hz; plotting "
             f"{match[0].get('run', 'the first')}")
    return match[0] if match else None


def fmt_rate(rate):
    return f"{rate:g} Hz"


def fmt_us(v):
    return f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"


def header(rep):
    m = rep.get("machine") or {}
    s = rep.get("settings") or {}
    bits = [m.get("cpu"), m.get("kernel"),
            f"{m['cores_online']} cores" if "cores_online" in m else None,
            f"Fast DDS {m['fastdds_version']}" if "fastdds_version" in m else None,
            f"{s['duration_s_per_run']:g} s per baseline run"
            if _num(s.get("duration_s_per_run")) else None,
            "--quick" if s.get("quick") else None]
    return " · ".join(b for b in bits if b)


# ---------------------------------------------------------------- curves

def ccdf_from_samples(x):
    """Sorted x and the fraction of samples >= each, thinned to MAX_CDF_POINTS (tail kept)."""
    x = np.sort(x[np.isfinite(x)])
    n = x.size
    if n == 0:
        return None
    y = (n - np.arange(n)) / n
    if n > MAX_CDF_POINTS:
        idx = np.unique(np.concatenate([
            np.linspace(0, n - 1, MAX_CDF_POINTS // 2).round().astype(np.int64),
            (n - np.geomspace(1, n, MAX_CDF_POINTS // 2)).round().astype(np.int64),
            np.arange(max(0, n - 200), n)]))
        idx = idx[(idx >= 0) & (idx < n)]
        x, y = x[idx], y[idx]
    return x, y


def ccdf_from_histogram(s):
    """Bin lower edges (the first clamped to min) and the fraction of samples at or above."""
    bins = [b for b in s.get("histogram_lo_hi_count", []) if b[2] > 0]
    total = sum(b[2] for b in bins)
    if total <= 0:
        return None
    xs, ys = [], []
    above = total
    for lo, _hi, c in bins:
        xs.append(max(lo, s["min"]))
        ys.append(above / total)
        above -= c
    xs.append(s["max"])  # the largest sample: the last bin's share is still above
    ys.append(bins[-1][2] / total)
    return np.asarray(xs), np.asarray(ys)


def positive(x):
    return x[np.isfinite(x) & (x > 0)]


def decimate(t, v, limit=MAX_SCATTER):
    """At most `limit` points of a time series: per bucket its min and max, so spikes survive."""
    n = t.size
    if n <= limit:
        return t, v, False
    buckets = limit // 2
    edges = np.linspace(0, n, buckets + 1).astype(np.int64)
    keep = []
    for a, b in zip(edges[:-1], edges[1:]):
        if b > a:
            seg = v[a:b]
            keep.append(a + int(np.argmin(seg)))
            keep.append(a + int(np.argmax(seg)))
    keep = np.unique(np.asarray(keep, dtype=np.int64))
    return t[keep], v[keep], True


def latency_series(data, rate):
    """Every latency quantity at one rate: (transport, quantity key, samples or None, summary)."""
    out = []
    for t in transports_of(data.baselines + data.system):
        b = pick(data.baselines, t, rate, "baseline")
        if b is not None and "one_way_ping_us" in b:
            out.append((t, "baseline", data.baseline_one_way(b), b["one_way_ping_us"], b))
        r = pick(realtime_runs(data), t, rate, "realtime system")
        if r is None:
            continue
        for key, *_ in HOP_QS + (E2E_Q,):
            s = run_summary(r, key)
            if s is None:
                continue
            tv = data.system_channel(r, key, s.get("count"))
            out.append((t, key, None if tv is None else tv[1], s, r))
    return out
