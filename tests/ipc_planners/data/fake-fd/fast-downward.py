#!/usr/bin/env python3
"""A stand-in for Fast Downward's driver, for testing corvid's fd-* presets: checks the
command line the adapter builds, plans with corvid (CORVID_FAKE_FD_CORVID), writes the plan
where Fast Downward would (PLAN-FILE.1 for the anytime lama aliases, PLAN-FILE otherwise)
and exits with CORVID_FAKE_FD_EXIT when that is set (without a plan)."""
import os
import subprocess
import sys

args = sys.argv[1:]
opts = {}
files = []
i = 0
while i < len(args):
    a = args[i]
    if a in ("--alias", "--plan-file", "--overall-time-limit", "--overall-memory-limit",
             "--search", "--evaluator"):
        if i + 1 >= len(args):
            sys.stderr.write("fake fd: %s needs a value\n" % a)
            sys.exit(36)
        opts[a] = args[i + 1]
        i += 2
    else:
        files.append(a)
        i += 1
if len(files) != 2 or "--plan-file" not in opts or "--overall-time-limit" not in opts:
    sys.stderr.write("fake fd: unexpected command line %r\n" % args)
    sys.exit(36)
if "--alias" not in opts and "--search" not in opts:
    sys.stderr.write("fake fd: neither --alias nor --search\n")
    sys.exit(36)
if not opts["--overall-time-limit"].endswith("s"):
    sys.exit(36)
code = os.environ.get("CORVID_FAKE_FD_EXIT")
if code:
    sys.stderr.write("fake fd: exiting with %s\n" % code)
    sys.exit(int(code))
plan = opts["--plan-file"]
if opts.get("--alias", "").startswith("lama"):
    plan += ".1"
r = subprocess.run([os.environ["CORVID_FAKE_FD_CORVID"], "plan", files[0], files[1],
                    "--plan-file", plan, "--planner", "astar(lmcut)"],
                   stdout=subprocess.DEVNULL)
sys.exit(0 if r.returncode == 0 else 12)
