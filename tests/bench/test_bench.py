#!/usr/bin/python3
"""Unit and integration tests of the corvid-bench harness (scripts/bench), with a fake
corvid (fake_corvid.sh) that sleeps, prints, allocates and exits as its problem file says.
Run by ctest; standalone: /usr/bin/python3 tests/bench/test_bench.py."""

import csv
import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SHARED = os.environ.get("CORVID_SHARED_DIR", os.path.join(os.path.dirname(ROOT), "shared"))
HARNESS = os.path.join(ROOT, "scripts", "corvid-bench")
FAKE = os.path.join(HERE, "fake_corvid.sh")
sys.path.insert(0, os.path.join(ROOT, "scripts", "bench"))

from corvid_bench import exit_codes, outputs, records, report, runner, scores  # noqa: E402
from corvid_bench.suite import Suite, SuiteError  # noqa: E402


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(textwrap.dedent(text))


class Workspace(unittest.TestCase):
    """A temporary folder with a classical domain of fake problems and an LGP folder."""

    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="corvid-bench-test-")
        write(os.path.join(self.dir, "dom", "domain.pddl"), "(define (domain fake))\n")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def problem(self, name, *directives, folder="dom"):
        write(os.path.join(self.dir, folder, name + ".pddl"),
              "".join(";; fake: %s\n" % d for d in directives))

    def lgp_problem(self, name, *directives):
        write(os.path.join(self.dir, "lgp", name, "problem.pddl"), "(define (problem x))\n")
        write(os.path.join(self.dir, "lgp", name, "fake.txt"),
              "".join(";; fake: %s\n" % d for d in directives))

    def suite(self, lgp=False, planners=None, seeds=(1,), time_limit=5, memory=200, grace=0.5):
        data = {"name": "test", "corvid": FAKE, "time_limit": time_limit, "grace": grace,
                "memory_limit": memory, "seeds": list(seeds), "out": "out",
                "problems": [{"classical": "dom"}] + ([{"lgp": "lgp"}] if lgp else []),
                "planners": planners or [{"name": "plain", "options": ["--search", "astar"]}]}
        path = os.path.join(self.dir, "suite.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(data, f)
        return path

    def run_suite(self, suite_path, *args, check=True):
        out = subprocess.run([HARNESS, suite_path, "-q"] + list(args), capture_output=True,
                             text=True, timeout=120)
        if check and out.returncode != 0:
            self.fail("harness failed (%d): %s" % (out.returncode, out.stderr))
        return out

    def record(self, run_id):
        with open(os.path.join(self.dir, "out", "runs", run_id + ".json")) as f:
            return json.load(f)


class ExitCodeTable(unittest.TestCase):
    def test_matches_the_cpp_header(self):
        with open(os.path.join(ROOT, "src", "common", "exit_codes.hpp")) as f:
            header = f.read()
        values = dict(re.findall(r"(k\w+)\s*=\s*(\d+),", header))
        names = dict(re.findall(r"case ExitCode::(k\w+): return \"([a-z-]+)\";", header))
        self.assertEqual(set(values), set(names))
        table = {int(values[k]): names[k] for k in values}
        self.assertEqual(table, exit_codes.EXIT_CODE_NAMES)

    def test_status_of(self):
        self.assertEqual(exit_codes.status_of(0), "success")
        self.assertEqual(exit_codes.status_of(12), "timeout")
        self.assertEqual(exit_codes.status_of(77), "unknown-exit")
        self.assertEqual(exit_codes.status_of(-11), "crashed")
        self.assertEqual(exit_codes.status_of(-9, "out-of-memory"), "out-of-memory")


class SuiteFile(Workspace):
    def test_ipc_sample_layout_with_filters(self):
        path = os.path.join(self.dir, "ipc.yaml")
        write(path, """\
            name: ipc
            seeds: 2
            problems:
              - classical: %s
                domains: [gripper, blocks]
                problems: ["prob0[12]", "probBLOCKS-4-*"]
            planners:
              - name: a
              - name: b
                options: --heuristic ff
              - name: m
                kind: lgp
            """ % os.path.join(SHARED, "pddl", "ipc-sample"))
        s = Suite(path)
        self.assertEqual([p.key() for p in s.problems],
                         ["blocks/probBLOCKS-4-0", "blocks/probBLOCKS-4-1", "gripper/prob01",
                          "gripper/prob02"])
        self.assertTrue(all(p.domain_file.endswith("/domain.pddl") for p in s.problems))
        self.assertEqual(len(s.runs), 4 * 2 * 2)  # lgp planner m skips classical problems
        self.assertEqual(s.runs[0].id, "a.blocks.probBLOCKS-4-0.s0")
        self.assertEqual(s.runs[3].id, "b.blocks.probBLOCKS-4-0.s1")
        self.assertEqual(s.planners[1].options, ["--heuristic", "ff"])
        self.assertEqual([r.index for r in s.runs], list(range(16)))

    def test_errors_name_the_entry(self):
        path = os.path.join(self.dir, "bad.yaml")
        self.problem("a")
        write(path, "problems:\n  - classical: dom\nplanners:\n  - name: x\n    kind: magic\n")
        with self.assertRaisesRegex(SuiteError, r"planners\[0\]: kind must be"):
            Suite(path)
        write(path, "problems:\n  - pddl: dom\nplanners:\n  - name: x\n")
        with self.assertRaisesRegex(SuiteError, r"problems\[0\]: expected key"):
            Suite(path)
        write(path, "problems:\n  - classical: dom\n")
        with self.assertRaisesRegex(SuiteError, "no planners"):
            Suite(path)
        out = subprocess.run([HARNESS, path], capture_output=True, text=True)
        self.assertEqual(out.returncode, 3)  # kInputError
        self.assertIn("no planners", out.stderr)

    def test_commands(self):
        self.lgp_problem("p1")
        self.problem("a")
        s = Suite(self.suite(lgp=True, planners=[
            {"name": "plain", "options": ["--search", "astar"]},
            {"name": "mbts", "kind": "lgp", "options": ["--solutions", 3]}]))
        plan, solve = s.runs
        self.assertEqual(runner.build_command(s, plan, "/w"), [
            FAKE, "plan", os.path.join(self.dir, "dom", "domain.pddl"),
            os.path.join(self.dir, "dom", "a.pddl"), "--plan-file", "/w/plan.txt",
            "--time-limit", "5", "--memory-limit", "200", "--seed", "1", "--search", "astar"])
        self.assertEqual(runner.build_command(s, solve, "/w"), [
            FAKE, "solve", os.path.join(self.dir, "lgp", "p1"), "--out", "/w/out",
            "--time-limit", "5", "--seed", "1", "--solutions", "3"])


class Parsers(unittest.TestCase):
    def test_statistics(self):
        stats = records.parse_statistics(
            "expanded: 120\nGenerated = 300\nsearch time: 0.25 s\nExpanded 7 state(s).\n"
            "peak memory: 12 MiB\nnot a stat line\nplan cost: 1e3\n")
        self.assertEqual(stats, {"expanded": 7, "generated": 300, "search_time_s": 0.25,
                                 "peak_memory_mib": 12, "plan_cost": 1000.0})

    def test_reported_settings(self):
        text = ("planner: lazy-gbfs(h=ff(cost=one),preferred=true)\nstatus: solved\n"
                "expanded: 12\nsearch time: 0.5 s\nplan 1: length 3, cost 3\n")
        stats = records.parse_statistics(text)
        self.assertEqual(records.parse_reported(text, stats), {
            "planner": "lazy-gbfs(h=ff(cost=one),preferred=true)", "status": "solved"})

    def test_plan_and_anytime_files(self):
        d = tempfile.mkdtemp()
        try:
            base = os.path.join(d, "plan.txt")
            for name, text in (("plan.txt.1", "(a)\n(b)\n(c)\n; cost = 7 (general cost)\n"),
                               ("plan.txt.2", "(a)\n(b)\n; cost = 5.5 (general cost)\n"),
                               ("plan.txt.10", "(a)\n; cost = 2 (unit cost)\n")):
                write(os.path.join(d, name), text)
            self.assertEqual(records.find_plan_file(base), base + ".10")
            write(base, "(a)\n")
            self.assertEqual(records.find_plan_file(base), base)
            self.assertEqual(records.parse_plan(base + ".2"), (2, 5.5))
            write(base + ".x", "(a)\n(b)\n")
            self.assertEqual(records.parse_plan(base + ".x"), (2, 2.0))
        finally:
            shutil.rmtree(d)

    def test_lgp_summary(self):
        d = tempfile.mkdtemp()
        try:
            path = os.path.join(d, "summary.json")
            with open(path, "w") as f:
                json.dump({"solutions": [
                    {"time": 1.5, "cost": 9.0, "skeleton": "(grasp g a) (throw g a)"},
                    {"time": 2.5, "cost": 4.0, "skeleton": [{"action": "grasp",
                                                             "args": ["g", "b"]}],
                     "boundCosts": [1.0, 3.0, 4.0]}],
                    "status": "time-limit", "finished": True,
                    "stats": {"nodes": 7, "expanded": 3, "generalisedPruned": 1,
                              "elapsed": 3.5},
                    "evaluations": [
                        {"level": 1, "skeleton": "(grasp g a) (throw g a)", "feasible": True,
                         "seconds": 0.1, "status": "converged"},
                        {"level": 1, "skeleton": "(grasp g a)", "feasible": False,
                         "seconds": 0.3, "status": "time-limit: User_Requested_Stop"},
                        {"level": 2, "skeleton": "(grasp  g a) (throw g a)", "feasible": True,
                         "cost": 8.0, "seconds": 0.5},
                        {"level": 3, "skeleton": "(grasp g a) (throw g a)", "feasible": True,
                         "cost": 9.0, "seconds": 2.0}]}, f)
            s = records.parse_lgp_summary(path)
            self.assertEqual(s["num_solutions"], 2)
            self.assertEqual(s["search_status"], "time-limit")
            self.assertEqual(s["first_solution_time"], 1.5)
            self.assertEqual(s["best_cost"], 4.0)
            self.assertEqual([x["p2_cost"] for x in s["solutions"]], [8.0, 3.0])
            self.assertEqual(s["bounds"]["P1"], {"count": 2, "feasible": 1, "seconds": 0.4,
                                                 "mean_seconds": 0.2, "limited": 1})
            self.assertEqual(s["bound_times"][0], {"level": "P1", "depth": 1, "feasible": False,
                                                   "count": 1, "seconds": 0.3, "limited": 1})
            self.assertEqual(s["bound_times"][1]["limited"], 0)
            self.assertEqual(s["search"], {"nodes": 7, "expanded": 3, "generalised_pruned": 1,
                                           "elapsed": 3.5})
        finally:
            shutil.rmtree(d)


def rec(planner, problem, seed, solved, cost=None, t=None, domain="d", limit=300.0):
    return {"planner": planner, "domain": domain, "problem": problem, "seed": seed,
            "solved": solved, "cost": cost, "solve_time": t, "time_limit": limit,
            "status": "success" if solved else "timeout", "wall_time": t or limit}


class Scores(unittest.TestCase):
    def test_agile(self):
        self.assertEqual(scores.agile_score(0.2, 300), 1.0)
        self.assertEqual(scores.agile_score(1.0, 300), 1.0)
        self.assertEqual(scores.agile_score(2.0, 4.0), 0.5)
        self.assertAlmostEqual(scores.agile_score(10.0, 300.0), 0.5963055913816497, places=15)
        self.assertEqual(scores.agile_score(300.0, 300.0), 0.0)
        self.assertEqual(scores.agile_score(301.0, 300.0), 0.0)
        self.assertEqual(scores.agile_score(None, 300.0), 0.0)

    def test_quality_and_aggregate(self):
        rs = [rec("a", "p1", 1, True, 12.0, 2.0, limit=4.0),
              rec("a", "p1", 2, False, limit=4.0),
              rec("b", "p1", 1, True, 10.0, 0.5, limit=4.0),
              rec("b", "p1", 2, True, 15.0, 4.0, limit=4.0),
              rec("a", "p2", 1, True, 3.0, 1.0, limit=4.0),
              rec("b", "p2", 1, False, limit=4.0)]
        scores.score_records(rs, {("d", "p2"): 2.0})
        self.assertEqual([r["best_known_cost"] for r in rs], [10.0] * 4 + [2.0] * 2)
        self.assertEqual([r["quality"] for r in rs], [10 / 12, 0.0, 1.0, 10 / 15, 2 / 3, 0.0])
        self.assertEqual([r["agile"] for r in rs], [0.5, 0.0, 1.0, 0.0, 1.0, 0.0])
        agg = scores.aggregate(rs)
        self.assertEqual(agg["a"]["d"]["problems"], 2)
        self.assertEqual(agg["a"]["d"]["coverage"], 0.5 + 1.0)
        self.assertAlmostEqual(agg["a"]["d"]["quality"], (10 / 12) / 2 + 2 / 3, places=15)
        self.assertAlmostEqual(agg["b"]["d"]["quality"], (1 + 10 / 15) / 2, places=15)
        self.assertEqual(agg["b"]["d"]["agile"], 0.5)

    def test_reference_csv(self):
        ref = scores.load_reference_costs(os.path.join(SHARED, "pddl", "ipc-sample",
                                                       "optimal-costs.csv"))
        self.assertEqual(ref[("gripper", "prob01")], 11.0)
        self.assertEqual(ref[("blocks", "probBLOCKS-4-0")], 6.0)
        self.assertNotIn(("domain", "problem"), ref)

    def test_markdown_tables(self):
        rs = scores.score_records([rec("a", "p1", 1, True, 12.0, 2.0, limit=4.0),
                                   rec("b", "p1", 1, True, 10.0, 0.5, limit=4.0)])
        md = report.markdown(rs, {"name": "s", "time_limit": 4.0, "memory_limit": 100,
                                  "seeds": [1]})
        self.assertIn("| a | 1 | 1 | 0 | 1 / 1 | 0.83 | 0.5 |", md)
        self.assertIn("| b | 1 | 1 | 0 | 1 / 1 | 1 | 1 |", md)
        self.assertIn("| d/p1 | 1/1, cost 12, 2s | 1/1, cost 10, 0.5s | 10 |", md)
        html = report.html_report(rs, {"name": "s", "time_limit": 4.0, "memory_limit": 100,
                                       "seeds": [1]})
        self.assertIn("<td>0.83</td>", html)


class ProgressEstimate(unittest.TestCase):
    def test_time_left_per_planner(self):
        from corvid_bench.progress import Progress
        import io
        p = Progress(6, 2, 2, 60.0, io.StringIO(), pending=["fast", "fast", "slow", "slow"])
        p.known("fast", 0.1)   # finished by an earlier, interrupted invocation
        p.known("fast", 0.3)
        # 2 fast runs at their mean 0.2 s, 2 slow runs at the limit (none finished), 2 jobs.
        self.assertAlmostEqual(p.eta_seconds(0), (2 * 0.2 + 2 * 60.0) / 2)
        p.started("f1", "fast")
        p.finished({"run_id": "f1", "planner": "fast", "wall_time": 0.5, "status": "success"})
        p.started("s1", "slow")
        p.running["s1"] = ("slow", time.monotonic() - 20.0)  # it has run for 20 s
        self.assertAlmostEqual(p.eta_seconds(1), (0.3 + 60.0 + 40.0) / 2, places=1)
        p.finished({"run_id": "s1", "planner": "slow", "wall_time": 50.0, "status": "timeout"})
        self.assertAlmostEqual(p.eta_seconds(0), (0.3 + 50.0) / 2)
        self.assertIn("4/6 done", p.line(0))


class Runs(Workspace):
    def test_parallel_runs_limits_and_statuses(self):
        rv = os.path.join(self.dir, "rendezvous")
        self.problem("a", "cost 4", "rendezvous %s 2" % rv)
        self.problem("b", "cost-plus-seed 5", "rendezvous %s 2" % rv)
        self.problem("c", "exit 10")
        self.problem("d", "hog 300")
        self.problem("e", "hang")
        self.problem("f", "exit 77")
        self.lgp_problem("p1", "solutions 3", "cost 3", "bad-last")
        path = self.suite(lgp=True, time_limit=2, memory=100, planners=[
            {"name": "plain"}, {"name": "mbts", "kind": "lgp", "verify": True}])
        self.run_suite(path, "--jobs", "2", "--no-plots")
        # a and b only succeed when they ran at the same time (the rendezvous).
        a, b = self.record("plain.dom.a.s1"), self.record("plain.dom.b.s1")
        self.assertEqual((a["status"], a["cost"], a["plan_length"], a["expansions"],
                          a["generated"]), ("success", 4.0, 4, 40, 100))
        self.assertEqual((b["status"], b["cost"]), ("success", 6.0))  # 5 + seed 1
        self.assertEqual(self.record("plain.dom.c.s1")["status"], "unsolvable")
        d = self.record("plain.dom.d.s1")
        self.assertEqual((d["status"], d["killed_for"]), ("out-of-memory", "out-of-memory"))
        self.assertGreater(d["max_rss_mib"], 100)
        e = self.record("plain.dom.e.s1")
        self.assertEqual((e["status"], e["exit_code"]), ("timeout", -9))  # TERM ignored: KILL
        with open(os.path.join(self.dir, "out", "work", "plain.dom.e.s1", "child.pid")) as f:
            child = int(f.read())
        self.assertFalse(_alive(child), "the hung planner's child outlived its group")
        self.assertEqual(self.record("plain.dom.f.s1")["status"], "unknown-exit")
        m = self.record("mbts.lgp.p1.s1")
        self.assertEqual((m["status"], m["solved"], m["cost"], m["lgp"]["num_solutions"]),
                         ("success", True, 27.0, 3))
        self.assertEqual(m["lgp"]["bounds"]["P3"]["count"], 3)
        self.assertEqual(m["verify"], {"checked": 3, "passed": 2, "results": {
            "solution-1": "success", "solution-2": "success", "solution-3": "plan-invalid"}})
        for r in (a, m):
            self.assertEqual(r["corvid_version"], "corvid 9.9.9-fake")
            self.assertTrue(r["host"] and r["cpu"])
            self.assertIsNotNone(r["cpu_time"])
        with open(os.path.join(self.dir, "out", "results.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 7)
        self.assertEqual(rows[0]["planner_options"], "")
        self.assertEqual({r["status"] for r in rows},
                         {"success", "unsolvable", "out-of-memory", "timeout", "unknown-exit"})

    def test_one_job_at_a_time(self):
        # With one job, a waits for a partner in vain and gives up; b then finds a's mark.
        rv = os.path.join(self.dir, "rendezvous")
        self.problem("a", "rendezvous %s 2 10" % rv)
        self.problem("b", "rendezvous %s 2 10" % rv)
        self.run_suite(self.suite(time_limit=30), "--jobs", "1", "--no-report")
        self.assertEqual(self.record("plain.dom.a.s1")["status"], "internal-error")
        self.assertEqual(self.record("plain.dom.b.s1")["status"], "success")

    def test_resume_after_interrupt(self):
        for name in "abcd":
            self.problem(name, "sleep 0.4", "cost 2")
        path = self.suite(time_limit=10)
        proc = subprocess.Popen([HARNESS, path, "-q", "--jobs", "1", "--no-plots"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        runs_dir = os.path.join(self.dir, "out", "runs")
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            if os.path.isdir(runs_dir) and [f for f in os.listdir(runs_dir)
                                            if f.endswith(".json")]:
                break
            time.sleep(0.02)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
        self.assertEqual(proc.returncode, -signal.SIGINT, err)
        self.assertIn(b"run the same command again to resume", err)
        first = {f: os.stat(os.path.join(runs_dir, f)).st_mtime_ns
                 for f in os.listdir(runs_dir) if f.endswith(".json")}
        self.assertTrue(1 <= len(first) < 4, first)
        self.assertFalse([f for f in os.listdir(runs_dir) if f.startswith(".tmp")])
        self.run_suite(path, "--jobs", "2", "--no-plots")
        after = {f: os.stat(os.path.join(runs_dir, f)).st_mtime_ns
                 for f in os.listdir(runs_dir) if f.endswith(".json")}
        self.assertEqual(len(after), 4)
        for f, mtime in first.items():
            self.assertEqual(after[f], mtime, "%s was run again" % f)
        listing = self.run_suite(path, "--list").stdout.split("\n")
        self.assertEqual(listing[0], "0 plain.dom.a.s1 finished")
        # A changed configuration invalidates the old records.
        with open(path) as f:
            text = f.read().replace("astar", "gbfs")
        write(path, text)
        self.assertIn("3 plain.dom.d.s1 pending", self.run_suite(path, "--list").stdout)

    def test_resume_after_sigkill_kills_leftover_runs(self):
        self.problem("a", "cost 2")
        self.problem("e", "hang")
        path = self.suite(time_limit=60)
        proc = subprocess.Popen([HARNESS, path, "-q", "--jobs", "2", "--no-report"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        child_file = os.path.join(self.dir, "out", "work", "plain.dom.e.s1", "child.pid")
        record_a = os.path.join(self.dir, "out", "runs", "plain.dom.a.s1.json")
        def started():
            return os.path.exists(record_a) and os.path.exists(child_file) and \
                os.path.getsize(child_file) > 0

        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not started():
            time.sleep(0.02)
        proc.kill()
        proc.wait(timeout=10)
        with open(child_file) as f:
            child = int(f.read())
        self.assertTrue(_alive(child), "the hung run should outlive a SIGKILLed harness")
        self.problem("e", "cost 1")  # the same command line: resumed, not stale
        self.run_suite(path, "--jobs", "2", "--no-report")
        self.assertFalse(_alive(child), "the resumed suite left the old run's group running")
        self.assertEqual(self.record("plain.dom.e.s1")["status"], "success")

    def test_ompl_log(self):
        self.problem("a", "cost 4")
        self.problem("b", "exit 12")
        self.lgp_problem("p1", "solutions 2", "cost 2")
        path = self.suite(lgp=True, seeds=(1, 2), planners=[
            {"name": "plain"}, {"name": "other", "options": ["--weight", 2]},
            {"name": "mbts", "kind": "lgp"}])
        self.run_suite(path, "--jobs", "2", "--no-plots")
        log = os.path.join(self.dir, "out", "ompl", "dom.a.log")
        with open(log) as f:
            lines = f.read().split("\n")
        self.assertEqual(lines[0], "corvid version 9.9.9-fake")
        self.assertEqual(lines[1], "Experiment test.dom.a")
        self.assertEqual(lines[2:6], ["3 experiment properties", "domain TEXT = dom",
                                      "problem TEXT = a", "kind TEXT = classical"])
        self.assertTrue(lines[6].startswith("Running on "))
        self.assertTrue(lines[7].startswith("Starting at "))
        self.assertEqual(lines[8], "<<<|")
        i = lines.index("|>>>", 9)
        self.assertEqual(lines[i + 1], "<<<|")
        self.assertEqual(lines[i + 4:i + 12], [
            "1 is the random seed", "5.0 seconds per run", "200.0 MB per run",
            "2 runs per planner", lines[i + 8], "1 enum types",
            "status|" + "|".join(exit_codes.ALL_STATUSES), "2 planners"])
        self.assertRegex(lines[i + 8], r"^[0-9.]+ seconds spent to collect the data$")
        self.assertEqual(lines[i + 12:i + 16], ["plain", "2 common properties",
                                                "options = (none)", lines[i + 15]])
        n = int(lines[i + 16].split()[0])
        self.assertEqual(lines[i + 16], "%d properties for each run" % n)
        self.assertEqual(lines[i + 17:i + 20], ["status ENUM", "solved BOOLEAN", "time REAL"])
        self.assertEqual(lines[i + 17 + n], "2 runs")
        run = lines[i + 18 + n]
        self.assertTrue(run.endswith("; "))
        self.assertEqual(len(run.split("; ")) - 1, n)
        self.assertEqual(run.split("; ")[:2], ["0", "1"])
        self.assertEqual(lines[i + 20 + n], ".")
        tool = shutil.which("ompl_benchmark_statistics")
        if tool is None:
            self.skipTest("ompl_benchmark_statistics (Debian ompl-demos) is not installed")
        db = os.path.join(self.dir, "bench.db")
        logs = sorted(os.path.join(self.dir, "out", "ompl", f)
                      for f in os.listdir(os.path.join(self.dir, "out", "ompl")))
        out = subprocess.run([tool, "-d", db] + logs, capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        c = sqlite3.connect(db)
        self.assertEqual(c.execute("SELECT count(*) FROM experiments").fetchone()[0], 3)
        rows = c.execute("""SELECT p.name, r.seed, r.status, r.solved, r.cost, r.plan_length,
                            r.expansions FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id
                            JOIN experiments e ON r.experimentid = e.id
                            WHERE e.name = 'test.dom.a' ORDER BY p.name, r.seed""").fetchall()
        self.assertEqual(rows, [("other", 1, 0, 1, 4.0, 4, 40), ("other", 2, 0, 1, 4.0, 4, 40),
                                ("plain", 1, 0, 1, 4.0, 4, 40), ("plain", 2, 0, 1, 4.0, 4, 40)])
        timeout = exit_codes.ALL_STATUSES.index("timeout")
        self.assertEqual(c.execute("""SELECT r.status, r.solved, r.cost FROM runs r JOIN
                                      experiments e ON r.experimentid = e.id WHERE e.name =
                                      'test.dom.b'""").fetchall(), [(timeout, 0, None)] * 4)
        self.assertEqual(c.execute("SELECT description FROM enums WHERE name = 'status' AND "
                                   "value = ?", (timeout,)).fetchone()[0], "timeout")
        progress = c.execute("SELECT time, best_cost FROM progress ORDER BY runid, time")
        self.assertEqual(progress.fetchall(), [(0.1, 19.0), (0.2, 18.0)] * 2)

    def test_slurm_array(self):
        for name in "abc":
            self.problem(name, "cost 3")
        path = self.suite(seeds=(1, 2), time_limit=100, memory=1000)
        out = self.run_suite(path, "--slurm", "--slurm-max-parallel", "4")
        self.assertIn("6 array tasks", out.stdout)
        slurm_dir = os.path.join(self.dir, "out", "slurm")
        with open(os.path.join(slurm_dir, "job.sh")) as f:
            job = f.read()
        self.assertIn("#SBATCH --array=0-5%4\n", job)
        self.assertIn("#SBATCH --time=00:03:41\n", job)  # 100 s + 0.5 s grace + 120 s, rounded up
        self.assertIn("#SBATCH --mem=1512M\n", job)
        self.assertIn("#SBATCH --cpus-per-task=1\n", job)
        self.assertRegex(job, r"exec \S+python3\S* \S+/scripts/corvid-bench \S+/suite.yaml "
                              r"--out \S+/out --run-index \"\$SLURM_ARRAY_TASK_ID\" --no-report")
        with open(os.path.join(slurm_dir, "runs.txt")) as f:
            self.assertEqual(f.read().split("\n")[3], "3 plain.dom.b.s2")
        with open(os.path.join(slurm_dir, "submit.sh")) as f:
            self.assertIn("sbatch --dependency=afterany:", f.read())
        env = dict(os.environ, SLURM_ARRAY_TASK_ID="3")
        task = subprocess.run(["bash", os.path.join(slurm_dir, "job.sh")], env=env,
                              capture_output=True, text=True, timeout=60)
        self.assertEqual(task.returncode, 0, task.stderr)
        self.assertEqual(sorted(os.listdir(os.path.join(self.dir, "out", "runs"))),
                         ["plain.dom.b.s2.json"])
        report_step = subprocess.run(["bash", os.path.join(slurm_dir, "report.sh")],
                                     capture_output=True, text=True, timeout=60)
        self.assertEqual(report_step.returncode, 0, report_step.stderr)
        with open(os.path.join(self.dir, "out", "report.md")) as f:
            self.assertIn("1 of 6 runs finished", f.read())
        missing = subprocess.run(["bash", os.path.join(slurm_dir, "job.sh")],
                                 capture_output=True, text=True,
                                 env={k: v for k, v in os.environ.items()
                                      if k != "SLURM_ARRAY_TASK_ID"})
        self.assertNotEqual(missing.returncode, 0)

    def test_plots(self):
        from corvid_bench import plots
        lgp = {"solutions": [{"time": 0.5, "cost": 9.0, "p2_cost": 7.0},
                             {"time": 2.0, "cost": 6.0, "p2_cost": 5.5}],
               "bound_times": [{"level": "P1", "depth": 1, "feasible": True, "count": 4,
                                "seconds": 0.2},
                               {"level": "P1", "depth": 2, "feasible": False, "count": 2,
                                "seconds": 0.3},
                               {"level": "P3", "depth": 2, "feasible": True, "count": 1,
                                "seconds": 1.5}]}
        rs = [dict(rec("mbts", "p1", 1, True, 6.0, 0.5, domain="rss18", limit=10.0), lgp=lgp),
              dict(rec("mbts", "p1", 2, True, 6.0, 0.5, domain="rss18", limit=10.0), lgp=lgp),
              rec("plain", "a", 1, True, 4.0, 0.2, limit=10.0)]
        scores.score_records(rs)
        folder = os.path.join(self.dir, "plots")
        written = plots.all_plots(rs, folder)
        self.assertEqual(sorted(os.path.basename(p) for p in written), sorted(
            "%s.%s" % (n, e) for n in ("cost-over-time", "bound-times-mbts", "scores")
            for e in ("png", "svg")))
        for name in ("cost-over-time", "bound-times-mbts", "scores"):
            with open(os.path.join(folder, name + ".png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            with open(os.path.join(folder, name + ".svg")) as f:
                self.assertIn("<svg", f.read(2000))
        self.assertEqual(plots._steps([(0.5, 9.0), (1.0, 9.5), (2.0, 6.0)], 10.0),
                         ([0.5, 2.0, 2.0, 10.0], [9.0, 9.0, 6.0, 6.0]))

    def test_report_links_the_plots_and_views(self):
        self.problem("a", "cost 4")
        self.lgp_problem("p1", "solutions 2")
        self.run_suite(self.suite(lgp=True, planners=[
            {"name": "plain"}, {"name": "mbts", "kind": "lgp"}]), "--jobs", "2")
        with open(os.path.join(self.dir, "out", "report.html")) as f:
            html = f.read()
        self.assertIn("plots/scores.png", html)
        gallery = "work/mbts.lgp.p1.s1/out/gallery.html"
        self.assertIn("<li><a href='%s'>mbts.lgp.p1.s1</a>: 2 solutions, best cost 28</li>"
                      % gallery, html)
        with open(os.path.join(self.dir, "out", gallery)) as f:
            self.assertIn("gallery of", f.read())
        with open(os.path.join(self.dir, "out", "report.md")) as f:
            self.assertIn("- [mbts.lgp.p1.s1](%s): 2 solutions" % gallery, f.read())


def _alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


if __name__ == "__main__":
    unittest.main()
