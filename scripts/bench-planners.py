#!/usr/bin/python3
"""Runs one `corvid plan` configuration over a folder of PDDL tasks and reports coverage,
time, expansions and expansions per second per task, as a table and as JSON.

    scripts/bench-planners.py [--planner SPEC] [--tasks DIR] [--time-limit S] [--json F]
    scripts/bench-planners.py --check-targets [--json F]

Task folders: DIR/domain.pddl with problem files beside it, or DIR holding such folders
(the ipc-sample layout); per-problem domains named domain_pNN.pddl, pNN-domain.pddl or
domain-pNN.pddl are found too. When DIR has optimal-costs.csv, costs are compared with it:
a cost below the optimum is an error, and `--optimal` demands equality.

--check-targets checks the three targets of issue 2:
  1. lazy GBFS with h_FF (the default planner) solves every sample task within 10 s;
  2. blind search (astar(blind)) expands >= 1M states per second on gripper (the largest
     sample task it solves; per CPU second, since the wall clock of a shared machine is
     not the planner's);
  3. A* with LM-cut proves the optimal costs of every blocks, gripper, logistics, miconic
     and depot sample task within 60 s each.
Exit status 0 when everything asked for holds, 1 otherwise. Exit codes of `corvid plan`
are those of src/common/exit_codes.hpp."""
import argparse
import csv
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
DEFAULT_TASKS = os.path.normpath(os.path.join(REPO, "..", "shared", "pddl", "ipc-sample"))
EXIT_NAMES = {0: "solved", 2: "usage", 3: "input-error", 4: "unsupported", 10: "unsolvable",
              11: "no-plan", 12: "timeout", 13: "out-of-memory", 20: "external-failure",
              30: "internal-error"}


def find_corvid(explicit):
    if explicit:
        return explicit
    for build in sorted(os.listdir(REPO)):
        path = os.path.join(REPO, build, "bin", "corvid")
        if build.startswith("build") and os.access(path, os.X_OK):
            return path
    sys.exit("bench-planners: no corvid executable found; pass --corvid PATH")


def domain_for(folder, problem):
    stem = os.path.splitext(problem)[0]
    for name in ("domain_" + stem + ".pddl", stem + "-domain.pddl", "domain-" + stem + ".pddl"):
        if os.path.exists(os.path.join(folder, name)):
            return os.path.join(folder, name)
    path = os.path.join(folder, "domain.pddl")
    return path if os.path.exists(path) else None


def collect_tasks(root, domains):
    folders = []
    if os.path.exists(os.path.join(root, "domain.pddl")):
        folders.append(root)
    else:
        folders = [os.path.join(root, d) for d in sorted(os.listdir(root))
                   if os.path.isdir(os.path.join(root, d))]
    tasks = []
    for folder in folders:
        name = os.path.basename(folder)
        if domains and name not in domains:
            continue
        for f in sorted(os.listdir(folder)):
            if not f.endswith(".pddl") or "domain" in f:
                continue
            d = domain_for(folder, f)
            if d:
                tasks.append((name, f, d, os.path.join(folder, f)))
    return tasks


def read_optimal(root):
    costs = {}
    path = os.path.join(root, "optimal-costs.csv")
    if os.path.exists(path):
        with open(path) as f:
            for row in csv.reader(f):  # the header line may sit anywhere (sorted file)
                if len(row) == 3 and row[0] != "domain":
                    costs[(row[0], row[1])] = float(row[2])
    return costs


def parse_stats(text):
    stats = {}
    for line in text.splitlines():
        m = re.match(r"^([a-z ()]+): (.*)$", line)
        if m:
            value = m.group(2).split(" ")[0]
            try:
                stats[m.group(1)] = float(value)
            except ValueError:
                stats[m.group(1)] = m.group(2)
    return stats


