"""Result files: results.json (every record), results.csv (one flat row per run) and OMPL
benchmark logs (one experiment per problem), the format ompl_benchmark_statistics.py and
Planner Arena read."""

import csv
import io
import json
import os

from . import exit_codes
from .records import write_atomic

LEVELS = ("P1", "P2", "P3")

CSV_COLUMNS = [
    "run_id", "index", "suite", "kind", "domain", "problem", "planner", "planner_options",
    "seed", "time_limit", "memory_limit", "host", "cpu", "cores", "corvid_version", "started",
    "status", "exit_code", "killed_for", "solved", "wall_time", "cpu_time", "solve_time",
    "max_rss_mib", "cost", "plan_length", "expansions", "generated", "best_known_cost",
    "coverage", "quality", "agile", "lgp_solutions", "lgp_first_solution_time",
    "lgp_best_cost", "lgp_search_status", "lgp_nodes", "lgp_expanded", "verified",
    "verify_checked",
] + ["%s_%s" % (lv, f) for lv in LEVELS for f in ("count", "feasible", "mean_seconds")]


def flat_row(r):
    row = {c: r.get(c) for c in CSV_COLUMNS}
    row["planner_options"] = " ".join(r.get("planner_options") or [])
    lgp = r.get("lgp") or {}
    row["lgp_solutions"] = lgp.get("num_solutions")
    row["lgp_first_solution_time"] = lgp.get("first_solution_time")
    row["lgp_best_cost"] = lgp.get("best_cost")
    row["lgp_search_status"] = lgp.get("search_status")
    row["lgp_nodes"] = (lgp.get("search") or {}).get("nodes")
    row["lgp_expanded"] = (lgp.get("search") or {}).get("expanded")
    row["verified"] = (r.get("verify") or {}).get("passed")
    row["verify_checked"] = (r.get("verify") or {}).get("checked")
    for lv in LEVELS:
        b = (lgp.get("bounds") or {}).get(lv) or {}
        row["%s_count" % lv] = b.get("count")
        row["%s_feasible" % lv] = b.get("feasible")
        row["%s_mean_seconds" % lv] = b.get("mean_seconds")
    return row


def write_csv(path, records):
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=CSV_COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in records:
        w.writerow({k: ("" if v is None else v) for k, v in flat_row(r).items()})
    write_atomic(path, buf.getvalue())


def write_json(path, records, suite_info):
    write_atomic(path, json.dumps({"format": "corvid-bench-results/1", "suite": suite_info,
                                   "runs": records}, indent=1) + "\n")


# (name in the log, type, function of a record). Names may hold spaces: the OMPL reader
# joins them with underscores into column names.
RUN_PROPERTIES = [
    ("status", "ENUM", lambda r: exit_codes.ALL_STATUSES.index(r["status"])),
    ("solved", "BOOLEAN", lambda r: int(bool(r.get("solved")))),
    ("time", "REAL", lambda r: r.get("wall_time")),
    ("cpu time", "REAL", lambda r: r.get("cpu_time")),
    ("solve time", "REAL", lambda r: r.get("solve_time")),
    ("memory", "REAL", lambda r: r.get("max_rss_mib")),
    ("cost", "REAL", lambda r: r.get("cost")),
    ("plan length", "INTEGER", lambda r: r.get("plan_length")),
    ("expansions", "INTEGER", lambda r: r.get("expansions")),
    ("generated", "INTEGER", lambda r: r.get("generated")),
    ("seed", "INTEGER", lambda r: r.get("seed")),
    ("exit code", "INTEGER", lambda r: r.get("exit_code")),
    ("quality score", "REAL", lambda r: r.get("quality")),
    ("agile score", "REAL", lambda r: r.get("agile")),
    ("solutions", "INTEGER", lambda r: (r.get("lgp") or {}).get("num_solutions")),
    ("first solution time", "REAL", lambda r: (r.get("lgp") or {}).get("first_solution_time")),
    ("verified solutions", "INTEGER", lambda r: (r.get("verify") or {}).get("passed")),
    ("search nodes", "INTEGER", lambda r: ((r.get("lgp") or {}).get("search") or {}).get("nodes")),
    ("search expanded", "INTEGER",
     lambda r: ((r.get("lgp") or {}).get("search") or {}).get("expanded")),
] + [("%s %s" % (lv, what), typ,
      (lambda lv, key: lambda r: ((r.get("lgp") or {}).get("bounds") or {}).get(lv, {}).get(key))
      (lv, key))
     for lv in LEVELS
     for what, key, typ in (("bounds", "count", "INTEGER"), ("feasible", "feasible", "INTEGER"),
                            ("mean bound time", "mean_seconds", "REAL"))]


