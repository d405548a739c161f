"""The progress bar on stderr: runs done, running, failed and an estimate of time left."""

import time

from .exit_codes import FAILED_STATUSES


def _clock(seconds):
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return "%d:%02d:%02d" % (h, m, s) if h else "%d:%02d" % (m, s)


class Progress:
    """`pending` names the planner of every run still to do, so that the time left is
    estimated per planner configuration: a suite of one-second classical runs followed by
    minute-long LGP runs must not promise to end in a second."""

    def __init__(self, total, done, jobs, time_limit, stream, quiet=False, width=30,
                 pending=None):
        self.total, self.done, self.jobs = total, done, jobs
        self.time_limit = time_limit
        self.stream, self.quiet, self.width = stream, quiet, width
        self.failed = 0
        self.durations = []
        self.by_planner = {}
        self.waiting = {}
        for planner in pending or []:
            self.waiting[planner] = self.waiting.get(planner, 0) + 1
        self.running = {}
        self.start = time.monotonic()
        self.tty = hasattr(stream, "isatty") and stream.isatty()
        self.last_line = ""
        self.last_print = 0.0

    def known(self, planner, wall_time):
        """A run finished before (a resumed suite): its time informs the estimate."""
        self.durations.append(wall_time)
        self.by_planner.setdefault(planner, []).append(wall_time)

    def started(self, run_id, planner):
        if self.waiting.get(planner):
            self.waiting[planner] -= 1
        self.running[run_id] = (planner, time.monotonic())

    def finished(self, record):
        self.done += 1
        self.durations.append(record["wall_time"])
        self.by_planner.setdefault(record.get("planner"), []).append(record["wall_time"])
        self.running.pop(record["run_id"], None)
        if record["status"] in FAILED_STATUSES:
            self.failed += 1
            if not self.quiet:
                self._emit("run %s: %s (exit %s)" % (record["run_id"], record["status"],
                                                     record["exit_code"]), final=True)

    def _expected(self, planner):
        """Expected seconds of a run of `planner`: the mean of its finished runs; without
        any, the time limit (an LGP search usually uses all of it)."""
        times = self.by_planner.get(planner)
        if times:
            return min(sum(times) / len(times), self.time_limit)
        return self.time_limit

    def eta_seconds(self, running):
        remaining = self.total - self.done
        if remaining <= 0:
            return 0.0
        if not self.durations:
            return None
        if not self.waiting and not self.running:
            mean = min(sum(self.durations) / len(self.durations), self.time_limit)
            return remaining * mean / max(1, min(self.jobs, remaining))
        now = time.monotonic()
        work, longest = 0.0, 0.0
        for planner, count in self.waiting.items():
            work += count * self._expected(planner)
        for planner, since in self.running.values():
            left = max(0.0, self._expected(planner) - (now - since))
            work += left
            longest = max(longest, left)
        return max(longest, work / max(1, min(self.jobs, remaining)))

    def line(self, running):
        frac = self.done / self.total if self.total else 1.0
        filled = int(round(frac * self.width))
        eta = self.eta_seconds(running)
        return "[%s%s] %d/%d done, %d running, %d failed, %s left" % (
            "#" * filled, "." * (self.width - filled), self.done, self.total, running,
            self.failed,
            # Before any run has finished, the limits bound what is left.
            "<=" + _clock((self.total - self.done) * self.time_limit / max(1, self.jobs))
            if eta is None else "~" + _clock(eta))

    def show(self, running):
        if self.quiet or (self.done == self.total and not running):
            return
        text = self.line(running)
        now = time.monotonic()
        if text == self.last_line and (self.tty or now - self.last_print < 10):
            return
        if not self.tty and now - self.last_print < 2 and self.done < self.total:
            return
        self.last_line, self.last_print = text, now
        self._emit(text)

    def _emit(self, text, final=False):
        if self.tty:
            self.stream.write("\r\033[K" + text + ("\n" if final else ""))
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def close(self):
        if not self.quiet:
            self._emit(self.line(0) + " (%s elapsed)" % _clock(time.monotonic() - self.start),
                       final=True)
