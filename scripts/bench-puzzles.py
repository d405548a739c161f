#!/usr/bin/env python3
"""Benchmark of `corvid solve` on the RSS'18 puzzles and corvid's own (issue 5).

For each puzzle and seed: time to the first solution (wall and CPU), solutions found within
the time limit (and the time of the 12th), best P3 cost, how many solutions pass
`corvid verify`, and per bound level the number of solves, how many were feasible and their
mean solve time. CPU is user + system time of the solve and all its bound processes: the
total of the run (from the operating system) and at the first solution (as recorded by
corvid in summary.json, "cpuTime"). Prints a table and writes JSON (--json).

Puzzles are named `1`..`6` (problems/rss18/pN), `rss18/p4`, `puzzles/relay-throw`, or a
problem folder path.

Targets (issue 5): first solution within 1.5 s on problems 1-5 and 6 s on problem 6;
12 solutions within 30 s on each; every solution passing verify.

usage: scripts/bench-puzzles.py [--corvid build/bin/corvid] [--seeds 1 2 3]
                                [--problems 1 2 3 4 5 6 puzzles/relay-throw]
                                [--time-limit 60] [--solutions 12] [--threads 0]
                                [--nice 10] [--out bench-puzzles] [--json bench.json]
                                [-- extra corvid solve options]
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def problem_dir(name):
    if name.isdigit():
        return os.path.join(ROOT, "problems", "rss18", f"p{name}")
    if os.path.isdir(name):
        return os.path.abspath(name)
    return os.path.join(ROOT, "problems", name)


def short_name(name):
    return f"p{name}" if name.isdigit() else os.path.basename(os.path.normpath(name))


def children_cpu():
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


def run_one(corvid, problem, seed, args):
    out = os.path.join(args.out, f"{short_name(problem)}-seed{seed}")
    cmd = [corvid, "solve", problem_dir(problem),
           "--seed", str(seed), "--time-limit", str(args.time_limit),
           "--solutions", str(args.solutions), "--threads", str(args.threads),
           "--out", out, "--quiet"] + args.extra
    if args.nice:
        cmd = ["nice", "-n", str(args.nice)] + cmd
    cpu0 = children_cpu()
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - start
    rec = {"problem": short_name(problem), "seed": seed, "exit": proc.returncode,
           "wall": wall, "cpu": children_cpu() - cpu0, "command": " ".join(cmd)}
    summary_path = os.path.join(out, "summary.json")
    if not os.path.exists(summary_path):
        rec["error"] = (proc.stderr or proc.stdout).strip()[-400:]
        return rec
    with open(summary_path) as f:
        s = json.load(f)
    sols = s.get("solutions", [])
    rec["solutions"] = len(sols)
    rec["first_solution_s"] = sols[0]["time"] if sols else None
    rec["first_solution_cpu_s"] = sols[0].get("cpuTime") if sols else None
    rec["first_plan"] = sols[0]["plan"] if sols else None
    rec["twelfth_solution_s"] = sols[11]["time"] if len(sols) >= 12 else None
    rec["best_cost"] = min((x["cost"] for x in sols), default=None)
    rec["best_plan"] = min(sols, key=lambda x: x["cost"])["plan"] if sols else None
    evals = s.get("evaluations", [])
    first = rec["first_solution_s"]
    per_level = {}
    for lvl in (1, 2, 3):
        ev = [e for e in evals if e["level"] == lvl]
        before = [e for e in ev if first is not None and e["time"] <= first]
        per_level[f"P{lvl}"] = {
            "count": len(ev),
            "feasible": sum(1 for e in ev if e["feasible"]),
            "mean_s": statistics.mean(e["seconds"] for e in ev) if ev else None,
            "total_s": sum(e["seconds"] for e in ev),
            "before_first": len(before) if first is not None else None,
        }
    rec["bounds"] = per_level
    rec["nodes"] = s.get("stats", {}).get("nodes")
    verified = 0
    for k in range(1, len(sols) + 1):
        traj = os.path.join(out, f"solution-{k}", "trajectory.json")
        if os.path.exists(traj):
            v = subprocess.run([corvid, "verify", traj, "--quiet"], capture_output=True, text=True)
            verified += v.returncode == 0
    rec["verified"] = verified
    return rec


def fmt(x, spec="{:.2f}"):
    return "-" if x is None else spec.format(x)


HEADER = ("puzzle        seed exit first[s] cpu[s] 12th[s] sols verif best-cost  run-cpu  nodes"
          "   P1 n/feas/mean[ms]  P2 n/feas/mean[ms]  P3 n/feas/mean[ms]")


def row(r):
    if "error" in r:
        return f"{r['problem']:<13} {r['seed']:<4} {r['exit']:<4} error: {r['error'][:80]}"
    b = r["bounds"]
    lv = "  ".join(f"{b[k]['count']:>5}/{b[k]['feasible']:<4}/"
                   f"{fmt(b[k]['mean_s'] and b[k]['mean_s'] * 1e3, '{:<7.0f}')}"
                   for k in ("P1", "P2", "P3"))
    return (f"{r['problem']:<13} {r['seed']:<4} {r['exit']:<4} {fmt(r['first_solution_s']):>8} "
            f"{fmt(r['first_solution_cpu_s']):>6} {fmt(r['twelfth_solution_s']):>7} "
            f"{r['solutions']:>4} {r['verified']:>5} {fmt(r['best_cost'], '{:<10.4g}')} "
            f"{r['cpu']:>7.1f} {r['nodes']:>6}  {lv}")


def split_extra(argv):
    """(own arguments, extra corvid solve options): the options after a lone `--`."""
    if "--" not in argv:
        return argv, []
    i = argv.index("--")
    return argv[:i], argv[i + 1:]


def main():
    argv, extra = split_extra(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--corvid", default=os.path.join(ROOT, "build", "bin", "corvid"))
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--problems", nargs="+", default=["1", "2", "3", "4", "5", "6"])
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--solutions", type=int, default=12)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--nice", type=int, default=0, help="run the solves under nice -n N")
    ap.add_argument("--out", default="bench-puzzles")
    ap.add_argument("--json", default=None, help="write all records here")
    args = ap.parse_args(argv)
    args.extra = extra
    if not os.path.exists(args.corvid):
        sys.exit(f"bench-puzzles: no corvid executable at {args.corvid} (use --corvid)")

    records = []
    print(HEADER)
    for p in args.problems:
        for seed in args.seeds:
            r = run_one(args.corvid, p, seed, args)
            records.append(r)
            print(row(r), flush=True)
    if args.json:
        # A temporary name, then the rename: an interrupted run leaves no half-written file.
        tmp = args.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"settings": vars(args), "records": records}, f, indent=1)
        os.replace(tmp, args.json)
        print(f"records written to {args.json}")


if __name__ == "__main__":
    main()
