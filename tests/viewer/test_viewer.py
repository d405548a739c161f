#!/usr/bin/python3
"""Tests of `corvid view` in headless Chromium: the page is self-contained, loads without
errors, highlights the current action, opens at #t=F, screenshots at two times differ where
the ball moved and nowhere much else, and the gallery lists every solution of a run. Two
trajectories: a hand-made one with every shape type (ball_throw, make_fixture.py) and a real
one written by `corvid solve` for RSS'18 puzzle 4 (p4_throw: the two-arm robot throws the
blue ball into the bucket; make_real_fixture.sh regenerates it).

Environment: CORVID (the corvid executable; default build*/bin/corvid), CHROMIUM (default
chromium on PATH). Standalone: CORVID=build/bin/corvid /usr/bin/python3 tests/viewer/test_viewer.py
"""

import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests"))
from corvid_exe import corvid  # noqa: E402

FIXTURE = os.path.join(HERE, "ball_throw.trajectory.json")
REAL = os.path.join(HERE, "p4_throw.trajectory.json")


CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--enable-unsafe-swiftshader",
                  "--use-angle=swiftshader", "--hide-scrollbars", "--window-size=720,480",
                  "--virtual-time-budget=1000"]


def keyframe_times(slices):
    """Uneven slice times, as a P2 bound's keyframes have: 0.25 s apart, with a 1.25 s gap
    between slices 11 and 12."""
    return [0.25 * k + (1.0 if k >= 12 else 0.0) for k in range(slices)]


def make_gallery(run):
    with open(FIXTURE) as f:
        traj = json.load(f)
    for k in (1, 2):
        os.makedirs(os.path.join(run, "solution-%d" % k))
        with open(os.path.join(run, "solution-%d" % k, "trajectory.json"), "w") as f:
            json.dump(traj, f)
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump({"solutions": [{"time": 1.0, "cost": 4.5, "skeleton": "(grasp a b)"},
                                 {"time": 2.0, "cost": 3.25, "skeleton": "(grasp a b)"}]}, f)


