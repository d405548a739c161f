#!/usr/bin/env python3
"""scripts/solve-traces.py: the early-stop replay on known traces, and its errors."""
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "solve-traces.py")
spec = importlib.util.spec_from_file_location("solve_traces", SCRIPT)
st = importlib.util.module_from_spec(spec)
spec.loader.exec_module(st)


def summary(evaluations):
    return {"format": "corvid-lgp-summary/1", "evaluations": evaluations}


class Rules(unittest.TestCase):
    def test_progress_rule_matches_the_adapter(self):
        # The C++ test Solver.EarlyStopsEndAnUnreachableSolveWhereTheirRuleSays: a violation
        # that stays at 1 after a start of 1.25, K = 3, stops after iteration 5.
        self.assertEqual(st.stop_at([1.25] + [1.0] * 20, 3, 0.5, 1e-2), 5)
        # Halving within the window, or falling below the threshold, keeps it going.
        self.assertIsNone(st.stop_at([8, 4, 2, 1, 0.5, 0.25, 0.125, 0.06], 3, 0.5, 1e-2))
        self.assertIsNone(st.stop_at([1, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3], 3, 0.5, 1e-2))

    def test_schedule_uses_the_smallest_violation_so_far(self):
        sched = [(7, 2.0), (4, 0.5)]
        self.assertEqual(st.schedule_stop([1.25] + [1.0] * 10, sched), 4)
        # 0.4 at iteration 1 is below 0.5: later jumps do not count.
        self.assertIsNone(st.schedule_stop([1.25, 0.4, 5, 5, 5, 5, 5, 5], sched))
        self.assertEqual(st.parse_schedule("20:1,40:0.3"), [(20, 1.0), (40, 0.3)])
        self.assertEqual(st.parse_schedule("none"), [])


class Script(unittest.TestCase):
    def run_script(self, *args):
        return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)

    def test_counts_lost_feasible_runs_and_saved_iterations(self):
        with tempfile.TemporaryDirectory() as d:
            feasible = [2.0, 0.5, 0.1] + [0.05] * 10 + [1e-7]        # 13 iterations
            hopeless = [3.0] * 31                                    # 30 iterations
            os.makedirs(os.path.join(d, "p4-seed1"))
            with open(os.path.join(d, "p4-seed1", "summary.json"), "w") as f:
                json.dump(summary([
                    {"level": 3, "skeleton": "(a)", "traces": [{"violation": feasible, "objective": [0] * 14}]},
                    {"level": 3, "skeleton": "(b)", "traces": [{"violation": hopeless, "objective": [0] * 31}]},
                    {"level": 2, "skeleton": "(a)", "traces": [{"violation": hopeless, "objective": [0] * 31}]},
                ]), f)
            out = os.path.join(d, "rules.json")
            r = self.run_script(d, "--k", "0", "5", "--schedule", "none", "10:1", "--json", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("P3 solver runs: 2; feasible 1, infeasible 1", r.stdout)
            with open(out) as f:
                rules = {(x["schedule"], x["k"]): x for x in json.load(f)["rules"]}
            self.assertEqual(rules[("none", 0)]["saved"], 0)
            # K = 5: the feasible run's violation sat at 0.05 for ten iterations (cut at 9);
            # the hopeless one stops after iteration 9 and saves 21 of its 30.
            self.assertEqual(rules[("none", 5)]["lost"], 1)
            self.assertEqual(rules[("none", 5)]["saved"], 21)
            # The schedule: below 1 by iteration 10 keeps the feasible run, stops the other at 10.
            self.assertEqual(rules[("10:1", 0)]["lost"], 0)
            self.assertEqual(rules[("10:1", 0)]["saved"], 20)

    def test_errors_are_clear(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "summary.json"), "w") as f:
                json.dump(summary([{"level": 3, "skeleton": "(a)"}]), f)
            r = self.run_script(d)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("no P3 traces", r.stderr)
            r = self.run_script(os.path.join(d, "missing"))
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("no such file or folder", r.stderr)
            r = self.run_script(d, "--schedule", "20:x")
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("20:x", r.stderr)


if __name__ == "__main__":
    unittest.main()
