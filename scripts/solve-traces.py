#!/usr/bin/env python3
"""How bound solves progress, from the traces of `corvid solve --trace-levels`.

Reads summary.json files (or folders holding one, or folders of such folders, as
`scripts/bench-puzzles.py --out` leaves them) and, for one bound level, prints:
  - the solver runs: how many reached a feasible point (final constraint violation, max norm,
    at most --feasible) and their iterations;
  - for each early stop, the rules of the Ipopt adapter replayed on the traces: the
    no-progress stop (optim::SolverOptions::progressIterations K, progressFactor F,
    progressViolation V; K 0 = off), alone and together with each violation schedule
    (violationSchedule, "I:V,I:V,...": give up once the smallest violation so far is above V
    at iteration I): how many of the feasible runs it would have cut (lost), and how many
    iterations it would have saved on the others.

A rule can only be judged where it stops a run no later than the run ended in the traced
solve: run the search with a stop at least as late as every rule tried (e.g.
`-- --progress-iterations 50 --trace-levels 3`). Runs the traced solve cut itself are
counted as infeasible (what they would have done later is unknown).

usage: scripts/solve-traces.py RESULTS... [--level 3] [--k 0 20 30 40 50]
                               [--factor 0.5 0.25] [--schedule 20:1,40:0.3,60:0.1 ...]
                               [--feasible 1e-5] [--json FILE]
"""
import argparse
import json
import os
import sys


def summaries(paths):
    for p in paths:
        if os.path.isfile(p):
            yield p
        elif os.path.isfile(os.path.join(p, "summary.json")):
            yield os.path.join(p, "summary.json")
        elif os.path.isdir(p):
            for d in sorted(os.listdir(p)):
                f = os.path.join(p, d, "summary.json")
                if os.path.isfile(f):
                    yield f
        else:
            sys.exit(f"solve-traces: {p}: no such file or folder")


def load_runs(paths, level):
    runs = []
    for f in summaries(paths):
        try:
            with open(f) as fh:
                j = json.load(fh)
        except (OSError, json.JSONDecodeError) as e:
            sys.exit(f"solve-traces: {f}: {e}")
        for e in j.get("evaluations", []):
            if e.get("level") != level:
                continue
            for t in e.get("traces", []):
                v = t.get("violation", [])
                if v:
                    runs.append({"file": f, "skeleton": e.get("skeleton", ""), "violation": v})
    return runs


def stop_at(v, k, factor, threshold):
    """Iteration at which the no-progress rule ends the run, or None (same as the adapter:
    after iteration n - 1, with n >= 2k entries, the smallest violation of the last k entries
    is above `threshold` and not below `factor` times the smallest one before them)."""
    best_before = float("inf")
    for n in range(1, len(v) + 1):
        if n >= 2 * k:
            best_before = min(best_before, v[n - k - 1]) if n > 2 * k else min(v[: n - k])
            recent = min(v[n - k : n])
            if recent > threshold and recent >= factor * best_before:
                return n - 1
    return None


def schedule_stop(v, schedule):
    """Iteration at which the violation schedule ends the run, or None."""
    best = float("inf")
    for n, x in enumerate(v):
        best = min(best, x)
        if any(n >= i and best > limit for i, limit in schedule):
            return n
    return None


def parse_schedule(text):
    if text == "none":
        return []
    try:
        entries = [e.split(":") for e in text.split(",")]
        out = [(int(i), float(limit)) for i, limit in entries]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected 'none' or I:V,I:V,..., got '{text}'")
    if any(i < 0 or limit < 0 for i, limit in out):
        raise argparse.ArgumentTypeError(f"iterations and violations must be >= 0: '{text}'")
    return out


def percentile(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))] if xs else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="+")
    ap.add_argument("--level", type=int, default=3, choices=[1, 2, 3])
    ap.add_argument("--k", type=int, nargs="+", default=[0, 20, 25, 30, 40, 50])
    ap.add_argument("--schedule", type=parse_schedule, nargs="+", default=[[]],
                    help="violation schedules to try ('none' or I:V,I:V,...)")
    ap.add_argument("--factor", type=float, nargs="+", default=[0.5])
    ap.add_argument("--threshold", type=float, default=1e-2)
    ap.add_argument("--feasible", type=float, default=1e-5)
    ap.add_argument("--json")
    a = ap.parse_args()
    runs = load_runs(a.results, a.level)
    if not runs:
        sys.exit(f"solve-traces: no P{a.level} traces (run corvid solve with --trace-levels {a.level})")
    ok = [r for r in runs if r["violation"][-1] <= a.feasible]
    bad = [r for r in runs if r["violation"][-1] > a.feasible]
    its = lambda rs: [len(r["violation"]) - 1 for r in rs]
    print(f"P{a.level} solver runs: {len(runs)}; feasible {len(ok)}, infeasible {len(bad)}")
    for name, rs in (("feasible", ok), ("infeasible", bad)):
        i = its(rs)
        if i:
            print(f"  {name:10s} iterations: median {percentile(i, 0.5)}, 90 % {percentile(i, 0.9)}, "
                  f"max {max(i)}, total {sum(i)}")
    print(f"\n{'schedule':>24} {'K':>4} {'factor':>6}  {'lost feasible':>13}  "
          f"{'iterations saved on the infeasible':>34}")
    table = []
    total = sum(its(bad))
    for schedule in a.schedule:
        name = ",".join(f"{i}:{limit:g}" for i, limit in schedule) or "none"
        for k in a.k:
            for f in a.factor if k > 0 else [a.factor[0]]:
                def stop(v):
                    found = [x for x in (stop_at(v, k, f, a.threshold) if k > 0 else None,
                                         schedule_stop(v, schedule)) if x is not None]
                    return min(found) if found else None
                lost = sum(1 for r in ok if stop(r["violation"]) is not None)
                saved = 0
                for r in bad:
                    at = stop(r["violation"])
                    if at is not None:
                        saved += len(r["violation"]) - 1 - at
                table.append({"schedule": name, "k": k, "factor": f, "lost": lost,
                              "feasible": len(ok), "saved": saved, "infeasibleIterations": total})
                print(f"{name:>24} {k:>4} {f:>6.3g}  {lost:>6} of {len(ok):<4}  {saved:>14} of {total} "
                      f"({100.0 * saved / max(1, total):.0f} %)")
    if a.json:
        tmp = a.json + ".tmp"
        with open(tmp, "w") as fh:
            json.dump({"level": a.level, "runs": len(runs), "feasible": len(ok), "rules": table}, fh, indent=1)
        os.replace(tmp, a.json)


if __name__ == "__main__":
    main()
