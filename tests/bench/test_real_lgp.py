#!/usr/bin/python3
"""`corvid bench` on a real LGP solution: a tiny suite of one classical task (gripper
prob01, the built-in planner) and one LGP run, RSS'18 puzzle 4 along the fixed skeleton
(grasp gripperL blueBall) (throw gripperL blueBall) (sit blueBall bucket) (`corvid solve
--skeleton`, a few seconds), with `verify: true`. Checks the record against corvid's own
result files, the CSV row, the OMPL log's progress line, the scores, the report with its
gallery link, the plots, and that running the suite again redoes nothing.

Environment: CORVID (the corvid executable; default the newest build*/bin/corvid),
CORVID_SHARED_DIR (default ../shared beside the repository).
Standalone: CORVID=build/bin/corvid /usr/bin/python3 tests/bench/test_real_lgp.py
"""

import csv
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests"))
from corvid_exe import corvid  # noqa: E402

SHARED = os.environ.get("CORVID_SHARED_DIR") or os.path.join(os.path.dirname(ROOT), "shared")
SKELETON = "(grasp gripperL blueBall) (throw gripperL blueBall) (sit blueBall bucket)"
LGP_RUN = "p4-throw.rss18.p4.s1"
CLASSICAL_RUN = "default.gripper.prob01.s1"


