"""Plots with matplotlib (Agg): best cost over time per problem and run (the seed's Fig. 4),
mean bound solve times by level and depth, feasible vs infeasible (Fig. 5), and coverage and
scores per planner. Each plot is written as PNG and SVG."""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .scores import aggregate  # noqa: E402

MAX_CLASSICAL_PANELS = 12


def _save(fig, folder, name):
    paths = []
    for ext in ("png", "svg"):
        path = os.path.join(folder, "%s.%s" % (name, ext))
        tmp = os.path.join(folder, ".tmp-%s.%s" % (name, ext))
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format=ext)
        os.replace(tmp, path)
        paths.append(path)
    plt.close(fig)
    return paths


def _grid(n):
    cols = min(3, n)
    return int(math.ceil(n / cols)), cols


def _steps(points, horizon):
    """(xs, ys) of a descending step function through (time, best-so-far) points."""
    xs, ys, best = [], [], None
    for t, c in sorted(points):
        if best is not None and c >= best:
            continue
        if best is not None:
            xs.append(t)
            ys.append(best)
        xs.append(t)
        ys.append(c)
        best = c
    if xs:
        xs.append(horizon)
        ys.append(ys[-1])
    return xs, ys


def cost_over_time(records, folder):
    """Fig. 4: one panel per problem with a solution; per run the best P3 cost so far (solid)
    and, where known, the P2 bound of that solution's skeleton (dotted)."""
    problems = {}
    lgp = any(r.get("lgp") and r.get("solved") for r in records)
    for r in records:
        if r.get("solved") and (bool(r.get("lgp")) == lgp):
            problems.setdefault((r["domain"], r["problem"]), []).append(r)
    if not problems:
        return []
    # Classical runs have one solution each: a few panels show the idea, dozens would not.
    title = "Best solution cost over time (solid: full path P3, dotted: P2 bound)"
    if not lgp and len(problems) > MAX_CLASSICAL_PANELS:
        problems = dict(sorted(problems.items())[:MAX_CLASSICAL_PANELS])
        title = "Solution cost over time, first %d problems" % MAX_CLASSICAL_PANELS
    rows, cols = _grid(len(problems))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    planners = sorted({r["planner"] for r in records})
    colours = {p: plt.cm.tab10(i % 10) for i, p in enumerate(planners)}
    for ax in axes.flat[len(problems):]:
        ax.axis("off")
    for ax, ((domain, problem), runs) in zip(axes.flat, sorted(problems.items())):
        labelled = set()
        for r in sorted(runs, key=lambda r: (r["planner"], r["seed"])):
            horizon = r["time_limit"]
            sols = (r.get("lgp") or {}).get("solutions")
            if sols:
                p3 = [(s["time"], s["cost"]) for s in sols]
                p2 = [(s["time"], s["p2_cost"]) for s in sols if s.get("p2_cost") is not None]
            else:
                p3, p2 = [(r["solve_time"] or r["wall_time"], r["cost"])], []
            label = r["planner"] if r["planner"] not in labelled else None
            labelled.add(r["planner"])
            xs, ys = _steps(p3, horizon)
            # A dot at each improvement shows when it came, also where equal lines overlap.
            ax.plot(xs, ys, "-", color=colours[r["planner"]], lw=1.3, label=label,
                    marker="o", ms=3, markevery=list(range(0, max(1, len(xs) - 1), 2)))
            if p2:
                xs, ys = _steps(p2, horizon)
                ax.plot(xs, ys, ":", color=colours[r["planner"]], lw=1.3)
            if sols:
                ax.annotate(str(len(sols)), (horizon, p3 and min(c for _, c in p3)),
                            fontsize=7, color=colours[r["planner"]], ha="left", va="center")
        ax.set_title("%s/%s" % (domain, problem), fontsize=9)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("best cost")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, folder, "cost-over-time")


def bound_times(records, folder):
    """Fig. 5: mean seconds per bound evaluation by skeleton depth, one panel per level,
    feasible and infeasible side by side; one figure per LGP planner."""
    paths = []
    for planner in sorted({r["planner"] for r in records if r.get("lgp")}):
        sums = {}
        for r in records:
            if r["planner"] != planner or not r.get("lgp"):
                continue
            for b in r["lgp"].get("bound_times") or []:
                s = sums.setdefault((b["level"], b["depth"], b["feasible"]), [0, 0.0])
                s[0] += b["count"]
                s[1] += b["seconds"]
        if not sums:
            continue
        levels = sorted({k[0] for k in sums})
        fig, axes = plt.subplots(1, len(levels), figsize=(4 * len(levels), 3.2), squeeze=False)
        for ax, level in zip(axes.flat, levels):
            depths = sorted({k[1] for k in sums if k[0] == level})
            for offset, feasible, colour in ((-0.2, True, "tab:green"),
                                             (0.2, False, "tab:red")):
                xs, ys, ns = [], [], []
                for d in depths:
                    s = sums.get((level, d, feasible))
                    if s and s[0]:
                        xs.append(d + offset)
                        ys.append(s[1] / s[0])
                        ns.append(s[0])
                if not xs:
                    continue
                ax.bar(xs, ys, width=0.4, color=colour,
                       label="feasible" if feasible else "infeasible")
                for x, y, n in zip(xs, ys, ns):
                    ax.text(x, y, "n=%d" % n, ha="center", va="bottom", fontsize=7)
            ax.set_xlim(min(depths) - 0.7, max(depths) + 0.7)
            ax.set_title("bound %s" % level, fontsize=10)
            ax.set_xlabel("skeleton length")
            ax.set_ylabel("mean solve time [s]")
            ax.set_xticks(depths)
            ax.grid(axis="y", alpha=0.3)
            ax.legend(fontsize=8)
        fig.suptitle("Mean bound solve times (%s)" % planner, fontsize=10)
        fig.tight_layout()
        paths += _save(fig, folder, "bound-times-%s" % planner)
    return paths


def scores(records, folder):
    """Coverage, quality and agile score per planner, stacked by domain."""
    agg = aggregate(records)
    planners = sorted(agg)
    domains = sorted({d for p in agg.values() for d in p})
    fig, axes = plt.subplots(1, 3, figsize=(4.2 * 3, 3.4 + 0.1 * len(planners)))
    for ax, key in zip(axes, ("coverage", "quality", "agile")):
        bottom = [0.0] * len(planners)
        for i, d in enumerate(domains):
            vals = [agg[p].get(d, {}).get(key, 0.0) for p in planners]
            ax.bar(range(len(planners)), vals, bottom=bottom, color=plt.cm.tab20(i % 20),
                   label=d)
            bottom = [b + v for b, v in zip(bottom, vals)]
        for x, total in enumerate(bottom):
            ax.text(x, total, "%.2f" % total, ha="center", va="bottom", fontsize=8)
        ax.set_xticks(range(len(planners)))
        ax.set_xticklabels(planners, rotation=25, ha="right", fontsize=8)
        ax.set_title(key, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    axes[-1].legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))
    fig.suptitle("Scores per planner (stacked by domain)", fontsize=10)
    fig.tight_layout()
    return _save(fig, folder, "scores")


def all_plots(records, folder):
    os.makedirs(folder, exist_ok=True)
    return cost_over_time(records, folder) + bound_times(records, folder) + \
        scores(records, folder)
