#!/usr/bin/python3
"""scripts/bench-skeletons.py on two real skeletons of RSS'18 p4 (a few seconds): the counts
per level, the comparison with a baseline, the JSON records, and a malformed list's error.

Environment: CORVID (the corvid executable; default the newest build*/bin/corvid).
Standalone: CORVID=build/bin/corvid /usr/bin/python3 tests/bench/test_bench_skeletons.py
"""

import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests"))
from corvid_exe import corvid  # noqa: E402

SCRIPT = os.path.join(ROOT, "scripts", "bench-skeletons.py")
THROW = "(grasp gripperL blueBall) (throw gripperL blueBall) (sit blueBall bucket)"
# The right gripper cannot take the blue ball where it lies: P2 fails (P1 poses only the
# skeleton's end), and P3 does not run.
UNREACHABLE = "(grasp gripperR blueBall) (throw gripperR blueBall) (sit blueBall bucket)"


class BenchSkeletons(unittest.TestCase):
    def run_script(self, *args):
        return subprocess.run([sys.executable, SCRIPT, "--corvid", corvid(), *args],
                              capture_output=True, text=True, timeout=240)

    def test_counts_levels_and_compares_with_a_baseline(self):
        with tempfile.TemporaryDirectory() as d:
            lst = os.path.join(d, "list.tsv")
            with open(lst, "w") as f:
                f.write(f"# two skeletons\n4\t{THROW}\n\n4\t{UNREACHABLE}\n")
            out = os.path.join(d, "run.json")
            r = self.run_script("--list", lst, "--out", os.path.join(d, "runs"), "--json", out)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            with open(out) as f:
                records = json.load(f)["records"]
            self.assertEqual([x["skeleton"] for x in records], [THROW, UNREACHABLE])
            throw, unreachable = records
            self.assertTrue(throw["P3"]["feasible"])
            self.assertTrue(throw["solution"])
            self.assertFalse(unreachable["P2"]["feasible"])
            self.assertNotIn("P3", unreachable)
            self.assertFalse(unreachable["solution"])
            self.assertRegex(r.stdout, r"\ntotal +2 +1 +1 ")
            self.assertFalse(os.path.exists(out + ".tmp"))

            # A baseline where the throw failed: it is reported as won.
            records[0]["solution"] = False
            base = os.path.join(d, "base.json")
            with open(base, "w") as f:
                json.dump({"records": records}, f)
            r = self.run_script("--list", lst, "--out", os.path.join(d, "again"),
                                "--baseline", base)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn(f"now P3-feasible: p4 {THROW}", r.stdout)
            self.assertIn("+1 -0 P3-feasible", r.stdout)

    def test_a_line_without_a_tab_is_an_error_with_its_place(self):
        with tempfile.TemporaryDirectory() as d:
            lst = os.path.join(d, "list.tsv")
            with open(lst, "w") as f:
                f.write(f"4\t{THROW}\n4 {THROW}\n")
            r = self.run_script("--list", lst, "--out", os.path.join(d, "runs"))
            self.assertNotEqual(r.returncode, 0)
            self.assertIn(f"{lst}:2:1: expected 'puzzle<TAB>skeleton'", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "runs")))


if __name__ == "__main__":
    unittest.main()