class RealLgpSuite(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="corvid-bench-real-")
        cls.out = os.path.join(cls.dir, "out")
        cls.suite = os.path.join(cls.dir, "suite.yaml")
        with open(cls.suite, "w") as f:
            yaml.safe_dump({
                "name": "real-lgp", "out": "out", "time_limit": 30, "grace": 10,
                "memory_limit": 2048, "seeds": [1],
                "reference_costs": os.path.join(SHARED, "pddl", "ipc-sample",
                                                "optimal-costs.csv"),
                "problems": [{"classical": os.path.join(SHARED, "pddl", "ipc-sample"),
                              "domains": ["gripper"], "limit": 1},
                             {"lgp": os.path.join(ROOT, "problems", "rss18", "p4")}],
                "planners": [{"name": "default"},
                             {"name": "p4-throw", "kind": "lgp", "verify": True,
                              "options": ["--skeleton", SKELETON, "--threads", "1"]}],
            }, f)
        cls.first = subprocess.run([corvid(), "bench", cls.suite, "--jobs", "2"],
                                   capture_output=True, text=True, timeout=300)
        cls.stamps = cls.record_stamps()
        cls.second = subprocess.run([corvid(), "bench", cls.suite, "--jobs", "2"],
                                    capture_output=True, text=True, timeout=300)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    @classmethod
    def record_stamps(cls):
        return {p: os.stat(p).st_mtime_ns
                for p in glob.glob(os.path.join(cls.out, "runs", "*.json")) +
                glob.glob(os.path.join(cls.out, "work", "*", "stdout.txt"))}

    def record(self, run_id):
        with open(os.path.join(self.out, "runs", run_id + ".json")) as f:
            return json.load(f)

    def lgp_out(self, *parts):
        return os.path.join(self.out, "work", LGP_RUN, "out", *parts)

    def test_runs_succeed(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr[-3000:])
        self.assertIn("2/2 done", self.first.stderr)
        self.assertEqual(self.record(CLASSICAL_RUN)["status"], "success")

    def test_lgp_record_matches_corvids_files(self):
        r = self.record(LGP_RUN)
        self.assertEqual((r["status"], r["exit_code"], r["solved"]), ("success", 0, True))
        self.assertEqual(r["command"][1:3], ["solve", os.path.join(ROOT, "problems", "rss18",
                                                                  "p4")])
        self.assertIn(SKELETON, r["command"])
        with open(self.lgp_out("summary.json")) as f:
            summary = json.load(f)
        with open(self.lgp_out("solution-1", "trajectory.json")) as f:
            trajectory = json.load(f)
        lgp = r["lgp"]
        self.assertEqual(lgp["search_status"], summary["status"])
        self.assertEqual(lgp["num_solutions"], 1)
        self.assertEqual(r["cost"], summary["solutions"][0]["cost"])
        self.assertEqual(r["cost"], trajectory["cost"])
        self.assertEqual(lgp["first_solution_time"], summary["solutions"][0]["time"])
        self.assertEqual(r["solve_time"], summary["solutions"][0]["time"])
        self.assertEqual(lgp["solutions"][0]["p2_cost"], summary["solutions"][0]["boundCosts"][1])
        self.assertEqual(r["plan_length"], 3)
        # One evaluation per level, all feasible, of the one skeleton of length 3.
        for level in ("P1", "P2", "P3"):
            self.assertEqual((lgp["bounds"][level]["count"], lgp["bounds"][level]["feasible"]),
                             (1, 1), level)
        evals = {e["level"]: e["seconds"] for e in summary["evaluations"]}
        self.assertEqual([(b["level"], b["depth"], b["feasible"], b["count"], b["seconds"])
                          for b in lgp["bound_times"]],
                         [("P%d" % k, 3, True, 1, evals[k]) for k in (1, 2, 3)])
        self.assertEqual(lgp["search"]["nodes"], summary["stats"]["nodes"])
        self.assertEqual(r["verify"], {"checked": 1, "passed": 1,
                                       "results": {"solution-1": "success"}})
        self.assertGreater(r["cpu_time"], 0)

    def test_scores_csv_and_ompl_log(self):
        r = self.record(LGP_RUN)
        with open(os.path.join(self.out, "results.json")) as f:
            scored = {x["run_id"]: x for x in json.load(f)["runs"]}[LGP_RUN]
        t = r["solve_time"]
        self.assertEqual(scored["quality"], 1.0)  # the only cost found is the best known
        self.assertAlmostEqual(scored["agile"], 1 - math.log(t) / math.log(30) if t > 1 else 1)
        with open(os.path.join(self.out, "results.csv")) as f:
            row = {x["run_id"]: x for x in csv.DictReader(f)}[LGP_RUN]
        self.assertEqual((row["lgp_solutions"], row["P3_count"], row["P3_feasible"],
                          row["verified"]), ("1", "1", "1", "1"))
        self.assertEqual(float(row["cost"]), r["cost"])
        with open(os.path.join(self.out, "ompl", "rss18.p4.log")) as f:
            log = f.read().splitlines()
        i = log.index("2 progress properties for each run")
        self.assertEqual(log[i + 1:i + 4], ["time REAL", "best cost REAL", "1 runs"])
        self.assertEqual(log[i + 4], "%r,%r,;" % (t, r["cost"]))

    def test_report_gallery_and_plots(self):
        with open(os.path.join(self.out, "report.md")) as f:
            md = f.read()
        cost = ("%.2f" % self.record(LGP_RUN)["cost"]).rstrip("0").rstrip(".")
        self.assertIn("| rss18/p4 | - | 1/1, cost %s, " % cost, md)
        p2 = ("%.2f" % self.record(LGP_RUN)["lgp"]["solutions"][0]["p2_cost"]).rstrip("0")
        # The LGP table: one feasible evaluation per level, none stopped at a limit, verified.
        self.assertRegex(md, r"\| %s \| success \| 1 \| [\d.]+ \| %s \| %s \| "
                             r"1/1, [\d.]+s \| 1/1, [\d.]+s \| 1/1, [\d.]+s \| 1/1 \| [\d.]+ \|"
                         % (re.escape(LGP_RUN), re.escape(cost), re.escape(p2.rstrip("."))))
        gallery = "work/%s/out/gallery.html" % LGP_RUN
        self.assertIn("- [%s](%s): 1 solutions, best cost %s" % (LGP_RUN, gallery, cost), md)
        with open(os.path.join(self.out, gallery)) as f:
            page = f.read()
        self.assertIn('"name":"blueBall"', page)
        self.assertIn('"name":"left_upper_elbow/col0"', page)  # the robot's links are drawn
        for name in ("cost-over-time", "bound-times-p4-throw", "scores"):
            with open(os.path.join(self.out, "plots", name + ".png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)
            with open(os.path.join(self.out, "plots", name + ".svg")) as f:
                self.assertIn("<svg", f.read(3000), name)

    def test_second_run_redoes_nothing(self):
        self.assertEqual(self.second.returncode, 0, self.second.stderr[-3000:])
        self.assertEqual(len(self.stamps), 4)  # two records, two stdout files
        self.assertEqual(self.record_stamps(), self.stamps)


if __name__ == "__main__":
    unittest.main()
