"""Markdown and HTML reports: per-domain coverage, quality and agile scores per planner,
and a per-problem table of status, cost and time."""

import html

from .exit_codes import FAILED_STATUSES
from .scores import aggregate

SCORES = (("coverage", "Coverage"), ("quality", "IPC quality score (best known cost / cost)"),
          ("agile", "Agile score (1 within 1 s, then 1 - log t / log T)"))


def _fmt(x, digits=2):
    if x is None:
        return "-"
    if isinstance(x, float):
        return ("%.*f" % (digits, x)).rstrip("0").rstrip(".") if x != int(x) else "%d" % x
    return str(x)


def tables(records):
    """A list of (title, header, rows) tables, shared by both report formats."""
    agg = aggregate(records)
    planners = sorted(agg)
    domains = sorted({d for p in agg.values() for d in p})
    out = []
    totals = {p: {"runs": 0, "solved": 0, "failed": 0} for p in planners}
    for r in records:
        t = totals[r["planner"]]
        t["runs"] += 1
        t["solved"] += 1 if r.get("solved") else 0
        t["failed"] += 1 if r["status"] in FAILED_STATUSES else 0
    rows = []
    for p in planners:
        s = {k: sum(c[k] for c in agg[p].values()) for k in ("coverage", "quality", "agile")}
        n = sum(c["problems"] for c in agg[p].values())
        rows.append([p, totals[p]["runs"], totals[p]["solved"], totals[p]["failed"],
                     "%s / %d" % (_fmt(s["coverage"]), n), _fmt(s["quality"]),
                     _fmt(s["agile"])])
    out.append(("Planners", ["planner", "runs", "solved runs", "failed runs", "coverage",
                             "quality", "agile"], rows))
    for key, title in SCORES:
        rows = []
        for d in domains:
            n = max(agg[p].get(d, {}).get("problems", 0) for p in planners)
            row = ["%s (%d)" % (d, n)]
            for p in planners:
                cell = agg[p].get(d)
                row.append(_fmt(cell[key]) if cell else "-")
            rows.append(row)
        row = ["total"]
        for p in planners:
            row.append(_fmt(sum(c[key] for c in agg[p].values())))
        rows.append(row)
        out.append((title + ", per domain", ["domain (problems)"] + planners, rows))
    per = {}
    for r in records:
        per.setdefault((r["domain"], r["problem"]), {}).setdefault(r["planner"], []).append(r)
    rows = []
    for (d, prob), by_planner in sorted(per.items()):
        best = None
        row = ["%s/%s" % (d, prob)]
        for p in planners:
            runs = sorted(by_planner.get(p, []), key=lambda r: r["seed"])
            if not runs:
                row.append("-")
                continue
            solved = [r for r in runs if r.get("solved")]
            if solved:
                cost = min(r["cost"] for r in solved)
                t = sum(r["solve_time"] or 0 for r in solved) / len(solved)
                row.append("%d/%d, cost %s, %ss" % (len(solved), len(runs), _fmt(cost), _fmt(t)))
            else:
                row.append("0/%d, %s" % (len(runs), ", ".join(sorted({r["status"] for r in runs}))))
            best = runs[0].get("best_known_cost")
        row.append(_fmt(best))
        rows.append(row)
    out.append(("Problems (solved runs/runs, best cost, mean time to solution)",
                ["problem"] + planners + ["best known cost"], rows))
    lgp_rows = lgp_table(records)
    if lgp_rows:
        out.append(("LGP runs (bounds: feasible/evaluations, mean seconds, stopped at a limit)",
                    ["run", "status", "solutions", "first solution [s]", "best cost",
                     "P2 of best", "P1", "P2", "P3", "verified", "CPU [s]"], lgp_rows))
    return out


def _bounds_cell(level):
    if not level or not level.get("count"):
        return "-"
    text = "%d/%d, %ss" % (level["feasible"], level["count"], _fmt(level.get("mean_seconds")))
    return text + (", %d lim" % level["limited"] if level.get("limited") else "")


