"""Plots with matplotlib (Agg): best cost over time per problem and run (the seed's Fig. 4),
mean bound solve times by level and depth, feasible vs infeasible (Fig. 5), and coverage and
scores per planner. Each plot is written as PNG and SVG."""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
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


def _improvements(solutions):
    """(time, P3 cost, P2 bound) of each solution that improved on the best so far."""
    out, best = [], None
    for sol in sorted(solutions, key=lambda x: x["time"]):
        if best is None or sol["cost"] < best:
            best = sol["cost"]
            out.append((sol["time"], sol["cost"], sol.get("p2_cost")))
    return out


def _post_steps(points, horizon):
    """(xs, ys) of a step function holding each value until the next point (values may
    rise: the P2 bound of the current best solution need not fall)."""
    xs, ys = [], []
    for k, (t, v) in enumerate(points):
        xs += [t, points[k + 1][0] if k + 1 < len(points) else horizon]
        ys += [v, v]
    return xs, ys


SEED_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")


def _time_axis(ax, times, horizon):
    """Linear time from 0 to the limit; logarithmic when the solutions span more than a
    factor 30 (a first solution at 0.5 s and improvements until 60 s)."""
    first = min(times) if times else horizon
    if first > 0 and horizon / first > 30:
        ax.set_xscale("log")
        ax.set_xlim(first / 1.5, horizon * 1.05)
    else:
        ax.set_xlim(0, horizon * 1.02)


def cost_over_time(records, folder):
    """Fig. 4: one panel per problem; per run the best P3 cost so far (solid) and the P2
    bound of that best solution (dotted), colour by planner, marker by seed (filled where
    the best improved, hollow for the other solutions found). With LGP
    results the panels are the LGP problems (those without a solution say so); classical
    runs alone give a panel per problem with one step per run."""
    lgp = any(r.get("kind") == "lgp" or r.get("lgp") for r in records)
    problems = {}
    for r in records:
        if lgp and not (r.get("kind") == "lgp" or r.get("lgp")):
            continue
        if not lgp and not r.get("solved"):
            continue
        problems.setdefault((r["domain"], r["problem"]), []).append(r)
    if not problems:
        return []
    # Classical runs have one solution each: a few panels show the idea, dozens would not.
    title = ("Best solution cost over time\n(solid: full path cost P3; dotted: P2 bound of "
             "that solution; hollow markers: other solutions found)")
    if not lgp:
        title = "Solution cost and time per run"
        if len(problems) > MAX_CLASSICAL_PANELS:
            problems = dict(sorted(problems.items())[:MAX_CLASSICAL_PANELS])
            title += ", first %d problems" % MAX_CLASSICAL_PANELS
    rows, cols = _grid(len(problems))
    fig, axes = plt.subplots(rows, cols, figsize=(5.0 * cols, 3.6 * rows), squeeze=False)
    planners = sorted({r["planner"] for r in records})
    colours = {p: plt.cm.tab10(i % 10) for i, p in enumerate(planners)}
    seeds = sorted({r["seed"] for r in records})
    markers = {sd: SEED_MARKERS[i % len(SEED_MARKERS)] for i, sd in enumerate(seeds)}
    for ax in axes.flat[len(problems):]:
        ax.axis("off")
    for ax, ((domain, problem), runs) in zip(axes.flat, sorted(problems.items())):
        horizon = max(r["time_limit"] for r in runs)
        times, unsolved = [], []
        for r in sorted(runs, key=lambda r: (r["planner"], r["seed"])):
            sols = (r.get("lgp") or {}).get("solutions")
            if not r.get("solved"):
                unsolved.append(r)
                continue
            if sols:
                p3 = [(s["time"], s["cost"]) for s in sols]
            else:
                p3 = [(r["solve_time"] or r["wall_time"], r["cost"])]
            times += [t for t, _ in p3]
            colour, marker = colours[r["planner"]], markers[r["seed"]]
            xs, ys = _steps(p3, horizon)
            n = len(sols) if sols else 1
            best = _improvements(sols) if sols else [(p3[0][0], p3[0][1], None)]
            # A filled marker where the best cost improved (every second point of the steps),
            # a hollow one for every other solution found (worse than the best so far).
            ax.plot(xs, ys, "-", color=colour, lw=1.4, marker=marker, ms=5,
                    markevery=list(range(0, max(1, len(xs) - 1), 2)),
                    label="%s s%d: %d solution%s, best %.4g" % (
                        r["planner"], r["seed"], n, "" if n == 1 else "s", min(c for _, c in p3)))
            others = [(t, c) for t, c in p3 if (t, c) not in {(b[0], b[1]) for b in best}]
            if others:
                ax.plot([t for t, _ in others], [c for _, c in others], linestyle="none",
                        marker=marker, ms=4, mfc="none", color=colour, alpha=0.6)
            p2 = [(t, b) for t, _, b in best if b is not None]
            if p2:
                xs, ys = _post_steps(p2, horizon)
                ax.plot(xs, ys, ":", color=colour, lw=1.2)
        _time_axis(ax, times, horizon)
        if unsolved:
            statuses = sorted({r["status"] for r in unsolved})
            ax.text(0.5, 0.06 if times else 0.5,
                    "%d of %d runs without a solution (%s)" % (
                        len(unsolved), len(runs), ", ".join(statuses)),
                    transform=ax.transAxes, ha="center", va="center", fontsize=8,
                    color="0.35")
        ax.set_title("%s/%s" % (domain, problem), fontsize=10)
        ax.set_xlabel("time since the start of the run [s]")
        ax.set_ylabel("best cost so far")
        ax.grid(alpha=0.3)
        if times:
            ax.legend(fontsize=7, loc="upper right")
            lo, hi = ax.get_ylim()
            ax.set_ylim(lo, hi + 0.35 * (hi - lo))  # room for the legend above the lines
        else:
            ax.set_yticks([])
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return _save(fig, folder, "cost-over-time")