def run_task(corvid, spec, task, time_limit, memory_limit, validate):
    name, problem, domain_file, problem_file = task
    with tempfile.TemporaryDirectory() as tmp:
        plan_file = os.path.join(tmp, "plan")
        cmd = [corvid, "plan", domain_file, problem_file, "--planner", spec, "--plan-file",
               plan_file, "--time-limit", str(time_limit), "--quiet"]
        if memory_limit:
            cmd += ["--memory-limit", str(memory_limit)]
        start = time.monotonic()
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=time_limit + 30)
            code, out, err = p.returncode, p.stdout, p.stderr
        except subprocess.TimeoutExpired:
            code, out, err = 12, "", "killed after the time limit"
        wall = time.monotonic() - start
        stats = parse_stats(out)
        row = {"domain": name, "problem": problem, "exit": code,
               "status": EXIT_NAMES.get(code, str(code)), "wall_seconds": round(wall, 3),
               "search_seconds": stats.get("search time"),
               "search_cpu_seconds": stats.get("search cpu time"),
               "expanded": stats.get("expanded"), "generated": stats.get("generated"),
               "evaluated": stats.get("evaluated"),
               "expansions_per_second": stats.get("expansions per second"),
               "expansions_per_cpu_second": stats.get("expansions per cpu second"),
               "peak_memory_mib": stats.get("peak memory"), "cost": stats.get("plan cost"),
               "length": stats.get("plan length"), "valid": None}
        if code != 0 and err.strip():
            row["message"] = err.strip().splitlines()[-1]
        if code == 0 and validate:
            v = subprocess.run([corvid, "validate", domain_file, problem_file, plan_file],
                               capture_output=True, text=True)
            row["valid"] = v.returncode == 0
            if v.returncode != 0:
                row["message"] = v.stdout.strip()
        return row


def print_table(rows, title):
    print("\n== " + title)
    header = ("task", "status", "time s", "cpu s", "expanded", "exp/s", "exp/cpu-s", "cost",
              "optimal", "valid")
    print("{:<44} {:<10} {:>8} {:>8} {:>10} {:>10} {:>10} {:>6} {:>7} {:>5}".format(*header))

    def fmt(v, digits=0):
        if v is None:
            return "-"
        return ("{:.%df}" % digits).format(v) if isinstance(v, float) else str(v)
    for r in rows:
        print("{:<44} {:<10} {:>8} {:>8} {:>10} {:>10} {:>10} {:>6} {:>7} {:>5}".format(
            r["domain"] + "/" + r["problem"], r["status"], fmt(r["wall_seconds"], 2),
            fmt(r["search_cpu_seconds"], 2), fmt(r["expanded"]),
            fmt(r["expansions_per_second"]), fmt(r["expansions_per_cpu_second"]),
            fmt(r["cost"]), fmt(r.get("optimal")), fmt(r["valid"])))
    solved = sum(1 for r in rows if r["status"] == "solved")
    print("coverage: {}/{}".format(solved, len(rows)))