def lgp_table(records):
    """One row per LGP run: its search result and bound statistics."""
    rows = []
    for r in sorted(records, key=lambda r: (r["domain"], r["problem"], r["planner"], r["seed"])):
        lgp = r.get("lgp")
        if r.get("kind") != "lgp" and not lgp:
            continue
        lgp = lgp or {}
        sols = lgp.get("solutions") or []
        best = min(sols, key=lambda s: s["cost"]) if sols else {}
        bounds = lgp.get("bounds") or {}
        verify = r.get("verify")
        rows.append([r["run_id"], r["status"], lgp.get("num_solutions", 0),
                     _fmt(lgp.get("first_solution_time")), _fmt(lgp.get("best_cost")),
                     _fmt(best.get("p2_cost")),
                     _bounds_cell(bounds.get("P1")), _bounds_cell(bounds.get("P2")),
                     _bounds_cell(bounds.get("P3")),
                     "%d/%d" % (verify["passed"], verify["checked"]) if verify else "-",
                     _fmt(r.get("cpu_time"), 1)])
    return rows


def markdown(records, suite_info, galleries=()):
    lines = ["# Benchmark %s" % suite_info["name"], ""]
    lines.append("%d runs, time limit %s s, memory limit %s MiB, seeds %s; host %s, %s; %s."
                 % (len(records), _fmt(suite_info["time_limit"]), suite_info["memory_limit"],
                    ", ".join(str(s) for s in suite_info["seeds"]),
                    suite_info.get("host", "?"), suite_info.get("cpu", "?"),
                    suite_info.get("corvid_version", "?")))
    lines.append("")
    for title, header, rows in tables(records):
        lines += ["## " + title, "", "| " + " | ".join(header) + " |",
                  "|" + "|".join(["---"] + ["---:"] * (len(header) - 1)) + "|"]
        for row in rows:
            lines.append("| " + " | ".join(str(c).replace("|", "\\|") for c in row) + " |")
        lines.append("")
    if galleries:
        lines += ["## Solutions (3D views)", ""]
        lines += ["- [%s](%s): %s solutions, best cost %s" % (run_id, path, n, _fmt(cost))
                  for run_id, path, n, cost in galleries]
        lines.append("")
    return "\n".join(lines)


def html_report(records, suite_info, plots=(), galleries=()):
    e = html.escape
    parts = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
             "<title>Benchmark %s</title>" % e(suite_info["name"]),
             "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;"
             "margin-bottom:2em}td,th{border:1px solid #bbb;padding:3px 8px}"
             "td{text-align:right}td:first-child{text-align:left}th{background:#eee}"
             "img{max-width:100%;margin:4px 0 16px}</style></head><body>",
             "<h1>Benchmark %s</h1>" % e(suite_info["name"]),
             "<p>%d runs, time limit %s s, memory limit %s MiB, seeds %s; host %s, %s; %s.</p>"
             % (len(records), _fmt(suite_info["time_limit"]), suite_info["memory_limit"],
                e(", ".join(str(s) for s in suite_info["seeds"])), e(suite_info.get("host", "?")),
                e(suite_info.get("cpu", "?")), e(suite_info.get("corvid_version", "?")))]
    for title, header, rows in tables(records):
        parts.append("<h2>%s</h2><table><tr>%s</tr>" % (
            e(title), "".join("<th>%s</th>" % e(str(h)) for h in header)))
        for row in rows:
            parts.append("<tr>%s</tr>" % "".join("<td>%s</td>" % e(str(c)) for c in row))
        parts.append("</table>")
    if galleries:
        parts.append("<h2>Solutions (3D views)</h2><ul>")
        parts += ["<li><a href='%s'>%s</a>: %s solutions, best cost %s</li>"
                  % (e(path), e(run_id), n, e(_fmt(cost))) for run_id, path, n, cost in galleries]
        parts.append("</ul>")
    if plots:
        parts.append("<h2>Plots</h2>")
        parts += ["<div><a href='%s'><img src='%s' alt='%s'></a></div>" % (e(p), e(p), e(p))
                  for p in plots]
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"
