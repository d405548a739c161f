"""Runs a suite: a pool of at most `jobs` planner processes, each in its own process group
and folder, killed as a group at the time or memory limit; one record per finished run."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

from . import exit_codes
from . import records
from .hostinfo import host_info, now_iso
from .progress import Progress

POLL_SECONDS = 0.05
# Summing a group's memory reads /proc/*/stat of every process: at 50 ms that alone cost a
# tenth of a core on a busy host, so memory is measured every quarter second.
MEMORY_POLL_SECONDS = 0.25
TERM_TO_KILL_SECONDS = 1.0
VERIFY_SECONDS = 120


def work_dir(out_dir, run_id):
    """The folder a run works in (its cwd, TMPDIR, logs and outputs)."""
    return os.path.join(out_dir, "work", run_id)


def run_dir(out_dir, run):
    return work_dir(out_dir, run.id)


def build_command(suite, run, workdir):
    """The argv of a run: the planner's own command template, or corvid's `plan`/`solve`."""
    p, planner = run.problem, run.planner
    values = {
        "corvid": suite.corvid, "domain": p.domain_file or "", "problem": p.problem_file or "",
        "problem_dir": p.problem_dir or "", "plan_file": os.path.join(workdir, "plan.txt"),
        "out_dir": os.path.join(workdir, "out"), "run_dir": workdir,
        "time_limit": _num(suite.time_limit), "memory_limit": str(suite.memory_limit),
        "seed": str(run.seed),
    }
    if planner.command:
        argv = [c.format(**values) for c in planner.command]
    elif p.kind == "classical":
        argv = [suite.corvid, "plan", p.domain_file, p.problem_file, "--plan-file",
                values["plan_file"], "--time-limit", values["time_limit"], "--memory-limit",
                values["memory_limit"]]
    else:
        argv = [suite.corvid, "solve", p.problem_dir, "--out", values["out_dir"],
                "--time-limit", values["time_limit"]]
    if planner.seed_flag and not planner.command:
        argv += [planner.seed_flag, str(run.seed)]
    return argv + [o.format(**values) for o in planner.options]


def _num(x):
    return str(int(x)) if float(x).is_integer() else repr(float(x))


def command_key(suite, run):
    """What must be equal for an existing record to count for this run on resume."""
    argv = build_command(suite, run, "@RUN@")
    # Which corvid binary ran is in the record (corvid_version), not in the key: the report
    # step and resumes must not depend on how the executable was found.
    argv = ["{corvid}" if a == suite.corvid else a for a in argv]
    return json.dumps([argv, suite.time_limit, suite.memory_limit, run.planner.env])


def group_rss_bytes(pgid):
    """Resident memory of every process in the group, in bytes (0 once the group is gone)."""
    total = 0
    page = os.sysconf("SC_PAGE_SIZE")
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
            fields = stat[stat.rindex(")") + 2:].split()
            if int(fields[2]) != pgid:
                continue
            with open("/proc/%s/statm" % entry) as f:
                total += int(f.read().split()[1]) * page
        except (OSError, ValueError, IndexError):
            continue
    return total


def _kill_group(pgid, sig):
    try:
        os.killpg(pgid, sig)
    except (ProcessLookupError, PermissionError):
        pass


GROUP_FILE = ".group"


def _start_ticks(pid):
    """The start time of a process (clock ticks since boot), which tells a reused pid apart."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            stat = f.read()
        return stat[stat.rindex(")") + 2:].split()[19]
    except (OSError, ValueError, IndexError):
        return "?"


def kill_leftover_group(workdir):
    """Kills the process group a harness that was itself killed (SIGKILL, a crash) left
    running for this run, recognised by the leader's pid and start time in its folder."""
    try:
        with open(os.path.join(workdir, GROUP_FILE)) as f:
            pid, ticks = f.read().split()
        pid = int(pid)
    except (OSError, ValueError):
        return False
    if _start_ticks(pid) != ticks:
        return False
    _kill_group(pid, signal.SIGKILL)
    return True


