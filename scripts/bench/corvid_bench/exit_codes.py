"""The exit codes of src/common/exit_codes.hpp, mirrored for the harness.

tests/bench checks that this table and the C++ header agree, so the two cannot drift.
"""

EXIT_CODE_NAMES = {
    0: "success",
    1: "plan-invalid",
    2: "usage",
    3: "input-error",
    4: "unsupported",
    10: "unsolvable",
    11: "no-plan",
    12: "timeout",
    13: "out-of-memory",
    20: "external-failure",
    30: "internal-error",
}

SUCCESS = 0
TIMEOUT = 12
OUT_OF_MEMORY = 13

# Statuses the harness itself assigns, beyond the exit-code names.
CRASHED = "crashed"          # killed by a signal the harness did not send
UNKNOWN_EXIT = "unknown-exit"  # an exit code outside the table
ALL_STATUSES = list(EXIT_CODE_NAMES.values()) + [CRASHED, UNKNOWN_EXIT]

# Statuses that count as "failed" in the progress bar: the run did not end as a planner
# outcome (solved, proved unsolvable, or hit a limit) but as an error.
FAILED_STATUSES = {"plan-invalid", "usage", "input-error", "unsupported", "external-failure",
                   "internal-error", CRASHED, UNKNOWN_EXIT}


def status_of(returncode, killed_for=None):
    """Status name of a finished run. `killed_for` is "timeout"/"out-of-memory" when the
    harness killed the process group at a limit; a negative returncode is a signal."""
    if killed_for:
        return killed_for
    if returncode is None or returncode < 0:
        return CRASHED
    return EXIT_CODE_NAMES.get(returncode, UNKNOWN_EXIT)
