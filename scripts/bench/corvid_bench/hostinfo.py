"""What a record says about the machine and the corvid it ran."""

import datetime
import os
import platform
import socket
import subprocess


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def corvid_version(corvid):
    """The first line of `corvid --version`, or a note saying why there is none."""
    try:
        out = subprocess.run([corvid, "--version"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        return "unavailable (%s)" % e.__class__.__name__
    line = (out.stdout or out.stderr).strip().splitlines()
    return line[0] if line else "unknown"


def host_info(corvid):
    return {
        "host": socket.gethostname(),
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "os": platform.platform(),
        "corvid_version": corvid_version(corvid),
    }


def now_iso():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