def bound_times(records, folder):
    """Fig. 5: mean seconds per bound evaluation by skeleton length, one panel per level,
    feasible and infeasible side by side, with the number of evaluations and how many of
    them stopped at a time or iteration limit; one figure per LGP planner, pooled over its
    problems and seeds. The time axis is logarithmic when the means span a factor 30."""
    paths = []
    for planner in sorted({r["planner"] for r in records if r.get("lgp")}):
        sums = {}
        problems = set()
        for r in records:
            if r["planner"] != planner or not r.get("lgp"):
                continue
            for b in r["lgp"].get("bound_times") or []:
                s = sums.setdefault((b["level"], b["depth"], b["feasible"]), [0, 0.0, 0])
                s[0] += b["count"]
                s[1] += b["seconds"]
                s[2] += b.get("limited") or 0
                problems.add(r["problem"])
        if not sums:
            continue
        levels = sorted({k[0] for k in sums})
        means = [v[1] / v[0] for v in sums.values() if v[0] and v[1] > 0]
        log = bool(means) and max(means) / min(means) > 30
        fig, axes = plt.subplots(1, len(levels), figsize=(4.4 * len(levels), 3.6),
                                 squeeze=False)
        for ax, level in zip(axes.flat, levels):
            depths = sorted({k[1] for k in sums if k[0] == level})
            top = 0.0
            for offset, feasible, colour in ((-0.2, True, "tab:green"),
                                             (0.2, False, "tab:red")):
                xs, ys, labels = [], [], []
                for d in depths:
                    s = sums.get((level, d, feasible))
                    if s and s[0]:
                        xs.append(d + offset)
                        ys.append(s[1] / s[0])
                        labels.append("%d" % s[0] + ("\n%d lim" % s[2] if s[2] else ""))
                if not xs:
                    continue
                ax.bar(xs, ys, width=0.4, color=colour)
                top = max(top, max(ys))
                for x, y, text in zip(xs, ys, labels):
                    ax.text(x, y, text, ha="center", va="bottom", fontsize=7, linespacing=0.9)
            ax.set_xlim(min(depths) - 0.7, max(depths) + 0.7)
            if log:
                ax.set_yscale("log")
                ax.set_ylim(min(means) / 2, max(means) * 3)
            else:
                ax.set_ylim(0, top * 1.3 if top > 0 else 1)
            ax.set_title("bound %s" % level, fontsize=10)
            ax.set_xlabel("skeleton length (actions)")
            ax.set_ylabel("mean solve time per evaluation [s]")
            ax.set_xticks(depths)
            ax.grid(axis="y", alpha=0.3, which="both" if log else "major")
        handles = [matplotlib.patches.Patch(color="tab:green", label="feasible"),
                   matplotlib.patches.Patch(color="tab:red", label="infeasible")]
        fig.legend(handles=handles, loc="upper right", fontsize=8, ncol=2, frameon=False)
        fig.suptitle("Mean bound solve times, %s on %s (numbers: evaluations; lim: stopped at "
                     "a time or iteration limit)" % (planner, ", ".join(sorted(problems))),
                     fontsize=9, x=0.02, ha="left")
        fig.tight_layout(rect=(0, 0, 1, 0.93))
        paths += _save(fig, folder, "bound-times-%s" % planner)
    return paths


def scores(records, folder):
    """Coverage, quality and agile score per planner, stacked by domain (each score the sum
    over a domain's problems of the mean over seeds, as in docs/bench.md)."""
    agg = aggregate(records)
    planners = sorted(agg)
    domains = sorted({d for p in agg.values() for d in p})
    fig, axes = plt.subplots(1, 3, figsize=(4.4 * 3, 3.8 + 0.1 * len(planners)))
    for ax, key in zip(axes, ("coverage", "quality", "agile")):
        bottom = [0.0] * len(planners)
        for i, d in enumerate(domains):
            vals = [agg[p].get(d, {}).get(key, 0.0) for p in planners]
            ax.bar(range(len(planners)), vals, bottom=bottom, color=plt.cm.tab20(i % 20),
                   label=d)
            bottom = [b + v for b, v in zip(bottom, vals)]
        for x, total in enumerate(bottom):
            ax.text(x, total, "%.2f" % total, ha="center", va="bottom", fontsize=8)
        ax.set_ylim(0, max(bottom + [1.0]) * 1.15)
        ax.set_xticks(range(len(planners)))
        ax.set_xticklabels(planners, rotation=25, ha="right", fontsize=8)
        ax.set_title(key, fontsize=10)
        ax.set_ylabel("sum over problems (mean over seeds)", fontsize=8)
        ax.grid(axis="y", alpha=0.3)
    axes[-1].legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5),
                    title="domain", title_fontsize=8)
    fig.suptitle("Scores per planner, stacked by domain", fontsize=10)
    fig.tight_layout()
    return _save(fig, folder, "scores")


def all_plots(records, folder):
    os.makedirs(folder, exist_ok=True)
    return cost_over_time(records, folder) + bound_times(records, folder) + \
        scores(records, folder)
