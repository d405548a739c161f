"""One JSON record per run, written atomically; a run is finished only when its record
exists. Also the parsers that turn a run's outputs into record fields."""

import glob
import json
import os
import re
import tempfile

RECORD_FORMAT = "corvid-bench-record/1"


def write_atomic(path, text):
    """Writes `text` to `path` via a temporary file in the same folder and a rename, so a
    reader (or a resumed suite) never sees a half-written file."""
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=folder)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def record_path(out_dir, run_id):
    return os.path.join(out_dir, "runs", run_id + ".json")


def load_record(path):
    try:
        with open(path) as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    return record if record.get("format") == RECORD_FORMAT else None


def save_record(out_dir, record):
    write_atomic(record_path(out_dir, record["run_id"]), json.dumps(record, indent=1) + "\n")


_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_STAT_LINE = re.compile(r"^\s*([A-Za-z][A-Za-z0-9 _/()-]*?)\s*[:=]\s*(" + _NUMBER +
                        r")\s*([A-Za-z%/]*)\s*[.,;]?\s*$")
_FD_LINE = re.compile(r"^\s*(Expanded|Generated|Evaluated|Reopened)\s+(\d+)\s+state", re.I)


def parse_statistics(text):
    """Numeric statistics printed by a planner, as {normalised_name: number}. Accepts
    `name: value [unit]`, `name = value` and Fast Downward's `Expanded N state(s).`; a unit
    is appended to the name (`time_s`) unless it is empty."""
    stats = {}
    for line in text.splitlines():
        m = _FD_LINE.match(line)
        if m:
            stats[m.group(1).lower()] = int(m.group(2))
            continue
        m = _STAT_LINE.match(line)
        if not m:
            continue
        name = re.sub(r"[^a-z0-9]+", "_", m.group(1).lower()).strip("_")
        unit = re.sub(r"[^a-z0-9]+", "", m.group(3).lower())
        if unit:
            name = name + "_" + unit
        value = float(m.group(2))
        stats[name] = int(value) if value.is_integer() and "." not in m.group(2) else value
    return stats


_TEXT_LINE = re.compile(r"^([a-z][a-z _-]{0,40}):\s+(\S.*?)\s*$")


def parse_reported(text, stats):
    """The non-numeric `name: value` lines a planner printed (e.g. `planner: lazy-gbfs(...)`,
    its full configuration, or `status: solved`), as {normalised_name: text}; names already
    in `stats` are left out."""
    reported = {}
    for line in text.splitlines():
        m = _TEXT_LINE.match(line)
        if not m:
            continue
        name = re.sub(r"[^a-z0-9]+", "_", m.group(1)).strip("_")
        if name not in stats and name not in reported and not any(
                k.startswith(name + "_") for k in stats):
            reported[name] = m.group(2)[:500]
    return reported


def pick(stats, *names):
    """The first statistic present among `names` (exact normalised names)."""
    for n in names:
        if n in stats:
            return stats[n]
    return None


def find_plan_file(plan_file):
    """The plan file of a run: F itself (corvid plan writes its best plan there), else the
    plan an anytime planner wrote last, F.N with the largest N."""
    if os.path.isfile(plan_file):
        return plan_file
    numbered = []
    for p in glob.glob(glob.escape(plan_file) + ".*"):
        suffix = p[len(plan_file) + 1:]
        if suffix.isdigit():
            numbered.append((int(suffix), p))
    return max(numbered)[1] if numbered else None


def parse_plan(path):
    """(plan length, cost) of an IPC plan file; the cost is the `; cost = C` comment, or the
    length when the file has none."""
    length, cost = 0, None
    with open(path) as f:
        for line in f:
            s = line.strip()
            if s.startswith("("):
                length += 1
            elif s.startswith(";"):
                m = re.search(r"cost\s*=\s*(" + _NUMBER + ")", s)
                if m:
                    cost = float(m.group(1))
    return length, (cost if cost is not None else float(length))