def _value(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _one_line(text):
    return " ".join(str(text).split()) or "-"


def ompl_log(problem_records, suite_info):
    """The text of one OMPL benchmark log for the records of one problem (all planners,
    all seeds)."""
    first = problem_records[0]
    planners = []
    for r in problem_records:
        if r["planner"] not in planners:
            planners.append(r["planner"])
    version = first.get("corvid_version", "corvid unknown").split()
    out = io.StringIO()
    w = out.write
    w("corvid version %s\n" % (version[-1] if version else "unknown"))
    w("Experiment %s\n" % _one_line("%s.%s.%s" % (suite_info["name"], first["domain"],
                                                   first["problem"])).replace(" ", "_"))
    w("3 experiment properties\n")
    w("domain TEXT = %s\n" % _one_line(first["domain"]))
    w("problem TEXT = %s\n" % _one_line(first["problem"]))
    w("kind TEXT = %s\n" % first["kind"])
    w("Running on %s\n" % _one_line(first.get("host", "unknown")).replace(" ", "_"))
    w("Starting at %s\n" % min(r.get("started", "") for r in problem_records))
    w("<<<|\n")
    w("suite: %s\n" % suite_info.get("path"))
    for key in ("domain_file", "problem_file", "problem_dir"):
        if first.get(key):
            w("%s: %s\n" % (key, first[key]))
    w("|>>>\n")
    w("<<<|\n%s (%s cores)\n|>>>\n" % (first.get("cpu", "unknown"), first.get("cores", "?")))
    w("%d is the random seed\n" % min(r["seed"] for r in problem_records))
    w("%s seconds per run\n" % _value(float(first["time_limit"])))
    w("%s MB per run\n" % _value(float(first["memory_limit"])))
    seeds = {r["seed"] for r in problem_records}
    w("%d runs per planner\n" % len(seeds))
    w("%s seconds spent to collect the data\n"
      % _value(float(sum(r.get("wall_time") or 0.0 for r in problem_records))))
    w("1 enum types\n")
    w("status|%s\n" % "|".join(exit_codes.ALL_STATUSES))
    w("%d planners\n" % len(planners))
    for name in planners:
        runs = sorted((r for r in problem_records if r["planner"] == name),
                      key=lambda r: r["seed"])
        w("%s\n" % name)
        options = runs[0].get("planner_options") or []
        w("%d common properties\n" % 2)
        w("options = %s\n" % (_one_line(" ".join(options)) if options else "(none)"))
        w("command = %s\n" % _one_line(" ".join(runs[0].get("command") or [])))
        w("%d properties for each run\n" % len(RUN_PROPERTIES))
        for prop, typ, _ in RUN_PROPERTIES:
            w("%s %s\n" % (prop, typ))
        w("%d runs\n" % len(runs))
        for r in runs:
            w("".join("%s; " % _value(fn(r)) for _, _, fn in RUN_PROPERTIES) + "\n")
        if runs[0]["kind"] == "lgp":
            w("2 progress properties for each run\ntime REAL\nbest cost REAL\n")
            w("%d runs\n" % len(runs))
            for r in runs:
                best, samples = None, []
                for s in (r.get("lgp") or {}).get("solutions") or []:
                    best = s["cost"] if best is None else min(best, s["cost"])
                    samples.append("%s,%s,;" % (_value(float(s["time"])), _value(float(best))))
                w("".join(samples) + "\n")
        w(".\n")
    return out.getvalue()


def write_ompl_logs(folder, records, suite_info):
    """One log per problem under `folder`; returns their paths."""
    by_problem = {}
    for r in records:
        by_problem.setdefault((r["domain"], r["problem"]), []).append(r)
    paths = []
    for (domain, problem), recs in sorted(by_problem.items()):
        path = os.path.join(folder, "%s.%s.log" % (domain, problem))
        write_atomic(path, ompl_log(recs, suite_info))
        paths.append(path)
    return paths
