#!/usr/bin/env python3
"""Benchmark of the bounds on a fixed set of skeletons: each solved alone at P1, P2 and P3.

A search under a time limit is chaotic: a change to a bound moves which solves finish before
the limit, and one-seed comparisons of `scripts/bench-puzzles.py` vary by 30-45 % on p1-p3
(docs/pathopt.md, session 16). Here every skeleton of a list is solved on its own
(`corvid solve DIR --skeleton S`, one thread each, --jobs in parallel) with CPU-time limits
only, so a run is deterministic and two builds compare skeleton by skeleton: how many reach
P2 and P3 feasibility (P3 feasible = a verified solution), and the seconds spent per level.

The default list, scripts/bench/skeletons.tsv, holds the 197 skeletons that the search sent
to P3 on p1-p5, relay-throw and push-to-pad in 30 s runs (a P2-feasible skeleton, mostly
not P3-feasible): the programs where the search spends its time.

usage: scripts/bench-skeletons.py [--corvid build/bin/corvid] [--list scripts/bench/skeletons.tsv]
                                  [--jobs 2] [--out bench-skeletons] [--json F]
                                  [--baseline OTHER.json] [-- extra corvid solve options]
"""
import argparse
import collections
import concurrent.futures
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
_spec = importlib.util.spec_from_file_location("bench_puzzles", os.path.join(HERE, "bench-puzzles.py"))
bench_puzzles = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench_puzzles)


def read_list(path):
    items = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            if "\t" not in line:
                sys.exit(f"{path}:{n}:1: expected 'puzzle<TAB>skeleton'")
            puzzle, skeleton = line.split("\t", 1)
            items.append({"puzzle": puzzle, "skeleton": skeleton})
    return items


def solve_one(args, i, item):
    out = os.path.join(args.out, str(i))
    cmd = [args.corvid, "solve", bench_puzzles.problem_dir(item["puzzle"]), "--skeleton",
           item["skeleton"], "--out", out, "--quiet", "--threads", "1"] + args.extra
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    rec = {"index": i, "puzzle": item["puzzle"], "skeleton": item["skeleton"],
           "exit": proc.returncode, "wall": time.monotonic() - start}
    try:
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError):
        rec["error"] = (proc.stderr or proc.stdout).strip()[-300:]
        return rec
    for e in s.get("evaluations", []):
        rec[f"P{e['level']}"] = {"feasible": e["feasible"], "seconds": e["seconds"],
                                 "iterations": e["iterations"], "cost": e["cost"],
                                 "status": e["status"]}
    rec["solution"] = bool(s.get("solutions"))
    return rec


def level(r, k):
    return r.get(f"P{k}", {})


def table(records):
    by = collections.OrderedDict()
    for r in records:
        by.setdefault(bench_puzzles.short_name(r["puzzle"]), []).append(r)
    print("puzzle        skeletons  P2-feas  P3-feas  P2[s]   P3[s]   wall[s]")
    rows = list(by.items()) + [("total", records)]
    for name, rs in rows:
        p2 = sum(1 for r in rs if level(r, 2).get("feasible"))
        p3 = sum(1 for r in rs if r.get("solution"))
        s2 = sum(level(r, 2).get("seconds", 0) for r in rs)
        s3 = sum(level(r, 3).get("seconds", 0) for r in rs)
        wall = sum(r["wall"] for r in rs)
        print(f"{name:<13} {len(rs):>9} {p2:>8} {p3:>8} {s2:>6.1f} {s3:>7.1f} {wall:>8.1f}")


def compare(records, baseline_path):
    with open(baseline_path) as f:
        base = {(r["puzzle"], r["skeleton"]): r for r in json.load(f)["records"]}
    won, lost = [], []
    for r in records:
        b = base.get((r["puzzle"], r["skeleton"]))
        if b is None or b.get("solution") == r.get("solution"):
            continue
        (won if r.get("solution") else lost).append(r)
    for label, rs in (("now P3-feasible", won), ("no longer P3-feasible", lost)):
        for r in rs:
            print(f"{label}: {bench_puzzles.short_name(r['puzzle'])} {r['skeleton']}")
    common = [r for r in records if (r["puzzle"], r["skeleton"]) in base]
    t = sum(level(r, 3).get("seconds", 0) for r in common)
    tb = sum(level(base[(r["puzzle"], r["skeleton"])], 3).get("seconds", 0) for r in common)
    print(f"against {baseline_path}: +{len(won)} -{len(lost)} P3-feasible; "
          f"P3 seconds {t:.1f} / {tb:.1f} = {t / tb if tb else float('nan'):.2f}")


def main():
    argv, extra = bench_puzzles.split_extra(sys.argv[1:])
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--corvid", default=os.path.join(ROOT, "build", "bin", "corvid"))
    ap.add_argument("--list", default=os.path.join(HERE, "bench", "skeletons.tsv"))
    ap.add_argument("--jobs", type=int, default=2, help="skeletons solved at once")
    ap.add_argument("--out", default="bench-skeletons")
    ap.add_argument("--json", default=None, help="write all records here")
    ap.add_argument("--baseline", default=None, help="an earlier --json to compare with")
    args = ap.parse_args(argv)
    args.extra = extra
    items = read_list(args.list)
    if not items:
        sys.exit(f"{args.list}: no skeletons")
    with concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
        records = list(pool.map(lambda p: solve_one(args, *p), enumerate(items)))
    for r in records:
        if "error" in r:
            print(f"error: {r['puzzle']} {r['skeleton']}: {r['error']}", file=sys.stderr)
    table(records)
    if args.baseline:
        compare(records, args.baseline)
    if args.json:
        d = os.path.dirname(os.path.abspath(args.json))
        with tempfile.NamedTemporaryFile("w", dir=d, delete=False, suffix=".tmp") as f:
            json.dump({"settings": {"corvid": args.corvid, "list": args.list, "extra": extra},
                       "records": records}, f, indent=1)
        os.replace(f.name, args.json)
        print(f"records written to {args.json}")
    return 1 if any("error" in r for r in records) else 0


if __name__ == "__main__":
    sys.exit(main())
