"""The suite file: problems, planner configurations, seeds and limits, and the list of runs
they span. See docs/bench.md for the format."""

import fnmatch
import os
import re
import shutil

import yaml


class SuiteError(Exception):
    """A malformed suite file; the message names the file and the offending entry."""


class Problem:
    """One task: a classical domain+problem pair, or an LGP problem folder."""

    def __init__(self, kind, domain, name, domain_file=None, problem_file=None,
                 problem_dir=None):
        self.kind = kind            # "classical" | "lgp"
        self.domain = domain        # group name used for per-domain coverage
        self.name = name
        self.domain_file = domain_file
        self.problem_file = problem_file
        self.problem_dir = problem_dir

    def key(self):
        return "%s/%s" % (self.domain, self.name)


class Planner:
    """A named planner configuration: which kind of problem it runs on and its options."""

    def __init__(self, name, kind, options, command=None, seed_flag=None, env=None,
                 verify=False):
        self.name = name
        self.verify = verify
        self.kind = kind
        self.options = options
        self.command = command
        self.seed_flag = seed_flag
        self.env = env or {}


class Run:
    """One (problem, planner, seed) triple; `index` is its position in the suite's order,
    which Slurm array tasks use."""

    def __init__(self, index, problem, planner, seed):
        self.index = index
        self.problem = problem
        self.planner = planner
        self.seed = seed
        self.id = _safe("%s.%s.%s.s%d" % (planner.name, problem.domain, problem.name, seed))


def _safe(text):
    return re.sub(r"[^A-Za-z0-9_.+-]", "_", text)


def _is_domain_file(name):
    low = name.lower()
    return low.startswith("domain") or low.endswith("-domain.pddl") or low.endswith("_domain.pddl")


def _domain_for(folder, problem_file):
    stem = os.path.splitext(problem_file)[0]
    for candidate in ("domain_%s.pddl" % stem, "%s-domain.pddl" % stem, "domain-%s.pddl" % stem,
                      "domain.pddl"):
        path = os.path.join(folder, candidate)
        if os.path.isfile(path):
            return path
    return None


def _select(names, patterns, limit):
    if patterns:
        names = [n for n in names
                 if any(fnmatch.fnmatch(n, p) or fnmatch.fnmatch(os.path.splitext(n)[0], p)
                        for p in patterns)]
    return names[:limit] if limit else names


def _classical_folder(folder, entry, where):
    files = sorted(f for f in os.listdir(folder)
                   if f.endswith(".pddl") and not _is_domain_file(f))
    if not files:
        subdirs = sorted(d for d in os.listdir(folder) if os.path.isdir(os.path.join(folder, d)))
        if not subdirs:
            raise SuiteError("%s: folder %s holds no PDDL problems" % (where, folder))
        wanted = entry.get("domains")
        problems = []
        for d in subdirs:
            if wanted and d not in wanted:
                continue
            problems += _classical_folder(os.path.join(folder, d), entry, where)
        return problems
    files = _select(files, entry.get("problems"), entry.get("limit"))
    group = entry.get("domain_name") or os.path.basename(os.path.normpath(folder))
    problems = []
    for f in files:
        domain_file = _domain_for(folder, f)
        if domain_file is None:
            raise SuiteError("%s: no domain file for %s in %s" % (where, f, folder))
        problems.append(Problem("classical", group, os.path.splitext(f)[0], domain_file,
                                os.path.join(folder, f)))
    return problems


def _problems(entry, base, where):
    if not isinstance(entry, dict):
        raise SuiteError("%s: expected a mapping with 'classical' or 'lgp'" % where)
    if "classical" in entry:
        spec = entry["classical"]
        if isinstance(spec, dict):
            domain = _path(base, spec.get("domain"), where + ".domain")
            problem = _path(base, spec.get("problem"), where + ".problem")
            name = spec.get("name") or os.path.splitext(os.path.basename(problem))[0]
            group = spec.get("domain_name") or os.path.basename(os.path.dirname(problem))
            return [Problem("classical", group, name, domain, problem)]
        folder = _path(base, spec, where + ".classical")
        if not os.path.isdir(folder):
            raise SuiteError("%s: %s is not a folder" % (where, folder))
        return _classical_folder(folder, entry, where)
    if "lgp" in entry:
        folder = _path(base, entry["lgp"], where + ".lgp")
        if not os.path.isdir(folder):
            raise SuiteError("%s: %s is not a folder" % (where, folder))
        if os.path.isfile(os.path.join(folder, "problem.pddl")):
            folders = [folder]
        else:
            names = sorted(d for d in os.listdir(folder)
                           if os.path.isfile(os.path.join(folder, d, "problem.pddl")))
            folders = [os.path.join(folder, d)
                       for d in _select(names, entry.get("problems"), entry.get("limit"))]
            if not folders:
                raise SuiteError("%s: %s holds no problem folder (with problem.pddl)"
                                 % (where, folder))
        problems = []
        for f in folders:
            group = entry.get("domain_name") or os.path.basename(os.path.dirname(f))
            problems.append(Problem("lgp", group, os.path.basename(f), problem_dir=f))
        return problems
    raise SuiteError("%s: expected key 'classical' or 'lgp'" % where)


