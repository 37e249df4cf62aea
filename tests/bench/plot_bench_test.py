#!/usr/bin/python3
"""bench.plot_bench: services/latency_bench/plot_bench.py on a synthetic heli-bench folder.

A generator writes, in a temporary folder, a bench.json and CSVs of heli-bench's layout
(baselines of four transports at three rates with a lost ping and a missing CSV; realtime and
lockstep system runs with missing keys and a missing samples CSV); the script must turn it into
three non-empty PNGs and exit 0, and exit 1 naming bench.json when that is missing or broken.

Usage: plot_bench_test.py [PATH/TO/plot_bench.py]    (exit 77 = skipped: no matplotlib)
"""
import importlib.util
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "services", "latency_bench", "plot_bench.py")
PYTHON = "/usr/bin/python3"  # Debian's, where python3-matplotlib lives (as heli-bench calls it)
SKIP = 77

TRANSPORTS = (("udp_socket", "plain UDP socket, 127.0.0.1", 20.0),
              ("dds_shm_datasharing", "Fast DDS, SHM transport, data-sharing", 45.0),
              ("dds_shm_copy", "Fast DDS, SHM transport, no data-sharing", 60.0),
              ("dds_udp_loopback", "Fast DDS, UDPv4 on 127.0.0.1", 80.0))
RATES = (100.0, 500.0, 1000.0)
HOPS = ("plant_to_sensors", "sensors_to_controller", "controller_to_plant",
        "supervisor_to_controller")
# Which service's samples CSV records a channel (the receiving end; the plant its own loop).
SERVICE_OF = {"plant_to_sensors": "sensors", "sensors_to_controller": "controller",
              "controller_to_plant": "plant", "supervisor_to_controller": "controller",
              "sensor_to_actuator": "plant", "loop_round": "supervisor",
              "plant_tick_lateness": "plant", "plant_period": "plant"}


# ---------------------------------------------------------------- the generator

def summary(us):
    """A heli_metrics-like latency summary [us] with its 10-per-decade log histogram."""
    xs = sorted(us)
    n = len(xs)
    if n == 0:
        return {"unit": "us", "count": 0, "min": 0, "p50": 0, "p90": 0, "p99": 0, "p99_9": 0,
                "max": 0, "mean": 0, "histogram_lo_hi_count": []}

    def q(p):
        return xs[min(n - 1, int(p * (n - 1) + 0.5))]

    bins = {}
    for x in xs:
        k = math.floor(math.log10(max(x, 1e-3)) * 10)
        bins[k] = bins.get(k, 0) + 1
    hist = [[10 ** (k / 10), 10 ** ((k + 1) / 10), c] for k, c in sorted(bins.items())]
    return {"unit": "us", "count": n, "min": xs[0], "p50": q(0.5), "p90": q(0.9),
            "p99": q(0.99), "p99_9": q(0.999), "max": xs[-1], "mean": sum(xs) / n,
            "histogram_lo_hi_count": hist}


def latency_us(rng, median):
    """Lognormal body with a rare long tail, like a loaded host."""
    x = median * math.exp(rng.gauss(0.0, 0.35))
    if rng.random() < 0.01:
        x *= rng.uniform(3.0, 30.0)
    return x


def write_baseline(out, rng, name, label, median, rate, pings, lose, write_csv):
    period_ns = int(1e9 / rate)
    t0 = 5_000_000_000_000
    rows, one_way, back, rtt, late = [], [], [], [], []
    for i in range(pings):
        planned = t0 + i * period_ns
        sent = planned + int(1e3 * (5 + rng.expovariate(1 / 15.0)))
        echo_recv = sent + int(1e3 * latency_us(rng, median))
        echo_sent = echo_recv + 150
        recv = echo_sent + int(1e3 * latency_us(rng, median))
        if i in lose:  # lost on the way back: heli-bench has no echo stamps for it
            echo_recv = echo_sent = recv = 0
        rows.append((i + 1, planned, sent, echo_recv, echo_sent, recv))
        late.append((sent - planned) * 1e-3)
        if recv:
            one_way.append((echo_recv - sent) * 1e-3)
            back.append((recv - echo_sent) * 1e-3)
            rtt.append((recv - sent) * 1e-3)
    run = f"{name}_{int(rate)}hz"
    if write_csv:
        with open(os.path.join(out, run + ".csv"), "w") as f:
            f.write("seq,planned_ns,sent_ns,echo_recv_ns,echo_sent_ns,recv_ns\n")
            f.writelines(",".join(map(str, r)) + "\n" for r in rows)
    return {"run": run, "transport": name, "transport_label": label, "rate_hz": rate,
            "csv": run + ".csv", "pings": pings, "pongs": len(rtt), "lost": pings - len(rtt),
            "one_way_ping_us": summary(one_way), "one_way_pong_us": summary(back),
            "round_trip_us": summary(rtt), "send_lateness_us": summary(late)}