def _level(value):
    text = str(value).upper()
    return text if text.startswith("P") else "P" + text


def skeleton_depth(skeleton):
    if isinstance(skeleton, str):
        return skeleton.count("(")
    return len(skeleton) if isinstance(skeleton, list) else 0


def _skeleton_key(skeleton):
    if isinstance(skeleton, str):
        return " ".join(skeleton.lower().split())
    return json.dumps(skeleton or [], sort_keys=True)


def _p2_of_solution(s):
    for key in ("boundCosts", "bound_costs", "boundCost", "bound_cost"):
        v = s.get(key)
        if isinstance(v, list) and len(v) >= 2 and v[1] is not None:
            return float(v[1])
        if isinstance(v, dict) and v.get("P2", v.get("2")) is not None:
            return float(v.get("P2", v.get("2")))
    return None


def _stopped_at_limit(status):
    """Whether a bound solve ended on a time or iteration limit (corvid's statuses
    `time-limit...`, `iteration-limit...`) rather than converging or proving infeasibility."""
    text = str(status or "").lower()
    return text.startswith("time-limit") or text.startswith("iteration-limit")


def parse_lgp_summary(path):
    """The parts of an LGP summary.json that the reports use: solutions over time (with the
    P2 cost of the same skeleton, for the dotted lines of the cost-over-time plot) and the
    bound evaluations aggregated by level, skeleton depth and feasibility."""
    with open(path) as f:
        summary = json.load(f)
    evaluations = summary.get("evaluations") or summary.get("bounds") or []
    p2_cost = {}
    groups = {}
    for e in evaluations:
        level = _level(e.get("level", "?"))
        skeleton = e.get("skeleton") or []
        depth = skeleton_depth(skeleton)
        feasible = bool(e.get("feasible"))
        seconds = float(e.get("seconds", e.get("time", 0.0)) or 0.0)
        g = groups.setdefault((level, depth, feasible), [0, 0.0, 0])
        g[0] += 1
        g[1] += seconds
        if _stopped_at_limit(e.get("status")):
            g[2] += 1
        if level == "P2" and feasible and e.get("cost") is not None:
            key = _skeleton_key(skeleton)
            p2_cost[key] = min(float(e["cost"]), p2_cost.get(key, float("inf")))
    solutions = []
    for s in summary.get("solutions") or []:
        p2 = _p2_of_solution(s)
        if p2 is None:
            p2 = p2_cost.get(_skeleton_key(s.get("skeleton")))
        solutions.append({"time": float(s.get("time", 0.0)), "cost": float(s.get("cost")),
                          "p2_cost": p2, "skeleton": s.get("skeleton")})
    bound_times = [{"level": k[0], "depth": k[1], "feasible": k[2], "count": v[0],
                    "seconds": v[1], "limited": v[2]} for k, v in sorted(groups.items())]
    levels = {}
    for b in bound_times:
        lv = levels.setdefault(b["level"], {"count": 0, "feasible": 0, "seconds": 0.0,
                                            "limited": 0})
        lv["count"] += b["count"]
        lv["seconds"] += b["seconds"]
        lv["limited"] += b["limited"]
        if b["feasible"]:
            lv["feasible"] += b["count"]
    for lv in levels.values():
        lv["mean_seconds"] = lv["seconds"] / lv["count"] if lv["count"] else None
    costs = [s["cost"] for s in solutions]
    stats = summary.get("stats") or {}
    search = {key: stats.get(name) for key, name in (
        ("nodes", "nodes"), ("expanded", "expanded"), ("generalised_pruned", "generalisedPruned"),
        ("elapsed", "elapsed")) if isinstance(stats.get(name), (int, float))}
    return {
        "search_status": summary.get("status"),
        "finished": summary.get("finished"),
        "search": search,
        "num_solutions": len(solutions),
        "first_solution_time": solutions[0]["time"] if solutions else None,
        "best_cost": min(costs) if costs else None,
        "solutions": solutions,
        "bounds": levels,
        "bound_times": bound_times,
    }