def _path(base, value, where):
    if not isinstance(value, str) or not value:
        raise SuiteError("%s: expected a path" % where)
    value = os.path.expanduser(os.path.expandvars(value))
    return os.path.normpath(value if os.path.isabs(value) else os.path.join(base, value))


def _planner(entry, where):
    if not isinstance(entry, dict) or "name" not in entry:
        raise SuiteError("%s: a planner needs a 'name'" % where)
    name = str(entry["name"])
    if not re.fullmatch(r"[A-Za-z0-9_.+-]+", name):
        raise SuiteError("%s: planner name '%s' may hold only letters, digits and _.+-"
                         % (where, name))
    kind = entry.get("kind", "classical")
    if kind not in ("classical", "lgp"):
        raise SuiteError("%s: kind must be 'classical' or 'lgp', not '%s'" % (where, kind))
    options = entry.get("options", [])
    if isinstance(options, str):
        options = options.split()
    command = entry.get("command")
    if isinstance(command, str):
        command = command.split()
    env = {str(k): str(v) for k, v in (entry.get("env") or {}).items()}
    return Planner(name, kind, [str(o) for o in options],
                   [str(c) for c in command] if command else None,
                   entry.get("seed_flag", "--seed"), env, bool(entry.get("verify", False)))


class Suite:
    """A parsed suite file. Paths in the file are relative to the file's folder."""

    def __init__(self, path, data=None):
        self.path = os.path.abspath(path)
        if data is None:
            try:
                with open(self.path) as f:
                    data = yaml.safe_load(f)
            except OSError as e:
                raise SuiteError("%s: cannot read: %s" % (path, e.strerror))
            except yaml.YAMLError as e:
                raise SuiteError("%s: not valid YAML: %s" % (path, e))
        if not isinstance(data, dict):
            raise SuiteError("%s: expected a mapping at the top" % path)
        base = os.path.dirname(self.path)
        self.name = _safe(str(data.get("name", os.path.splitext(os.path.basename(path))[0])))
        self.time_limit = float(data.get("time_limit", 60))
        self.memory_limit = int(data.get("memory_limit", 4096))
        self.grace = float(data.get("grace", max(1.0, 0.1 * self.time_limit)))
        seeds = data.get("seeds", [0])
        if isinstance(seeds, int):
            seeds = list(range(seeds))
        self.seeds = [int(s) for s in seeds]
        self.jobs = data.get("jobs")
        self.out = _path(base, data["out"], "out") if "out" in data else \
            os.path.join(os.getcwd(), "results", self.name)
        corvid = data.get("corvid") or os.environ.get("CORVID")
        if corvid and ("/" in corvid):
            corvid = _path(base, corvid, "corvid")
        self.corvid = corvid or shutil.which("corvid") or _built_corvid()
        self.reference_costs = _path(base, data["reference_costs"], "reference_costs") \
            if data.get("reference_costs") else None
        self.problems = []
        for i, entry in enumerate(data.get("problems") or []):
            self.problems += _problems(entry, base, "%s: problems[%d]" % (path, i))
        self.planners = [_planner(p, "%s: planners[%d]" % (path, i))
                         for i, p in enumerate(data.get("planners") or [])]
        if not self.problems:
            raise SuiteError("%s: no problems" % path)
        if not self.planners:
            raise SuiteError("%s: no planners" % path)
        names = [p.name for p in self.planners]
        if len(set(names)) != len(names):
            raise SuiteError("%s: planner names must be unique" % path)
        self.runs = []
        for problem in self.problems:
            for planner in self.planners:
                if planner.kind != problem.kind:
                    continue
                for seed in self.seeds:
                    self.runs.append(Run(len(self.runs), problem, planner, seed))
        ids = [r.id for r in self.runs]
        if len(set(ids)) != len(ids):
            raise SuiteError("%s: two problems share a domain and name; set domain_name" % path)


def _built_corvid():
    """The corvid built next to this source tree (build*/bin/corvid), newest first."""
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    candidates = []
    for d in os.listdir(root):
        exe = os.path.join(root, d, "bin", "corvid")
        if d.startswith("build") and os.access(exe, os.X_OK):
            candidates.append((os.path.getmtime(exe), exe))
    return max(candidates)[1] if candidates else "corvid"