class Viewer(unittest.TestCase):
    """Three browser sessions (each a DOM dump and a screenshot) run in parallel up front;
    the tests then check their results."""

    @classmethod
    def setUpClass(cls):
        cls.chromium = os.environ.get("CHROMIUM") or shutil.which("chromium")
        if not cls.chromium:
            raise unittest.SkipTest("chromium is not installed (scripts/install-deps.sh)")
        cls.dir = tempfile.mkdtemp(prefix="corvid-view-test-")
        cls.page = os.path.join(cls.dir, "view.html")
        cls.view = subprocess.run([corvid(), "view", FIXTURE, "-o", cls.page],
                                  capture_output=True, text=True, timeout=60)
        cls.run_dir = os.path.join(cls.dir, "run")
        make_gallery(cls.run_dir)
        cls.gallery_view = subprocess.run([corvid(), "view", cls.run_dir], capture_output=True,
                                          text=True, timeout=60)
        cls.gallery = os.path.join(cls.run_dir, "gallery.html")
        cls.real_page = os.path.join(cls.dir, "p4.html")
        cls.real_view = subprocess.run([corvid(), "view", REAL, "-o", cls.real_page],
                                       capture_output=True, text=True, timeout=60)
        with open(FIXTURE) as f:
            keyed = json.load(f)
        keyed["times"] = keyframe_times(keyed["slices"])
        keyed["dt"] = 0.0
        cls.keyed_file = os.path.join(cls.dir, "P2.json")
        with open(cls.keyed_file, "w") as f:
            json.dump(keyed, f)
        cls.keyed_page = os.path.join(cls.dir, "keyframes.html")
        cls.keyed_view = subprocess.run([corvid(), "view", cls.keyed_file, "-o", cls.keyed_page],
                                        capture_output=True, text=True, timeout=60)
        sessions = {"early": (cls.page, "t=0.1"), "late": (cls.page, "t=0.9"),
                    "keyframes": (cls.keyed_page, "t=0.5"),
                    "gallery": (cls.gallery, "s=1&t=0.5"),
                    "p4-early": (cls.real_page, "t=0.2"), "p4-late": (cls.real_page, "t=0.8")}
        with concurrent.futures.ThreadPoolExecutor(3) as pool:
            futures = {k: pool.submit(cls.browse, page, fragment, k)
                       for k, (page, fragment) in sessions.items()}
            cls.sessions = {k: f.result() for k, f in futures.items()}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    @classmethod
    def browse(cls, page, fragment, name):
        """(returncode, DOM after load, screenshot pixels, stderr, console lines) of one
        headless session."""
        if not os.path.exists(page):
            return (None, "", None, "no page")
        profile = tempfile.mkdtemp(prefix="profile-", dir=cls.dir)
        shot = os.path.join(cls.dir, name + ".png")
        out = subprocess.run([cls.chromium] + CHROMIUM_FLAGS +
                             ["--user-data-dir=" + profile, "--dump-dom", "--screenshot=" + shot,
                              "--enable-logging=stderr", "--v=0",
                              "file://%s#%s" % (page, fragment)],
                             capture_output=True, text=True, timeout=120)
        pixels = matplotlib.image.imread(shot)[:, :, :3] if os.path.exists(shot) else None
        console = [line for line in out.stderr.splitlines() if ":CONSOLE" in line]
        return (out.returncode, out.stdout, pixels, out.stderr[-2000:], console)

    def session(self, name):
        rc, dom, pixels, err, _ = self.sessions[name]
        self.assertEqual(rc, 0, err)
        return dom, pixels

    def body(self, dom):
        m = re.search(r"<body([^>]*)>", dom)
        self.assertIsNotNone(m, dom[:500])
        return dict(re.findall(r'data-([a-z]+)="([^"]*)"', m.group(1)))

    def test_page_is_self_contained(self):
        self.assertEqual(self.view.returncode, 0, self.view.stderr)
        self.assertIn("wrote %s (1 trajectory)" % self.page, self.view.stdout)
        with open(self.page) as f:
            html = f.read()
        self.assertGreater(len(html), 200000)  # three.js is inside
        self.assertIsNone(re.search(r"<(script|link|img|iframe)\b[^>]*\b(src|href)\s*=", html))
        self.assertIn('"name":"ball"', html)
        self.assertEqual(html.count("</script>"), 2)  # the data and the bundle, nothing else

    def check_page(self, name, time, action, mode_line):
        """The page opened at `time` loaded, highlights `action` and lists `mode_line`."""
        dom, _ = self.session(name)
        attrs = self.body(dom)
        self.assertNotIn("error", attrs, attrs.get("error"))
        self.assertEqual(attrs.get("ready"), "1")
        self.assertEqual(attrs.get("time"), time)
        current = re.findall(r'<div class="step current"[^>]*>([^<]*)</div>', dom)
        self.assertEqual(current, [action])
        self.assertIn(mode_line, dom)
        return dom

    def test_loads_and_highlights_the_current_action(self):
        # An action's block ends at its switch: at t = 0.1 the gripper moves down to the ball
        # (grasp at slice 4 of 23), at t = 0.9 the ball flies to the bucket (sit at 23).
        for name, time, action, mode in (("early", "0.1000", "(grasp gripper ball)",
                                          "stable:table"),
                                         ("late", "0.9000", "(sit ball bucket)", "free")):
            self.check_page(name, time, action, "ball: " + mode)

    def test_screenshots_differ_where_the_ball_moved(self):
        _, early = self.session("early")
        _, late = self.session("late")
        self.assertEqual(early.shape, late.shape)
        scene = slice(40, int(early.shape[0] * 0.8))  # below the title, above the controls

        def ball_pixels(img):
            px = img[scene]
            red = (px[:, :, 0] > 0.45) & (px[:, :, 1] < 0.25) & (px[:, :, 2] < 0.25)
            ys, xs = numpy.nonzero(red)
            return len(xs), (xs.mean() if len(xs) else 0), (ys.mean() if len(ys) else 0)

        n0, x0, y0 = ball_pixels(early)
        n1, x1, y1 = ball_pixels(late)
        print("ball pixels %d at (%.0f, %.0f) and %d at (%.0f, %.0f)" % (n0, x0, y0, n1, x1, y1))
        self.assertGreater(n0, 15)  # about 40 and 60 px at this window size
        self.assertGreater(n1, 15)
        self.assertGreater(numpy.hypot(x1 - x0, y1 - y0), 40)  # the ball moved on screen
        changed = numpy.abs(early[scene] - late[scene]).max(axis=2) > 0.1
        self.assertGreater(changed.sum(), 2 * min(n0, n1))
        self.assertLess(changed.mean(), 0.05)  # the table, bucket and wall stayed put

    def test_real_p4_trajectory(self):
        """corvid's own p4 solution: the approach to the ball at t = 0.2 (slice 14; grasp at
        19), the ball's flight at t = 0.8 (slice 55; thrown at 39, lands at 59)."""
        self.assertEqual(self.real_view.returncode, 0, self.real_view.stderr)
        for name, time, action, mode in (("p4-early", "0.2000", "(grasp gripperL blueBall)",
                                          "stable:world"),
                                         ("p4-late", "0.8000", "(sit blueBall bucket)", "free")):
            dom = self.check_page(name, time, action, "blueBall: " + mode)
            self.assertIn("stick: stable:world", dom)
            # three.js reports misuse (a removed constant, a bad geometry) as THREE.* messages.
            three = [line for line in self.sessions[name][4] if '"THREE.' in line]
            self.assertEqual(three, [])

    def test_real_p4_screenshots(self):
        """The scene's colours are where they belong and the blue ball moved on screen."""
        _, early = self.session("p4-early")
        _, late = self.session("p4-late")
        self.assertEqual(early.shape, late.shape)
        scene = slice(40, int(early.shape[0] * 0.8))

        def count(img):
            px = img[scene]
            r, g, b = px[:, :, 0], px[:, :, 1], px[:, :, 2]
            blue = (b > 0.5) & (r < 0.35) & (g < 0.45)           # the ball (0.1, 0.2, 0.9)
            green = (g > 0.5) & (r < 0.45) & (b < 0.45)          # the bucket (0.1, 0.7, 0.2)
            spread = px.max(axis=2) - px.min(axis=2)
            # The robot's links (grey 0.7, shaded); the floor grid is lighter than 0.6.
            grey = (px.max(axis=2) < 0.6) & (px.min(axis=2) > 0.3) & (spread < 0.03)
            ys, xs = numpy.nonzero(blue)
            return blue.sum(), green.sum(), grey.sum(), numpy.array([xs.mean(), ys.mean()])

        b0, g0, k0, at0 = count(early)
        b1, g1, k1, at1 = count(late)
        print("p4: ball %d px at %s and %d px at %s; bucket %d/%d px; robot %d/%d px"
              % (b0, at0.round(), b1, at1.round(), g0, g1, k0, k1))
        self.assertGreater(min(b0, b1), 40)      # about 90 and 150 px at 720 x 480
        self.assertGreater(min(g0, g1), 500)     # about 1400 px, the same at both times
        self.assertLess(abs(g0 - g1), 0.1 * g0)
        self.assertGreater(min(k0, k1), 1000)    # about 2000 px; without the links 400
        self.assertGreater(numpy.hypot(*(at1 - at0)), 30)  # about 70 px
        changed = numpy.abs(early[scene] - late[scene]).max(axis=2) > 0.1
        self.assertLess(changed.mean(), 0.08)    # the arm and the ball moved, little else

    def test_keyframes_show_their_own_times(self):
        """A bound's keyframes (`--bound-paths`): the clock reads the file's times, not
        slice x dt; halfway (slice 11.5 of 23) lies inside the 1.25 s gap."""
        self.assertEqual(self.keyed_view.returncode, 0, self.keyed_view.stderr)
        dom = self.check_page("keyframes", "0.5000", "(sit ball bucket)", "ball: free")
        self.assertIn("t = 3.38 / 6.75 s · keyframe 12 / 23", dom)
        self.assertIn("24 keyframes", dom)

    def test_gallery_of_a_run(self):
        self.assertEqual(self.gallery_view.returncode, 0, self.gallery_view.stderr)
        self.assertIn("wrote %s (2 trajectories)" % self.gallery, self.gallery_view.stdout)
        dom, _ = self.session("gallery")
        attrs = self.body(dom)
        self.assertNotIn("error", attrs, attrs.get("error"))
        self.assertEqual(attrs.get("ready"), "1")
        items = re.findall(r'<li( class="current")?><b>([^<]*)</b><span class="cost">([^<]*)',
                           dom)
        self.assertEqual(items, [("", "solution 1", " cost 4.500"),
                                 (' class="current"', "solution 2", " cost 3.250")])
        # The cheaper solution (3.25 < 4.5) carries the badge.
        self.assertEqual(re.findall(r'<b>([^<]*)</b><span class="cost">[^<]*</span> '
                                    r'<span class="best">best</span>', dom), ["solution 2"])

    def test_bad_input_names_the_file(self):
        bad = os.path.join(self.dir, "bad.json")
        with open(FIXTURE) as f:
            traj = json.load(f)
        traj["frames"][2]["poses"].pop()
        with open(bad, "w") as f:
            json.dump(traj, f)
        out = subprocess.run([corvid(), "view", bad], capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 3)  # kInputError
        self.assertIn("bad.json", out.stderr)
        self.assertIn("frame 'ball': expected 24 poses", out.stderr)
        with open(FIXTURE) as f:
            traj = json.load(f)
        traj["times"] = keyframe_times(traj["slices"])[:-1]
        with open(bad, "w") as f:
            json.dump(traj, f)
        out = subprocess.run([corvid(), "view", bad], capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 3)
        self.assertIn("expected \"times\": one non-decreasing time per slice (24)", out.stderr)


if __name__ == "__main__":
    unittest.main()
