#!/usr/bin/python3
"""bench.thread_cost: services/latency_bench/thread_cost.py against stand-in services.

A stand-in is Debian's python3 started through a symlink named heli-plant (the kernel names
the process after the link), so the script finds it like the real service. One spins for the
whole window: its CPU must read a large share of a core (generous bound: CI shares two cores); one
sleeps: close to none. A command
that starts no service and a window of zero must fail with a message that says so.

Usage: thread_cost_test.py [PATH/TO/thread_cost.py]
"""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "services", "latency_bench", "thread_cost.py")
PYTHON = "/usr/bin/python3"


def totals(output):
    """{service: (switches/s, cpu %)} from the script's total lines."""
    out = {}
    for line in output.splitlines():
        f = line.split()
        if len(f) == 4 and f[1] == "total":
            out[f[0]] = (float(f[2]), float(f[3]))
    return out


class ThreadCost(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.plant = os.path.join(self.tmp.name, "heli-plant")
        os.symlink(PYTHON, self.plant)

    def run_script(self, *args):
        return subprocess.run([PYTHON, SCRIPT, *args], capture_output=True, text=True, timeout=60)

    def stand_in(self, body, seconds):
        return [self.plant, "-c", f"import time\nend = time.time() + {seconds}\n{body}"]

    def test_given_spinning_service_when_measured_then_about_one_core(self):
        # GIVEN a stand-in heli-plant that spins for 3 s
        cmd = self.stand_in("while time.time() < end: pass", 3)
        # WHEN measured over 1.5 s after 0.5 s
        r = self.run_script("--settle", "0.5", "--window", "1.5", "--", *cmd)
        # THEN it exits with the command's code and reports most of one core for heli-plant
        self.assertEqual(r.returncode, 0, r.stderr)
        t = totals(r.stdout)
        self.assertIn("heli-plant", t, r.stdout)
        self.assertGreater(t["heli-plant"][1], 10.0, r.stdout)  # generous: CI shares 2 cores
        self.assertLessEqual(t["heli-plant"][1], 105.0, r.stdout)  # one thread: at most a core

    def test_given_sleeping_service_when_measured_then_almost_no_cpu(self):
        # GIVEN a stand-in heli-plant that sleeps
        cmd = self.stand_in("time.sleep(3)", 3)
        # WHEN measured
        r = self.run_script("--settle", "0.5", "--window", "1.5", "--", *cmd)
        # THEN its CPU is near zero, far below the spinning one
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertLess(totals(r.stdout)["heli-plant"][1], 5.0, r.stdout)

    def test_given_other_run_spinning_when_measured_then_only_own_processes_count(self):
        # GIVEN a spinning heli-plant that the measured command did not start
        other = subprocess.Popen(self.stand_in("while time.time() < end: pass", 4))
        self.addCleanup(other.wait)
        # WHEN a command whose own heli-plant sleeps is measured
        r = self.run_script("--settle", "0.5", "--window", "1.5", "--", *self.stand_in(
            "time.sleep(3)", 3))
        # THEN only the sleeping one is reported
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertLess(totals(r.stdout)["heli-plant"][1], 5.0, r.stdout)

    def test_given_no_service_when_measured_then_fails_saying_so(self):
        # GIVEN a command that starts no heli service
        r = self.run_script("--settle", "0", "--window", "0.2", "--", "/bin/sleep", "1")
        # THEN a non-zero exit naming the problem
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no heli service was running", r.stderr)

    def test_given_zero_window_when_started_then_usage_error_naming_it(self):
        r = self.run_script("--window", "0", "--", "/bin/true")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--window", r.stderr)


if __name__ == "__main__":
    if len(sys.argv) > 1:
        SCRIPT = sys.argv.pop(1)
    unittest.main(verbosity=2)
