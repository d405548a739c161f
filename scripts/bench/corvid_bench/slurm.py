"""`--slurm`: a Slurm job array with one task per run of the suite. Each task runs the same
harness on one run (`--run-index $SLURM_ARRAY_TASK_ID`), which writes that run's record into
the shared results folder; `--report-only` afterwards gathers them as for a local suite."""

import math
import os
import shlex
import sys

from .records import write_atomic

HARNESS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "corvid-bench")


def _hms(seconds):
    seconds = int(math.ceil(seconds))
    return "%02d:%02d:%02d" % (seconds // 3600, seconds // 60 % 60, seconds % 60)


def write_slurm(suite, out_dir, runs, max_parallel=None, partition=None, python=None):
    """Writes OUT/slurm/{job.sh, report.sh, submit.sh, runs.txt}; returns the job.sh path."""
    folder = os.path.join(out_dir, "slurm")
    os.makedirs(os.path.join(folder, "logs"), exist_ok=True)
    python = python or sys.executable or "/usr/bin/python3"
    harness = [python, HARNESS, suite.path, "--out", out_dir]
    q = lambda argv: " ".join(shlex.quote(a) for a in argv)
    array = "0-%d" % (len(runs) - 1) + ("%%%d" % max_parallel if max_parallel else "")
    head = ["#!/bin/bash",
            "#SBATCH --job-name=corvid-%s" % suite.name,
            "#SBATCH --array=%s" % array,
            "#SBATCH --ntasks=1",
            "#SBATCH --cpus-per-task=1",
            "#SBATCH --time=%s" % _hms(suite.time_limit + suite.grace + 120),
            "#SBATCH --mem=%dM" % (suite.memory_limit + 512),
            "#SBATCH --output=%s" % os.path.join(folder, "logs", "%A_%a.out")]
    if partition:
        head.append("#SBATCH --partition=%s" % partition)
    job = head + [
        "# One array task per run of suite %s (%d runs); see runs.txt for index -> run." % (
            suite.name, len(runs)),
        "# The harness enforces the suite's own limits; Slurm's are a safety margin.",
        "set -euo pipefail",
        ': "${SLURM_ARRAY_TASK_ID:?set by Slurm (or by hand to run one task)}"',
        "exec %s --run-index \"$SLURM_ARRAY_TASK_ID\" --no-report" % q(harness),
        ""]
    report = ["#!/bin/bash",
              "#SBATCH --job-name=corvid-%s-report" % suite.name,
              "#SBATCH --ntasks=1",
              "#SBATCH --time=00:30:00",
              "#SBATCH --output=%s" % os.path.join(folder, "logs", "report_%j.out"),
              "set -euo pipefail",
              "exec %s --report-only" % q(harness), ""]
    submit = ["#!/bin/bash",
              "# Submits the array, then the report step once every task has ended.",
              "set -euo pipefail",
              "cd %s" % shlex.quote(folder),
              "job=$(sbatch --parsable job.sh)",
              "sbatch --dependency=afterany:${job%%;*} report.sh",
              'echo "submitted array job $job and its report step"', ""]
    paths = {}
    for name, lines in (("job.sh", job), ("report.sh", report), ("submit.sh", submit)):
        path = os.path.join(folder, name)
        write_atomic(path, "\n".join(lines))
        os.chmod(path, 0o755)
        paths[name] = path
    write_atomic(os.path.join(folder, "runs.txt"),
                 "".join("%d %s\n" % (r.index, r.id) for r in runs))
    return paths["job.sh"]
