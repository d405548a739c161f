#!/usr/bin/env python3
"""Benchmark of `corvid solve` on the RSS'18 puzzles (problems/rss18/p1..p6).

For each puzzle and seed: wall time to the first solution, solutions found within the time
limit, best P3 cost, bound evaluations and mean solve time per level, and how many of the
solutions pass `corvid verify`. Prints a table and writes JSON (--json).

Targets (issue 5): first solution within 1.5 s on problems 1-5 and 6 s on problem 6;
12 solutions within 30 s on each; every solution passing verify.

usage: scripts/bench-puzzles.py [--corvid build/bin/corvid] [--seeds 1 2 3]
                                [--problems 1 2 3 4 5 6] [--time-limit 60] [--solutions 12]
                                [--threads 0] [--out bench-puzzles] [--json bench.json]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_one(corvid, problem, seed, args):
    out = os.path.join(args.out, f"p{problem}-seed{seed}")
    cmd = [corvid, "solve", os.path.join(ROOT, "problems", "rss18", f"p{problem}"),
           "--seed", str(seed), "--time-limit", str(args.time_limit),
           "--solutions", str(args.solutions), "--threads", str(args.threads),
           "--out", out, "--quiet"]
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - start
    rec = {"problem": problem, "seed": seed, "exit": proc.returncode, "wall": wall,
           "command": " ".join(cmd)}
    summary_path = os.path.join(out, "summary.json")
    if not os.path.exists(summary_path):
        rec["error"] = (proc.stderr or proc.stdout).strip()[-400:]
        return rec
    with open(summary_path) as f:
        s = json.load(f)
    sols = s.get("solutions", [])
    rec["solutions"] = len(sols)
    rec["first_solution_s"] = sols[0]["time"] if sols else None
    rec["twelfth_solution_s"] = sols[11]["time"] if len(sols) >= 12 else None
    rec["best_cost"] = min((x["cost"] for x in sols), default=None)
    rec["best_plan"] = min(sols, key=lambda x: x["cost"])["plan"] if sols else None
    per_level = {}
    for lvl in (1, 2, 3):
        ev = [e for e in s.get("evaluations", []) if e["level"] == lvl]
        per_level[f"P{lvl}"] = {
            "count": len(ev),
            "feasible": sum(1 for e in ev if e["feasible"]),
            "mean_s": statistics.mean(e["seconds"] for e in ev) if ev else None,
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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--corvid", default=os.path.join(ROOT, "build", "bin", "corvid"))
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--problems", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--solutions", type=int, default=12)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--out", default="bench-puzzles")
    ap.add_argument("--json", default=None, help="write all records here")
    args = ap.parse_args()
    if not os.path.exists(args.corvid):
        sys.exit(f"bench-puzzles: no corvid executable at {args.corvid} (use --corvid)")

    records = []
    header = ("prob seed exit  first[s] 12th[s] sols verified best-cost   nodes  "
              "P1 n/mean[ms]   P2 n/mean[ms]   P3 n/mean[ms]")
    print(header)
    for p in args.problems:
        for seed in args.seeds:
            r = run_one(args.corvid, p, seed, args)
            records.append(r)
            if "error" in r:
                print(f"p{p:<3} {seed:<4} {r['exit']:<4}  error: {r['error'][:80]}")
                continue
            b = r["bounds"]
            lv = "  ".join(f"{b[k]['count']:>5}/{fmt(b[k]['mean_s'] and b[k]['mean_s'] * 1e3, '{:<8.1f}')}"
                           for k in ("P1", "P2", "P3"))
            print(f"p{p:<3} {seed:<4} {r['exit']:<4}  {fmt(r['first_solution_s']):>7} "
                  f"{fmt(r['twelfth_solution_s']):>7} {r['solutions']:>4} {r['verified']:>8} "
                  f"{fmt(r['best_cost'], '{:<10.4g}')} {r['nodes']:>6}  {lv}", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"settings": vars(args), "records": records}, f, indent=1)
        print(f"records written to {args.json}")


if __name__ == "__main__":
    main()