class ActiveRun:
    def __init__(self, suite, run, out_dir):
        self.run = run
        self.workdir = run_dir(out_dir, run)
        kill_leftover_group(self.workdir)
        shutil.rmtree(self.workdir, ignore_errors=True)
        os.makedirs(self.workdir)
        self.argv = build_command(suite, run, self.workdir)
        env = dict(os.environ)
        env.update(run.planner.env)
        env["CORVID_BENCH_RUN"] = run.id
        env["TMPDIR"] = self.workdir
        self.stdout = open(os.path.join(self.workdir, "stdout.txt"), "w")
        self.stderr = open(os.path.join(self.workdir, "stderr.txt"), "w")
        self.started_iso = now_iso()
        self.start = time.monotonic()
        self.killed_for = None
        self.kill_sent = None
        self.max_rss = 0
        self.rss_checked = -MEMORY_POLL_SECONDS
        try:
            self.proc = subprocess.Popen(self.argv, cwd=self.workdir, env=env,
                                         stdin=subprocess.DEVNULL, stdout=self.stdout,
                                         stderr=self.stderr, start_new_session=True)
            self.spawn_error = None
            with open(os.path.join(self.workdir, GROUP_FILE), "w") as f:
                f.write("%d %s\n" % (self.proc.pid, _start_ticks(self.proc.pid)))
        except OSError as e:
            self.proc = None
            self.spawn_error = str(e)
            self.stderr.write("corvid-bench: cannot start %s: %s\n" % (self.argv[0], e))
            self.end = self.start

    def check(self, suite):
        """Enforces the limits; returns (returncode, rusage) once the process has ended."""
        if self.proc is None:
            return 127, None
        pid, status, rusage = os.wait4(self.proc.pid, os.WNOHANG)
        now = time.monotonic()
        if pid != 0:
            self.end = now
            self.proc.returncode = os.waitstatus_to_exitcode(status)
            _kill_group(self.proc.pid, signal.SIGKILL)  # orphans the planner left behind
            return self.proc.returncode, rusage
        rss = 0
        if now - self.rss_checked >= MEMORY_POLL_SECONDS:
            self.rss_checked = now
            rss = group_rss_bytes(self.proc.pid)
            self.max_rss = max(self.max_rss, rss)
        if self.killed_for is None:
            if now - self.start > suite.time_limit + suite.grace:
                self.killed_for = exit_codes.EXIT_CODE_NAMES[exit_codes.TIMEOUT]
            elif rss > suite.memory_limit * 1024 * 1024:
                self.killed_for = exit_codes.EXIT_CODE_NAMES[exit_codes.OUT_OF_MEMORY]
            if self.killed_for:
                self.kill_sent = now
                _kill_group(self.proc.pid, signal.SIGTERM)
        elif now - self.kill_sent > TERM_TO_KILL_SECONDS:
            _kill_group(self.proc.pid, signal.SIGKILL)
        return None, None

    def abort(self):
        if self.proc is not None:
            _kill_group(self.proc.pid, signal.SIGKILL)
            try:
                os.waitpid(self.proc.pid, 0)
            except ChildProcessError:
                pass
            self.proc.returncode = -9
        self.stdout.close()
        self.stderr.close()

    def record(self, suite, host, returncode, rusage):
        self.stdout.close()
        self.stderr.close()
        run, p = self.run, self.run.problem
        status = exit_codes.status_of(returncode, self.killed_for)
        if self.spawn_error:
            status = exit_codes.CRASHED
        with open(os.path.join(self.workdir, "stdout.txt"), errors="replace") as f:
            text = f.read()
        stats = records.parse_statistics(text)
        rec = {
            "format": records.RECORD_FORMAT,
            "run_id": run.id, "index": run.index, "suite": suite.name,
            "command_key": command_key(suite, run),
            "kind": p.kind, "domain": p.domain, "problem": p.name,
            "domain_file": p.domain_file, "problem_file": p.problem_file,
            "problem_dir": p.problem_dir,
            "planner": run.planner.name, "planner_options": run.planner.options,
            "command": self.argv, "seed": run.seed,
            "time_limit": suite.time_limit, "memory_limit": suite.memory_limit,
            "started": self.started_iso,
            "exit_code": returncode, "killed_for": self.killed_for, "status": status,
            "wall_time": round(self.end - self.start, 6) if self.proc else 0.0,
            "cpu_time": round(rusage.ru_utime + rusage.ru_stime, 6) if rusage else None,
            "max_rss_mib": round(max(self.max_rss / 2**20,
                                     (rusage.ru_maxrss / 1024) if rusage else 0), 3),
            "statistics": stats, "reported": records.parse_reported(text, stats),
            "expansions": records.pick(stats, "expanded", "expansions", "expanded_states",
                                       "nodes_expanded"),
            "generated": records.pick(stats, "generated", "generated_states"),
            "cost": None, "plan_length": None, "solved": False, "lgp": None,
            "spawn_error": self.spawn_error,
        }
        rec.update(host)
        if p.kind == "classical":
            plan = records.find_plan_file(os.path.join(self.workdir, "plan.txt"))
            if plan and status == "success":
                rec["plan_length"], rec["cost"] = records.parse_plan(plan)
                rec["plan_file"] = plan
                rec["solved"] = True
            rec["solve_time"] = rec["wall_time"] if rec["solved"] else None
        else:
            summary = os.path.join(self.workdir, "out", "summary.json")
            if os.path.isfile(summary):
                try:
                    rec["lgp"] = records.parse_lgp_summary(summary)
                except (ValueError, KeyError, TypeError) as e:
                    rec["lgp_error"] = "summary.json: %s" % e
            lgp = rec["lgp"] or {}
            if lgp.get("num_solutions"):
                rec["solved"] = True
                rec["cost"] = lgp["best_cost"]
                best = min(lgp["solutions"], key=lambda s: s["cost"])
                rec["plan_length"] = records.skeleton_depth(best.get("skeleton") or [])
                rec["solve_time"] = lgp["first_solution_time"]
            else:
                rec["solve_time"] = None
            if run.planner.verify and lgp.get("num_solutions"):
                rec["verify"] = verify_solutions(suite, os.path.join(self.workdir, "out"))
        return rec


