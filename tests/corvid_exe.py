"""Where the corvid executable is, for the Python tests: $CORVID (ctest sets it), else the
newest build*/bin/corvid of the source tree, else corvid on PATH."""
import glob
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def corvid():
    exe = os.environ.get("CORVID")
    if exe:
        return exe
    built = sorted(glob.glob(os.path.join(ROOT, "build*", "bin", "corvid")), key=os.path.getmtime)
    return built[-1] if built else "corvid"