def run_config(corvid, spec, tasks, optimal, args, title, demand_optimal=False):
    rows, problems = [], []
    for t in tasks:
        r = run_task(corvid, spec, t, args.time_limit, args.memory_limit, not args.no_validate)
        opt = optimal.get((t[0], t[1]))
        r["optimal"] = opt
        if r["status"] == "solved":
            if r["valid"] is False:
                problems.append("{}/{}: invalid plan ({})".format(t[0], t[1], r.get("message")))
            if opt is not None and r["cost"] is not None:
                if r["cost"] < opt - 1e-9:
                    problems.append("{}/{}: cost {} below the optimum {}".format(
                        t[0], t[1], r["cost"], opt))
                if demand_optimal and abs(r["cost"] - opt) > 1e-9:
                    problems.append("{}/{}: cost {} is not the optimum {}".format(
                        t[0], t[1], r["cost"], opt))
        rows.append(r)
        if not args.quiet:
            print("  {}/{}: {} in {:.2f} s".format(t[0], t[1], r["status"], r["wall_seconds"]),
                  file=sys.stderr, flush=True)
    print_table(rows, title + ": " + spec)
    return rows, problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--corvid", help="corvid executable (default: REPO/build*/bin/corvid)")
    ap.add_argument("--planner", default="lazy-gbfs(ff(cost=one),preferred=true)")
    ap.add_argument("--tasks", default=DEFAULT_TASKS, help="task folder (default: ipc-sample)")
    ap.add_argument("--domains", nargs="*", help="only these domain folders")
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--memory-limit", type=float, default=None, help="MiB")
    ap.add_argument("--optimal", action="store_true", help="costs must equal the CSV's")
    ap.add_argument("--no-validate", action="store_true", help="skip `corvid validate`")
    ap.add_argument("--check-targets", action="store_true", help="check the issue's 3 targets")
    ap.add_argument("--json", help="write all rows and verdicts here")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    corvid = find_corvid(args.corvid)
    optimal = read_optimal(args.tasks)
    report = {"corvid": corvid, "host": platform.node(), "cpu": platform.processor(),
              "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "runs": [], "targets": []}
    ok = True
    if not args.check_targets:
        tasks = collect_tasks(args.tasks, args.domains)
        rows, problems = run_config(corvid, args.planner, tasks, optimal, args, "benchmark",
                                    args.optimal)
        report["runs"].append({"planner": args.planner, "time_limit": args.time_limit,
                               "rows": rows, "problems": problems})
        for p in problems:
            print("PROBLEM: " + p)
        ok = not problems
    else:
        all_tasks = collect_tasks(args.tasks, None)
        targets = []

        args.time_limit = 10
        spec = "lazy-gbfs(ff(cost=one),preferred=true)"
        rows, problems = run_config(corvid, spec, all_tasks, optimal, args, "target 1")
        unsolved = [r["domain"] + "/" + r["problem"] for r in rows if r["status"] != "solved"]
        targets.append({"target": "GBFS+h_FF solves every sample task within 10 s",
                        "planner": spec, "passed": not unsolved and not problems,
                        "unsolved": unsolved, "problems": problems, "rows": rows})

        args.time_limit = 60
        spec = "astar(blind)"
        gripper = [t for t in all_tasks if t[0] == "gripper"]
        rows, problems = run_config(corvid, spec, gripper, optimal, args, "target 2", True)
        big = [r for r in rows if r["status"] == "solved" and (r["expanded"] or 0) >= 100000]
        best = max(big, key=lambda r: r["expanded"]) if big else None
        rate = best["expansions_per_cpu_second"] if best else 0
        targets.append({"target": "blind search >= 1M expansions/s on gripper",
                        "planner": spec, "task": best and best["problem"],
                        "expansions_per_cpu_second": rate,
                        "expansions_per_wall_second": best and best["expansions_per_second"],
                        "passed": bool(rate and rate >= 1e6 and not problems),
                        "problems": problems, "rows": rows})

        spec = "astar(lmcut)"
        chosen = [t for t in all_tasks
                  if t[0] in ("blocks", "gripper", "logistics00", "miconic", "depot")]
        rows, problems = run_config(corvid, spec, chosen, optimal, args, "target 3", True)
        unsolved = [r["domain"] + "/" + r["problem"] for r in rows if r["status"] != "solved"]
        targets.append({"target": "A*+LM-cut proves the optimal costs of blocks, gripper, "
                                  "logistics, miconic, depot within 60 s each",
                        "planner": spec, "passed": not unsolved and not problems,
                        "unsolved": unsolved, "problems": problems, "rows": rows})
        print()
        for t in targets:
            extra = ""
            if "expansions_per_cpu_second" in t:
                extra = " ({:.0f} expansions per CPU second on {})".format(
                    t["expansions_per_cpu_second"] or 0, t["task"])
            print("{}: {}{}".format("PASS" if t["passed"] else "FAIL", t["target"], extra))
            for p in t.get("problems", []) + ["unsolved: " + u for u in t.get("unsolved", [])]:
                print("    " + p)
        report["targets"] = targets
        ok = all(t["passed"] for t in targets)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