def verify_solutions(suite, out_dir):
    """`corvid verify` on every solution-K/trajectory.json of an LGP run: how many passed,
    and the exit status of each (1 = a physics check failed)."""
    results = {}
    for name in sorted(os.listdir(out_dir)):
        traj = os.path.join(out_dir, name, "trajectory.json")
        if not (name.startswith("solution-") and os.path.isfile(traj)):
            continue
        try:
            out = subprocess.run([suite.corvid, "verify", traj], capture_output=True, text=True,
                                 timeout=VERIFY_SECONDS)
            results[name] = exit_codes.status_of(out.returncode)
        except subprocess.TimeoutExpired:
            results[name] = exit_codes.EXIT_CODE_NAMES[exit_codes.TIMEOUT]
        except OSError:
            results[name] = exit_codes.CRASHED
    return {"checked": len(results), "passed": sum(v == "success" for v in results.values()),
            "results": results}


def pending_runs(suite, out_dir, runs):
    """The runs without a valid record for their current command (the resume rule)."""
    todo = []
    for run in runs:
        rec = records.load_record(records.record_path(out_dir, run.id))
        if rec is None or rec.get("command_key") != command_key(suite, run):
            todo.append(run)
    return todo


class Interrupted(KeyboardInterrupt):
    """The suite was stopped by `signum` (SIGINT or SIGTERM); finished records are kept."""

    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


def run_suite(suite, out_dir, runs, jobs, progress_stream=sys.stderr, quiet=False):
    """Runs `runs` that have no record yet, `jobs` at a time. Returns the number of runs
    executed now. On SIGINT/SIGTERM kills every running group, keeps the records written so
    far and raises Interrupted."""
    todo = pending_runs(suite, out_dir, runs)
    host = host_info(suite.corvid)
    progress = Progress(len(runs), len(runs) - len(todo), jobs, suite.time_limit,
                        progress_stream, quiet, pending=[r.planner.name for r in todo])
    pending_ids = {r.id for r in todo}
    for run in runs:
        rec = None if run.id in pending_ids else records.load_record(
            records.record_path(out_dir, run.id))
        if rec and rec.get("wall_time") is not None:
            progress.known(run.planner.name, rec["wall_time"])
    active = []
    interrupted = []

    def on_signal(signum, _frame):
        interrupted.append(signum)

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        queue = list(todo)
        while (queue or active) and not interrupted:
            while queue and len(active) < jobs:
                active.append(ActiveRun(suite, queue.pop(0), out_dir))
                progress.started(active[-1].run.id, active[-1].run.planner.name)
            still = []
            for a in active:
                rc, rusage = a.check(suite)
                if rc is None:
                    still.append(a)
                    continue
                rec = a.record(suite, host, rc, rusage)
                records.save_record(out_dir, rec)
                progress.finished(rec)
            active = still
            progress.show(len(active))
            if active:
                time.sleep(POLL_SECONDS)
        if interrupted:
            for a in active:
                a.abort()
            progress.close()
            raise Interrupted(interrupted[0])
        progress.close()
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    return len(todo)