def write_system(out, rng, name, label, median, rate, mode, duration_s, drop=(),
                 missing_csv=(), extra_samples=0):
    """A system run: its samples CSVs under system/<run>/ and its bench.json entry."""
    run = f"system_{name}_{int(rate)}hz_{mode}"
    rel = os.path.join("system", run)
    os.makedirs(os.path.join(out, rel), exist_ok=True)
    period_us = 1e6 / rate
    n = int(duration_s * rate)
    channels = list(HOPS) + ["sensor_to_actuator"]
    channels += ["plant_tick_lateness", "plant_period"] if mode == "realtime" else ["loop_round"]
    channels = [c for c in channels if c not in drop]
    samples = {}
    for c in channels:
        m = n + (extra_samples if c == "plant_tick_lateness" else 0)
        t = [int(i * period_us * 1e3) for i in range(m)]
        if c == "plant_tick_lateness":
            v = [3 + rng.expovariate(1 / 8.0) * (40 if rng.random() < 0.002 else 1)
                 for _ in range(m)]
        elif c == "plant_period":
            v = [period_us + rng.gauss(0, 0.02 * period_us) for _ in range(m)]
        elif c == "sensor_to_actuator":
            v = [3 * latency_us(rng, median) + 20 for _ in range(m)]
        elif c == "loop_round":
            v = [4 * latency_us(rng, median) for _ in range(m)]
        else:
            v = [latency_us(rng, median) for _ in range(m)]
        samples[c] = (t, v)
    per_service = {}
    for c, tv in samples.items():
        per_service.setdefault(SERVICE_OF[c], []).append((c, tv))
    samples_csv = {}
    for svc in ("plant", "sensors", "controller", "supervisor"):
        path = os.path.join(rel, f"{svc}.samples.csv")
        samples_csv[svc] = path
        if svc in missing_csv:
            continue
        with open(os.path.join(out, path), "w") as f:
            f.write("channel,t_ns,value_ns\n")
            for c, (t, v) in per_service.get(svc, []):
                f.writelines(f"{c},{ti},{int(vi * 1e3)}\n" for ti, vi in zip(t, v))
    entry = {"run": run, "transport": name, "transport_label": label, "mode": mode,
             "rate_hz": rate, "duration_s": duration_s, "dir": rel,
             "hops": {}, "end_to_end": {}, "loop": {},
             "cost": {"plant": {"cpu_pct": 12.5, "peak_rss_mib": 20.1, "loop_iterations": n,
                                "allocations_after_warmup": 0}},
             "ratios": {}, "samples_csv": samples_csv}
    for c, (_t, v) in samples.items():
        sec = ("hops" if c in HOPS else "end_to_end" if c in ("sensor_to_actuator", "loop_round")
               else "loop")
        entry[sec][c] = summary(v)
    if not entry["loop"]:
        del entry["loop"]  # a section may be absent altogether
    return entry


def generate(out, quick=True, big=False, rates=RATES):
    """A heli-bench folder: 4 transports x 3 rates of baselines (or the rates given), and
    system runs; big: one series past the 100k-point decimation limit of jitter.png."""
    rng = random.Random(4)
    os.makedirs(out, exist_ok=True)
    dur = 0.5 if quick else 10.0
    baselines, system = [], []
    for rate in rates:
        for name, label, median in TRANSPORTS:
            lose = {3} if (name == "dds_udp_loopback" and rate == 1000.0) else set()
            csv_ok = not (name == "dds_shm_copy" and rate == 500.0)  # bench.json histogram only
            baselines.append(write_baseline(out, rng, name, label, median, rate,
                                            int(dur * rate), lose, csv_ok))
    for rate in (r for r in (500.0, 1000.0) if r in rates):
        for name, label, median in TRANSPORTS[1:]:
            drop = ("supervisor_to_controller",) if name == "dds_shm_copy" else ()
            missing = ("plant",) if (name == "dds_udp_loopback" and rate == 500.0) else ()
            # One run past the decimation limit (100k points) of jitter.png.
            extra = 101_000 if (big and name == "dds_shm_datasharing" and rate == 1000.0) else 0
            system.append(write_system(out, rng, name, label, median, rate, "realtime", dur,
                                       drop=drop, missing_csv=missing, extra_samples=extra))
    system.append(write_system(out, rng, "dds_shm_datasharing", TRANSPORTS[1][1], 45.0, 1000.0,
                               "lockstep", dur))
    report = {"tool": "heli-bench",
              "machine": {"kernel": "Linux test", "cpu": "synthetic CPU", "cores_online": 4,
                          "fastdds_version": "2.9.1"},
              "settings": {"duration_s_per_run": dur, "rates_hz": list(rates),
                           "payload_bytes": 256, "quick": quick},
              "baselines": baselines, "system": system}
    with open(os.path.join(out, "bench.json"), "w") as f:
        json.dump(report, f, indent=1)
    return report


