"""IPC scores over run records.

- coverage: 1 for a solved run, 0 otherwise;
- quality (IPC satisficing): C*/C for a solved run with cost C, where C* is the best known
  cost of the problem: the lowest of the reference cost (if given) and every cost any run of
  the suite found; 0 when unsolved;
- agile (IPC 2018): 1 when solved within 1 s, 1 - log(t)/log(T) for 1 s < t <= T, 0 when
  unsolved or later than T, with t the time to the (first) solution and T the time limit.

Per (planner, problem) a score is the mean over its seeds; per domain, the sum over the
domain's problems.
"""

import csv
import math


def load_reference_costs(path):
    """{(domain, problem): cost} from a CSV with columns domain, problem, cost (header row
    anywhere, problem names with or without .pddl)."""
    costs = {}
    if not path:
        return costs
    with open(path, newline="") as f:
        for row in csv.reader(f):
            if len(row) < 3:
                continue
            try:
                cost = float(row[2])
            except ValueError:
                continue
            name = row[1].strip()
            if name.endswith(".pddl"):
                name = name[:-5]
            costs[(row[0].strip(), name)] = cost
    return costs


def best_known_costs(records, reference=None):
    best = dict(reference or {})
    for r in records:
        if r.get("solved") and r.get("cost") is not None:
            key = (r["domain"], r["problem"])
            best[key] = min(best.get(key, math.inf), float(r["cost"]))
    return best


def quality_score(cost, best):
    if cost is None or best is None:
        return 0.0
    if cost <= 0:
        return 1.0 if best <= 0 else 0.0
    return min(1.0, best / cost)


def agile_score(seconds, time_limit):
    if seconds is None or seconds > time_limit:
        return 0.0
    if seconds <= 1.0:
        return 1.0
    if time_limit <= 1.0:
        return 0.0
    return 1.0 - math.log(seconds) / math.log(time_limit)


def score_records(records, reference=None):
    """Adds `coverage`, `quality`, `agile` and `best_known_cost` to every record (in place)
    and returns the records."""
    best = best_known_costs(records, reference)
    for r in records:
        key = (r["domain"], r["problem"])
        r["best_known_cost"] = best.get(key)
        solved = bool(r.get("solved"))
        r["coverage"] = 1.0 if solved else 0.0
        r["quality"] = quality_score(r.get("cost"), best.get(key)) if solved else 0.0
        r["agile"] = agile_score(r.get("solve_time"), r["time_limit"]) if solved else 0.0
    return records


def aggregate(records):
    """{planner: {domain: {"problems": n, "coverage", "quality", "agile"}}}, each score the
    sum over the domain's problems of the per-problem mean over seeds."""
    per_problem = {}
    for r in records:
        key = (r["planner"], r["domain"], r["problem"])
        per_problem.setdefault(key, []).append(r)
    table = {}
    for (planner, domain, _problem), runs in sorted(per_problem.items()):
        cell = table.setdefault(planner, {}).setdefault(
            domain, {"problems": 0, "coverage": 0.0, "quality": 0.0, "agile": 0.0})
        cell["problems"] += 1
        for score in ("coverage", "quality", "agile"):
            cell[score] += sum(r[score] for r in runs) / len(runs)
    return table
