"""Command line of corvid-bench (also `corvid bench`)."""

import argparse
import os
import signal
import subprocess
import sys

from . import outputs, records, report, runner, scores, slurm
from .records import write_atomic
from .suite import Suite, SuiteError

EXIT_USAGE = 2        # src/common/exit_codes.hpp kUsage
EXIT_INPUT_ERROR = 3  # src/common/exit_codes.hpp kInputError


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="corvid-bench",
        description="Run a suite of planning problems against planner configurations, in "
                    "parallel, with limits and resume; write records, CSV/JSON, OMPL "
                    "benchmark logs, score tables and plots. See docs/bench.md.")
    ap.add_argument("suite", help="the suite file (YAML)")
    ap.add_argument("--jobs", "-j", type=int, default=None,
                    help="runs at once (default: the suite's 'jobs', else one per core)")
    ap.add_argument("--out", help="results folder (default: the suite's 'out', else "
                                  "results/NAME)")
    ap.add_argument("--corvid", help="the corvid executable (default: the suite's 'corvid', "
                                     "$CORVID, corvid on PATH, or build*/bin/corvid)")
    ap.add_argument("--run-index", type=int, action="append",
                    help="run only the run with this index (see --list); repeatable; Slurm "
                         "array tasks use it")
    ap.add_argument("--list", action="store_true", help="print the runs with their index "
                                                        "and whether they are finished")
    ap.add_argument("--report-only", action="store_true",
                    help="run nothing; gather the existing records into the outputs")
    ap.add_argument("--no-report", action="store_true", help="run, but write no outputs")
    ap.add_argument("--no-plots", action="store_true", help="skip the matplotlib plots")
    ap.add_argument("--slurm", action="store_true",
                    help="write OUT/slurm/{job,report,submit}.sh for a Slurm job array "
                         "(one task per run) and exit")
    ap.add_argument("--slurm-max-parallel", type=int, help="at most this many array tasks "
                                                           "at once")
    ap.add_argument("--slurm-partition", help="#SBATCH --partition")
    ap.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    return ap.parse_args(argv)


def finished_records(suite, out_dir):
    """The valid records of the suite's current runs, in run order."""
    result = []
    for run in suite.runs:
        rec = records.load_record(records.record_path(out_dir, run.id))
        if rec is not None and rec.get("command_key") == runner.command_key(suite, run):
            result.append(rec)
    return result


def write_galleries(suite, out_dir, recs):
    """`corvid view` galleries of the solutions of every solved LGP run, for the report's
    links: [(run_id, path relative to out_dir, solutions, best cost)]."""
    galleries = []
    for r in recs:
        if r["kind"] != "lgp" or not r.get("solved"):
            continue
        run_out = os.path.join(runner.work_dir(out_dir, r["run_id"]), "out")
        page = os.path.join(run_out, "gallery.html")
        summary = os.path.join(run_out, "summary.json")
        if not os.path.exists(page) or (os.path.exists(summary) and
                                        os.path.getmtime(page) < os.path.getmtime(summary)):
            try:
                subprocess.run([suite.corvid, "view", run_out, "-o", page],
                               capture_output=True, timeout=120)
            except (OSError, subprocess.TimeoutExpired):
                pass
        if os.path.exists(page):
            galleries.append((r["run_id"], os.path.relpath(page, out_dir),
                              (r.get("lgp") or {}).get("num_solutions"), r.get("cost")))
    return galleries


def write_outputs(suite, out_dir, make_plots=True, stream=sys.stderr):
    recs = finished_records(suite, out_dir)
    if not recs:
        stream.write("corvid-bench: no finished runs in %s yet\n" % out_dir)
        return []
    scores.score_records(recs, scores.load_reference_costs(suite.reference_costs))
    first = recs[0]
    info = {"name": suite.name, "path": suite.path, "time_limit": suite.time_limit,
            "memory_limit": suite.memory_limit, "seeds": suite.seeds,
            "runs_total": len(suite.runs), "runs_finished": len(recs),
            "host": first.get("host"), "cpu": first.get("cpu"),
            "corvid_version": first.get("corvid_version"),
            "reference_costs": suite.reference_costs}
    written = [os.path.join(out_dir, "results.json"), os.path.join(out_dir, "results.csv")]
    outputs.write_json(written[0], recs, info)
    outputs.write_csv(written[1], recs)
    written += outputs.write_ompl_logs(os.path.join(out_dir, "ompl"), recs, info)
    plot_files = []
    if make_plots:
        from . import plots  # matplotlib is loaded only when plots are wanted
        plot_files = [p for p in plots.all_plots(recs, os.path.join(out_dir, "plots"))
                      if p.endswith(".png")]
    galleries = write_galleries(suite, out_dir, recs)
    md = report.markdown(recs, info, galleries)
    if len(recs) < len(suite.runs):
        md += "\n%d of %d runs finished; run the suite again to resume.\n" % (
            len(recs), len(suite.runs))
    write_atomic(os.path.join(out_dir, "report.md"), md)
    write_atomic(os.path.join(out_dir, "report.html"), report.html_report(
        recs, info, [os.path.relpath(p, out_dir) for p in plot_files], galleries))
    written += [os.path.join(out_dir, "report.md"), os.path.join(out_dir, "report.html")]
    return written + plot_files


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        suite = Suite(args.suite)
    except SuiteError as e:
        sys.stderr.write("corvid-bench: %s\n" % e)
        return EXIT_INPUT_ERROR
    if args.corvid:
        suite.corvid = os.path.abspath(args.corvid) if "/" in args.corvid else args.corvid
    out_dir = os.path.abspath(args.out or suite.out)
    runs = suite.runs
    if args.run_index:
        bad = [i for i in args.run_index if not 0 <= i < len(runs)]
        if bad:
            sys.stderr.write("corvid-bench: --run-index %d is outside 0..%d\n"
                             % (bad[0], len(runs) - 1))
            return EXIT_USAGE
        runs = [runs[i] for i in args.run_index]
    if args.list:
        pending = {r.id for r in runner.pending_runs(suite, out_dir, runs)}
        for r in runs:
            print("%d %s %s" % (r.index, r.id, "pending" if r.id in pending else "finished"))
        return 0
    if args.slurm:
        path = slurm.write_slurm(suite, out_dir, runs, args.slurm_max_parallel,
                                 args.slurm_partition)
        print("wrote %s (%d array tasks); submit with %s" % (
            path, len(runs), os.path.join(os.path.dirname(path), "submit.sh")))
        return 0
    if not args.report_only:
        jobs = args.jobs or suite.jobs or os.cpu_count() or 1
        if jobs < 1:
            sys.stderr.write("corvid-bench: --jobs must be at least 1\n")
            return EXIT_USAGE
        try:
            runner.run_suite(suite, out_dir, runs, int(jobs), quiet=args.quiet)
        except KeyboardInterrupt as e:
            signum = getattr(e, "signum", signal.SIGINT)
            done = len(runs) - len(runner.pending_runs(suite, out_dir, runs))
            sys.stderr.write("corvid-bench: interrupted; %d of %d runs finished, run the same "
                             "command again to resume\n" % (done, len(runs)))
            # Exit by the same signal, as shells and schedulers expect of an interrupted job.
            signal.signal(signum, signal.SIG_DFL)
            os.kill(os.getpid(), signum)
            return 128 + signum
    if not args.no_report:
        for path in write_outputs(suite, out_dir, not args.no_plots):
            if not args.quiet:
                sys.stderr.write("wrote %s\n" % path)
    return 0