# ---------------------------------------------------------------- the tests

def run(out_dir):
    return subprocess.run([PYTHON, SCRIPT, out_dir], capture_output=True, text=True, timeout=300)


def load_module(path=None):
    """plot_bench.py, or `path` (its bench_data.py beside it), imported as a module."""
    path = path or SCRIPT
    name = os.path.splitext(os.path.basename(path))[0]
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


FIGS = ("latency_cdf.png", "latency_hist.png", "jitter.png")


class PlotBench(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="heli_plot_bench_")
        self.out = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def assert_figures(self, p):
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in FIGS:
            path = os.path.join(self.out, name)
            self.assertTrue(os.path.isfile(path), name)
            self.assertGreater(os.path.getsize(path), 5000, name)
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)
            self.assertIn(path, p.stdout.splitlines(), "the files written are printed")

    def test_full_folder(self):
        generate(self.out, big=True)
        self.assert_figures(run(self.out))

    def test_baselines_only(self):
        rep = generate(self.out)
        del rep["system"]
        with open(os.path.join(self.out, "bench.json"), "w") as f:
            json.dump(rep, f)
        self.assert_figures(run(self.out))

    def test_system_only_and_no_csvs(self):
        rep = generate(self.out)
        rep["baselines"] = []
        for r in rep["system"]:
            r["samples_csv"] = {"plant": "nowhere/plant.samples.csv"}  # histograms only
        with open(os.path.join(self.out, "bench.json"), "w") as f:
            json.dump(rep, f)
        self.assert_figures(run(self.out))

    def test_nothing_to_plot(self):
        with open(os.path.join(self.out, "bench.json"), "w") as f:
            json.dump({"tool": "heli-bench", "baselines": []}, f)
        self.assert_figures(run(self.out))

    def assert_rejected(self, needle):
        p = run(self.out)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertIn(os.path.join(self.out, "bench.json"), p.stderr)
        self.assertIn(needle, p.stderr)
        for name in FIGS:
            self.assertFalse(os.path.exists(os.path.join(self.out, name)), name)

    def test_missing_bench_json(self):
        self.assert_rejected("not found")

    def test_broken_bench_json(self):
        generate(self.out)
        path = os.path.join(self.out, "bench.json")
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text[: len(text) // 2])  # a run cut short
        self.assert_rejected("not valid JSON")

    def test_invalid_entry_named(self):
        rep = generate(self.out)
        del rep["baselines"][2]["rate_hz"]
        rep["system"][1]["hops"]["plant_to_sensors"]["p99"] = "fast"
        with open(os.path.join(self.out, "bench.json"), "w") as f:
            json.dump(rep, f)
        self.assert_rejected("baselines[2].rate_hz")

    def test_invalid_summary_named(self):
        rep = generate(self.out)
        rep["system"][1]["hops"]["plant_to_sensors"]["p99"] = "fast"
        with open(os.path.join(self.out, "bench.json"), "w") as f:
            json.dump(rep, f)
        self.assert_rejected("system[1].hops.plant_to_sensors.p99")

    def test_not_an_object(self):
        with open(os.path.join(self.out, "bench.json"), "w") as f:
            json.dump([1, 2], f)
        self.assert_rejected("top level must be an object")

    def test_one_rate_legends_and_title_fit(self):
        # GIVEN a --quick folder: one rate, so every curve and both legends share one panel
        generate(self.out, rates=(1000.0,))
        mod = load_module()
        figs = []
        close = mod.plt.close
        # Keep the figure instead of closing it (pyplot is shared: keep only figures).
        mod.plt.close = lambda f=None: figs.append(f) if hasattr(f, "canvas") else close(f)
        try:
            # WHEN latency_cdf.png is drawn
            mod.plot_cdf(mod.Data(self.out, mod.load_report(self.out)),
                         os.path.join(self.out, "latency_cdf.png"))
        finally:
            mod.plt.close = close
        fig = figs[0]
        renderer = fig.canvas.get_renderer()
        # THEN the two legends do not overlap, and they and the title lie inside the figure
        a, b = (leg.get_window_extent(renderer) for leg in fig.legends)
        self.assertFalse(a.overlaps(b), f"legends overlap: {a} and {b}")
        page = fig.bbox
        for box in (a, b, fig._suptitle.get_window_extent(renderer)):
            self.assertGreaterEqual(box.x0, page.x0 - 1, box)
            self.assertLessEqual(box.x1, page.x1 + 1, box)
            self.assertGreaterEqual(box.y0, page.y0 - 1, box)
            self.assertLessEqual(box.y1, page.y1 + 1, box)
        close(fig)

    def test_usage(self):
        p = subprocess.run([PYTHON, SCRIPT], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("Usage", p.stderr)


class Helpers(unittest.TestCase):
    """The script's sample handling (bench_data.py beside it), imported as a module."""

    @classmethod
    def setUpClass(cls):
        cls.pb = load_module(os.path.join(os.path.dirname(SCRIPT), "bench_data.py"))

    def test_lost_ping_left_out_of_one_way(self):
        with tempfile.TemporaryDirectory() as out:
            rep = generate(out)
            b = next(b for b in rep["baselines"]
                     if b["transport"] == "dds_udp_loopback" and b["rate_hz"] == 1000.0)
            self.assertEqual(b["lost"], 1)
            data = self.pb.Data(out, self.pb.load_report(out))
            x = data.baseline_one_way(b)
            self.assertEqual(x.size, b["pongs"])
            self.assertAlmostEqual(float(x.max()), b["one_way_ping_us"]["max"], places=3)
            t, late = data.baseline_send_lateness(b)
            self.assertEqual(t.size, b["pings"])  # every ping was sent, lost or not
            self.assertEqual(t[0], 0.0)
            r = next(r for r in rep["system"] if r["transport"] == "dds_shm_copy")
            self.assertIsNone(self.pb.run_summary(r, "supervisor_to_controller"))
            t, v = data.system_channel(r, "controller_to_plant")
            self.assertEqual(v.size, r["hops"]["controller_to_plant"]["count"])

    def test_decimation_keeps_spikes(self):
        np = self.pb.np
        t = np.arange(250_000, dtype=float)
        v = np.ones_like(t)
        v[123_457] = 1e4
        v[7] = -5.0
        tt, vv, thinned = self.pb.decimate(t, v)
        self.assertTrue(thinned)
        self.assertLessEqual(tt.size, self.pb.MAX_SCATTER)
        self.assertEqual(vv.max(), 1e4)
        self.assertEqual(vv.min(), -5.0)
        self.assertTrue(np.all(np.diff(tt) > 0))
        self.assertFalse(self.pb.decimate(t[:10], v[:10])[2])

    def test_ccdf(self):
        np = self.pb.np
        x, y = self.pb.ccdf_from_samples(np.arange(1.0, 200_001.0))
        self.assertLessEqual(x.size, self.pb.MAX_CDF_POINTS + 200)
        self.assertEqual(y[0], 1.0)
        self.assertEqual(x[-1], 200_000.0)
        self.assertAlmostEqual(y[-1], 1 / 200_000)
        self.assertTrue(np.all(np.diff(y) < 0))
        s = summary([1.0, 2.0, 2.0, 50.0])
        hx, hy = self.pb.ccdf_from_histogram(s)
        self.assertEqual(hy[0], 1.0)
        self.assertEqual(hx[0], 1.0)
        self.assertEqual(hx[-1], 50.0)
        self.assertTrue(np.all(np.diff(hy) <= 0))
        self.assertIsNone(self.pb.ccdf_from_histogram(summary([])))


def main():
    global SCRIPT
    args = sys.argv[1:]
    if args and not args[0].startswith("-"):
        SCRIPT = os.path.abspath(args.pop(0))
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
    except ImportError as e:
        print(f"SKIP: {e} (install python3-matplotlib)")
        return SKIP
    if not os.path.isfile(SCRIPT):
        print(f"{SCRIPT}: not found", file=sys.stderr)
        return 1
    prog = unittest.main(argv=[sys.argv[0]] + args, exit=False, verbosity=2)
    return 0 if prog.result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
