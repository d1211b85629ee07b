#!/usr/bin/env python3
"""quatview's window tests: the real `quatview view` window, used as a person would use it.

Each case starts `quatview view` in the X server it runs in (CTest runs every case under its own
`xvfb-run`), finds the window with `xdotool search --sync`, moves the real pointer and presses keys
with xdotool, saves the view (S, or --screenshot) and checks it against `quatview render` at the
orientation Shoemake's arcball predicts for what was done. The prediction is computed here, in
Python, from the press and release positions alone -- never by asking the C++ code.

    xvfb-run -a -s "-screen 0 1280x1024x24" python3 tests/window/window_test.py CASE \\
        --quatview build/quatview --workdir DIR [--models build/tests/models]

CASE is one of the names listed by --help. Needs xdotool, python3-xlib (X connection: window
images, the drag-and-drop source, syncing) and, for `minimise`, twm. Exit status 0 = pass.
"""
import argparse
import json
import math
import os
import queue
import re
import shutil
import signal
import struct
import subprocess
import sys
import threading
import time
import urllib.parse
import zlib
from pathlib import Path

try:
    from Xlib import X, Xatom, display as xdisplay, error as xerror
    from Xlib.protocol import event as xevent
except ImportError:  # e.g. a pyenv python3: Debian's python3-xlib is pure Python
    sys.path.append("/usr/lib/python3/dist-packages")
    from Xlib import X, Xatom, display as xdisplay, error as xerror
    from Xlib.protocol import event as xevent

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "tests" / "data"
AXES = REPO / "assets" / "quatview_axes.gltf"

SIZE = (512, 512)     # the window the drag cases use, in screen coordinates
STEPS = 8             # pointer moves between press and release
OFF_TURN = "0.3,1,0.2,1"  # the negative control: one degree about an oblique axis must be caught
WATCHDOG = 100        # seconds for a whole case


class Failure(Exception):
    pass


def log(message):
    print(message, flush=True)


# --- Shoemake's arcball, independently of src/core/arcball.cpp ---------------------------------
# Ball: centre (w/2, h/2), radius min(w, h)/2, y up, z towards the viewer; a drag from p0 to p1
# gives q = [p0.p1, p0 x p1], and the orientation is q * (orientation at the press).

def ball_point(x, y, w, h):
    r = min(w, h) / 2.0
    px, py = (x - w / 2.0) / r, (h / 2.0 - y) / r
    m = px * px + py * py
    if m > 1.0:  # outside the ball: the nearest point of the rim
        s = 1.0 / math.sqrt(m)
        return (px * s, py * s, 0.0)
    return (px, py, math.sqrt(1.0 - m))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def constrain(p, axis):
    """Shoemake's ConstrainToAxis: onto the plane through the centre perpendicular to the axis,
    kept on the front half (negated if z < 0), normalised."""
    d = dot(p, axis)
    v = tuple(pi - d * ai for pi, ai in zip(p, axis))
    n = math.sqrt(dot(v, v))
    if n < 1e-6:
        raise Failure("test error: a constrained point at the axis pole")
    if v[2] < 0:
        v = tuple(-c for c in v)
    return tuple(c / n for c in v)


def qmul(a, b):  # Hamilton product, w first
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def qnormalise(q):
    n = math.sqrt(dot(q, q))
    return tuple(c / n for c in q)


IDENTITY = (1.0, 0.0, 0.0, 0.0)
AXIS = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def predict(start, size, press, release, axis=None):
    """The orientation after one drag from `press` to `release` (window coordinates, y down)."""
    p0, p1 = ball_point(*press, *size), ball_point(*release, *size)
    if axis:
        p0, p1 = constrain(p0, AXIS[axis]), constrain(p1, AXIS[axis])
    drag = (dot(p0, p1),) + cross(p0, p1)
    return qnormalise(qmul(drag, start))


def angle_between(a, b):  # degrees; q and -q are the same rotation
    return math.degrees(2.0 * math.acos(min(1.0, abs(dot(a, b)))))


def wxyz(q):
    return ",".join(f"{c:.9f}" for c in q)


# --- PNG, stdlib only --------------------------------------------------------------------------

def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise Failure(f"{path}: not a PNG")
    return struct.unpack(">II", head[16:24])


def write_png(path, width, height, rgba):
    rows = b"".join(b"\x00" + rgba[y * width * 4:(y + 1) * width * 4] for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))


# --- the session: X connection, tools, processes ---------------------------------------------

class Session:
    def __init__(self, args):
        self.quatview = str(Path(args.quatview).resolve())
        self.models = Path(args.models).resolve() if args.models else None
        self.trim_counter = str(Path(args.trim_counter).resolve()) if args.trim_counter else None
        self.workdir = Path(args.workdir).resolve()
        shutil.rmtree(self.workdir, ignore_errors=True)
        self.workdir.mkdir(parents=True)
        self.display = xdisplay.Display()
        self.root = self.display.screen().root
        self.viewers = []
        self.helpers = []  # other processes to stop at the end (the window manager)
        self.images = []   # every image made, for the report on failure
        self.counter = 0

    def model(self, name):
        if self.models is None:
            raise Failure("this case needs --models DIR (the generated models, build/tests/models)")
        path = self.models / name
        if not path.exists():
            raise Failure(f"{path} is missing: run assets/generate_models.py all {self.models}")
        return path

    def name(self, stem):  # a fresh, numbered file name in the work folder
        self.counter += 1
        return self.workdir / (f"{self.counter:02d}_" + re.sub(r"[^A-Za-z0-9_.-]+", "_", stem))

    def run(self, cmd, timeout=30, check=True, cwd=None):
        try:
            p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout, cwd=cwd)
        except subprocess.TimeoutExpired:
            raise Failure(f"timed out after {timeout} s: {' '.join(map(str, cmd))}")
        if check and p.returncode != 0:
            raise Failure(f"exit {p.returncode}: {' '.join(map(str, cmd))}\n{p.stdout}{p.stderr}")
        return p

    def xdotool(self, *args, check=True):
        p = self.run(["xdotool", *args], check=check)
        self.display.sync()  # a round trip: the X server has taken in what xdotool sent before this
        return p

    def render(self, model, orientation, size, stem, extra=()):
        out = self.name(stem + ".png")
        self.run([self.quatview, "render", model, "--size", f"{size[0]}x{size[1]}",
                  "--orientation", wxyz(orientation), *extra, "-o", out])
        self.images.append(out)
        return out

    def compare(self, actual, reference, expect_match=True, what=""):
        diff = actual.with_name(actual.stem + ".diff.png")
        p = self.run([self.quatview, "compare", actual, reference, "--diff", diff], check=False)
        summary = " ".join(line.strip() for line in p.stdout.splitlines()[:1])
        if p.returncode not in (0, 1):
            raise Failure(f"compare failed (exit {p.returncode}): {actual} {reference}\n{p.stdout}{p.stderr}")
        matched = p.returncode == 0
        if matched != expect_match:
            raise Failure(f"{what}: expected the images to {'match' if expect_match else 'differ'}, "
                          f"but they {'match' if matched else 'differ'}\n  actual:    {actual}\n"
                          f"  reference: {reference}\n  diff:      {diff}\n{p.stdout}")
        log(f"ok: {what}: {'match' if matched else 'differ, as they must'} ({summary})")

    def check_prediction(self, viewer, model, predicted, size, what, screenshot=None):
        """S in the window, then the screenshot must match `quatview render` at `predicted`, and
        must not match a render one degree off (the check can fail)."""
        shot = screenshot or viewer.screenshot(what.replace(" ", "_"))
        if png_size(shot) != tuple(size):
            raise Failure(f"{shot} is {png_size(shot)}, the window is {size}")
        ref = self.render(model, predicted, size, "predicted_" + what.replace(" ", "_"))
        self.compare(shot, ref, True, f"{what}: screenshot vs render at the predicted {wxyz(predicted)}")
        off = self.render(model, predicted, size, "off_" + what.replace(" ", "_"), ["--axis-angle", OFF_TURN])
        self.compare(shot, off, False, f"{what}: screenshot vs render 1 degree off")
        return shot

    def wm_running(self):
        catch = xerror.CatchError(xerror.BadAccess)
        self.root.change_attributes(event_mask=X.SubstructureRedirectMask, onerror=catch)
        self.display.sync()
        if catch.get_error() is None:  # nobody had it: give it back
            self.root.change_attributes(event_mask=0)
            self.display.sync()
            return False
        return True

    def start_window_manager(self):
        rc = self.workdir / "twmrc"
        rc.write_text("RandomPlacement\nNoTitle\n")  # no interactive placement, no title bar
        wm_log = open(self.workdir / "twm.log", "w")
        # twm builds its fonts for the locale; under a UTF-8 locale it needs fonts that Xvfb may not
        # have (Debian's xfonts-base has only the ISO 8859-1 "variable"), so it runs in the C locale.
        env = dict(os.environ, LC_ALL="C")
        proc = subprocess.Popen(["twm", "-f", str(rc)], stdout=wm_log, stderr=subprocess.STDOUT, env=env)
        self.helpers.append(proc)
        deadline = time.monotonic() + 10
        while not self.wm_running():
            if proc.poll() is not None or time.monotonic() > deadline:
                raise Failure(f"twm did not start (see {self.workdir / 'twm.log'})")
            time.sleep(0.05)
        log("ok: twm manages the screen")

    def cleanup(self):
        for v in self.viewers:
            v.kill()
        for p in self.helpers:
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(5)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()


class Viewer:
    """One `quatview view` process and its window."""

    def __init__(self, s, model, *flags, cwd=None, wait=True, watching=False, env=None):
        self.s = s
        self.watching = watching  # --watch: idle waits end every 250 ms (poll with a timeout)
        self.cwd = Path(cwd or s.workdir)
        self.cwd.mkdir(parents=True, exist_ok=True)
        self.cmd = [s.quatview, "view", str(model), *map(str, flags)]
        log("start: " + " ".join(self.cmd))
        # The recent files (view keeps them in $XDG_STATE_HOME) go to the case's own folder, never $HOME.
        env = dict(os.environ, XDG_STATE_HOME=str(s.workdir / "state"), **(env or {}))
        self.proc = subprocess.Popen(self.cmd, cwd=self.cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True, bufsize=1, env=env)
        s.viewers.append(self)
        self.stdout, self.stderr = [], []
        self.lines = queue.Queue()
        self.readers = [threading.Thread(target=self._read, args=(self.proc.stdout, self.stdout, True), daemon=True),
                        threading.Thread(target=self._read, args=(self.proc.stderr, self.stderr, False), daemon=True)]
        for t in self.readers:
            t.start()
        self.wid = None
        if wait:
            self.find_window()
            self.wait_drawn()

    def _read(self, stream, lines, is_stdout):
        for line in stream:
            lines.append(line.rstrip("\n"))
            if is_stdout:
                self.lines.put(line.rstrip("\n"))

    def alive(self):
        return self.proc.poll() is None

    def require_alive(self, what):
        if not self.alive():
            raise Failure(f"quatview exited ({self.proc.returncode}) {what}")
        log(f"ok: quatview still running {what}")

    def report(self):
        return (f"  command: {' '.join(self.cmd)}\n  stdout:\n" + "".join(f"    {l}\n" for l in self.stdout)
                + "  stderr:\n" + "".join(f"    {l}\n" for l in self.stderr))

    def find_window(self, timeout=20):
        # --sync waits until the window exists; --pid: the window of THIS process (_NET_WM_PID).
        cmd = ["xdotool", "search", "--sync", "--onlyvisible", "--pid", str(self.proc.pid), "--name", "^quatview - "]
        search = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        deadline = time.monotonic() + timeout
        while search.poll() is None:
            if not self.alive() or time.monotonic() > deadline:
                search.kill()
                search.wait()
                if not self.alive():
                    self.wait_readers()
                    raise Failure(f"quatview exited ({self.proc.returncode}) before its window appeared")
                raise Failure(f"no quatview window after {timeout} s")
            time.sleep(0.02)
        ids = search.stdout.read().split()
        if len(ids) != 1:
            raise Failure(f"expected one window of pid {self.proc.pid}, found {ids}")
        self.wid = int(ids[0])
        self.window = self.s.display.create_resource_object("window", self.wid)
        log(f"ok: found the window {self.wid:#x} ({self.title()}) with xdotool search --sync --pid")

    def title(self):
        return self.s.run(["xdotool", "getwindowname", self.wid]).stdout.strip()

    def geometry(self):
        g = self.window.get_geometry()
        return (g.width, g.height)

    def capture(self):
        """What the window shows, as (width, height, RGBA bytes)."""
        w, h = self.geometry()
        image = self.window.get_image(0, 0, w, h, X.ZPixmap, 0xFFFFFFFF)
        info = self.s.display.display.info
        if (image.depth != 24 or len(image.data) != w * h * 4 or info.image_byte_order != X.LSBFirst
                or self.s.display.screen().root_depth != 24):
            raise Failure(f"unexpected window image format (depth {image.depth}, {len(image.data)} bytes); "
                          "run under Xvfb -screen 0 WxHx24")
        data = image.data  # 32 bits per pixel, 0x00RRGGBB little-endian: B, G, R, X
        rgba = bytearray(len(data))
        rgba[0::4], rgba[1::4], rgba[2::4] = data[2::4], data[1::4], data[0::4]
        rgba[3::4] = b"\xff" * (w * h)
        return w, h, bytes(rgba)

    def save_capture(self, stem):
        w, h, rgba = self.capture()
        path = self.s.name(stem + ".png")
        write_png(path, w, h, rgba)
        self.s.images.append(path)
        return path

    def wait_drawn(self, timeout=15):
        """Until the window shows more than one colour (the first frame is on screen)."""
        deadline = time.monotonic() + timeout
        while True:
            _, _, rgba = self.capture()
            if len({rgba[i:i + 4] for i in range(0, len(rgba), 4 * 7)}) > 1:
                break
            if not self.alive() or time.monotonic() > deadline:
                raise Failure("the window stayed blank")
            time.sleep(0.05)
        self.wait_idle()
        log("ok: the window has drawn")

    def wait_idle(self, timeout=10):
        """Until quatview waits for input: its main thread sits in glfwWaitEvents' poll() (several
        fds, no timeout) on two samples in a row, so everything sent so far has been handled and
        drawn. Read from /proc/PID/syscall (x86-64 Linux); elsewhere a generous pause."""
        path = Path(f"/proc/{self.proc.pid}/syscall")
        deadline = time.monotonic() + timeout
        seen = 0
        while self.alive():
            try:
                fields = path.read_text().split()
            except OSError:
                fields = []
            if os.uname().machine != "x86_64" or not fields or not (fields[0] == "running" or fields[0].isdigit()):
                time.sleep(0.25)
                return
            # poll(fds, nfds, no timeout); with --watch also ppoll (glfwWaitEventsTimeout)
            waiting = (len(fields) >= 4 and int(fields[2], 16) >= 2
                       and ((fields[0] == "7" and int(fields[3], 16) & 0xFFFFFFFF == 0xFFFFFFFF)
                            or (self.watching and fields[0] in ("7", "271"))))
            seen = seen + 1 if waiting else 0
            if seen >= 2:
                return
            if time.monotonic() > deadline:
                raise Failure(f"quatview did not become idle within {timeout} s")
            time.sleep(0.01)

    # --- input, as a person gives it ---
    def move(self, x, y):
        self.s.xdotool("mousemove", "--window", self.wid, int(x), int(y))
        self.wait_idle()

    def drag(self, points, key=None, key_after=None, action_at=None):
        """Press the left button at points[0], move through the rest, release at points[-1].
        `key` is held through the whole drag (pressed before the button); `key_after=(k, i)`
        presses key k once the pointer is at points[i], mid-drag. Keys are released after.
        `action_at=(i, f)` calls f() once the pointer is at points[i] (the button still down)."""
        self.move(*points[0])
        if key:
            self.s.xdotool("keydown", "--window", self.wid, key)
            self.wait_idle()
        self.s.xdotool("mousedown", "1")
        self.wait_idle()
        for i, (x, y) in enumerate(points[1:], start=1):
            self.move(x, y)
            if key_after and key_after[1] == i:
                self.s.xdotool("keydown", "--window", self.wid, key_after[0])
                self.wait_idle()
            if action_at and action_at[0] == i:
                action_at[1]()
        self.s.xdotool("mouseup", "1")
        self.wait_idle()
        for k in filter(None, [key, key_after and key_after[0]]):
            self.s.xdotool("keyup", "--window", self.wid, k)
            self.wait_idle()
        log(f"ok: dragged {points[0]} -> {points[-1]} in {len(points) - 1} moves"
            + (f", holding {key}" if key else "") + (f", {key_after[0]} pressed at {points[key_after[1]]}" if key_after else ""))

    def next_line(self, prefix, timeout=15):
        deadline = time.monotonic() + timeout
        while True:
            try:
                line = self.lines.get(timeout=max(0.01, deadline - time.monotonic()))
            except queue.Empty:
                raise Failure(f"no '{prefix}' line from quatview within {timeout} s")
            if line.startswith(prefix):
                return line[len(prefix):].strip()

    def screenshot(self, stem, idle=True):
        """Press S; quatview writes quatview_screenshot_NNNN.png and prints its path. `idle=False`
        while an animation plays (the viewer then never waits for input)."""
        self.s.xdotool("key", "--window", self.wid, "s")
        path = self.cwd / self.next_line("screenshot:")
        if not path.exists():
            raise Failure(f"quatview printed 'screenshot: {path}' but there is no such file")
        kept = self.s.name(stem + ".png")
        shutil.copyfile(path, kept)
        self.s.images.append(kept)
        log(f"ok: S saved {path.name} ({kept.name})")
        if idle:
            self.wait_idle()
        return kept

    def quit(self, timeout=15):
        """Press Q; quatview must exit 0 and print `orientation: w,x,y,z`, returned."""
        # The window is gone before a key release could be sent to it: release Q afterwards, in
        # the X server (xdotool sends keys to a focused window through XTEST).
        self.s.xdotool("keydown", "--window", self.wid, "q")
        try:
            return self.wait_exit(timeout)
        finally:
            self.s.xdotool("keyup", "q", check=False)

    def wait_exit(self, timeout=30):
        try:
            rc = self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            raise Failure(f"quatview did not exit within {timeout} s")
        self.wait_readers()
        if rc != 0:
            raise Failure(f"quatview exited {rc}")
        found = [l for l in self.stdout if l.startswith("orientation:")]
        if len(found) != 1:
            raise Failure("expected one 'orientation:' line on stdout")
        q = tuple(float(c) for c in found[0].split(":", 1)[1].split(","))
        log(f"ok: quatview exited 0, orientation: {wxyz(q)}")
        return q

    def wait_readers(self):
        for t in self.readers:
            t.join(5)

    def kill(self):
        if self.alive():
            self.proc.kill()
            self.proc.wait()


def check_orientation(printed, predicted, what):
    d = abs(dot(printed, predicted))
    if not d > 1 - 1e-6:
        raise Failure(f"{what}: quatview printed {wxyz(printed)}, the arcball predicts {wxyz(predicted)} "
                      f"({angle_between(printed, predicted):.4f} degrees apart, |dot| = {d:.9f})")
    log(f"ok: {what}: printed orientation = prediction (|dot| = {d:.9f})")


def line(a, b, steps=STEPS):
    return [(round(a[0] + (b[0] - a[0]) * i / steps), round(a[1] + (b[1] - a[1]) * i / steps)) for i in range(steps + 1)]


# --- the cases ---------------------------------------------------------------------------------

def case_drag_inside(s):
    """A drag that stays inside the ball, with the HUD on (S leaves it out): the screenshot is
    `quatview render` at the orientation Shoemake's formula gives for the press and release."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "512x512")  # HUD on: its panel is at the top left; drag below it
    press, release = (380, 300), (250, 430)
    v.drag(line(press, release))
    predicted = predict(IDENTITY, SIZE, press, release)
    s.check_prediction(v, model, predicted, SIZE, "inside drag")
    s.compare(v.save_capture("on_screen_with_hud"), s.render(model, predicted, SIZE, "predicted_on_screen"), False,
              "inside drag: the window on the screen (with the HUD) vs render (so the HUD was there)")
    check_orientation(v.quit(), predicted, "inside drag")


def case_drag_rim(s):
    """A drag that leaves the ball (its end maps onto the rim, z = 0), along a detour (only the
    press and release count), without the HUD: the screenshot and what the window shows on the
    screen both match the prediction."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "512x512", "--no-hud")
    press, release = (220, 300), (495, 45)
    if math.hypot(release[0] - 256, release[1] - 256) <= 256:
        raise Failure("test error: the release point is inside the ball")
    path = line(press, (150, 120), 4) + line((150, 120), release, 5)[1:]
    v.drag(path)
    predicted = predict(IDENTITY, SIZE, press, release)
    s.check_prediction(v, model, predicted, SIZE, "rim drag")
    on_screen = v.save_capture("on_screen_rim_drag")
    s.compare(on_screen, s.render(model, predicted, SIZE, "predicted_on_screen"), True,
              "rim drag: the window's pixels on the screen vs render at the prediction")
    check_orientation(v.quit(), predicted, "rim drag")


def case_drag_constrained(s):
    """Holding X through a drag turns about the view's x axis only (Shoemake's constraint: twice
    the angle between the points projected onto the plane perpendicular to the axis); then a
    second drag where Z is pressed mid-drag continues from where the model is, about z."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "512x512", "--no-hud")
    press, release = (300, 180), (230, 350)
    v.drag(line(press, release), key="x")
    q1 = predict(IDENTITY, SIZE, press, release, axis="x")
    angle = angle_between(q1, IDENTITY)
    if abs(q1[2]) > 1e-12 or abs(q1[3]) > 1e-12 or angle < 20:
        raise Failure("test error: the X-constrained prediction is not a sizeable turn about x")
    s.check_prediction(v, model, q1, SIZE, f"X held ({angle:.2f} deg about x)")

    # second drag: free from a to m, then Z pressed: about z from m to b
    a, m, b = (180, 300), (260, 330), (380, 200)
    path = line(a, m, 4) + line(m, b, 4)[1:]
    v.drag(path, key_after=("z", 4))
    q2 = predict(predict(q1, SIZE, a, m), SIZE, m, b, axis="z")
    s.check_prediction(v, model, q2, SIZE, "Z pressed mid-drag")
    check_orientation(v.quit(), q2, "constrained drags")


def case_replay(s):
    """A recorded live drag (--record), replayed (--replay --screenshot), gives an image that
    matches the live S screenshot and the same orientation; two replays give identical bytes."""
    model = s.model("letter_f.glb")
    rec = s.workdir / "drag.json"
    v = Viewer(s, model, "--size", "512x512", "--no-hud", "--record", rec)
    press, release = (320, 170), (200, 360)
    v.drag(line(press, (420, 420), 4) + line((420, 420), release, 4)[1:])
    predicted = predict(IDENTITY, SIZE, press, release)
    live = s.check_prediction(v, model, predicted, SIZE, "live drag")
    live_q = v.quit()
    check_orientation(live_q, predicted, "live drag")
    if not rec.exists():
        raise Failure("--record wrote no file")
    outputs = []
    for run in (1, 2):
        out = s.workdir / f"replay{run}" / "replay.png"
        r = Viewer(s, model, "--size", "512x512", "--no-hud", "--replay", rec, "--screenshot", out,
                   cwd=out.parent, wait=False)
        q = r.wait_exit(60)
        if wxyz(q) != wxyz(live_q):
            raise Failure(f"replay {run} ends at {wxyz(q)}, the live session at {wxyz(live_q)}")
        log(f"ok: replay {run} ends at the live orientation")
        s.images.append(out)
        outputs.append(out)
    s.compare(outputs[0], live, True, "replay --screenshot vs the live S screenshot")
    if outputs[0].read_bytes() != outputs[1].read_bytes():
        raise Failure(f"two replays gave different bytes: {outputs[0]} {outputs[1]}")
    log("ok: two replays gave identical PNG bytes")
    same = outputs[0].read_bytes() == live.read_bytes()
    log(f"note: the replay is {'byte for byte' if same else 'not byte for byte'} the live screenshot")


def case_resize(s):
    """Resizing the window (xdotool windowsize) does not crash; the view follows the new size
    (S = render at that size), the arcball uses the new ball, a resize in the middle of a drag
    turns nothing (the drag goes on from the same cursor on the new ball), and a replay of the
    session, resizes included, ends on the same image."""
    model = s.model("letter_f.glb")
    rec = s.workdir / "resize.json"
    v = Viewer(s, model, "--size", "512x512", "--no-hud", "--record", rec)
    a0, a1 = (300, 200), (220, 320)
    v.drag(line(a0, a1))
    qa = predict(IDENTITY, SIZE, a0, a1)
    wide = (700, 400)
    v.s.xdotool("windowsize", "--sync", v.wid, *wide)
    v.wait_idle()
    if v.geometry() != wide:
        raise Failure(f"the window is {v.geometry()} after windowsize {wide}")
    v.require_alive("after the resize to 700x400")
    s.check_prediction(v, model, qa, wide, "resized to 700x400")
    b0, b1 = (470, 120), (330, 300)  # ball: centre (350, 200), radius 200
    v.drag(line(b0, b1))
    qb = predict(qa, wide, b0, b1)
    s.check_prediction(v, model, qb, wide, "drag in 700x400")
    on_screen = v.save_capture("on_screen_700x400")
    s.compare(on_screen, s.render(model, qb, wide, "predicted_on_screen"), True,
              "700x400: the window's pixels on the screen vs render at the prediction")

    def back_to_512():  # in the middle of the next drag: the resize itself must turn nothing
        v.s.xdotool("windowsize", "--sync", v.wid, *SIZE)
        v.wait_idle()
        if v.geometry() != SIZE:
            raise Failure(f"the window is {v.geometry()} after windowsize {SIZE}")
        v.require_alive("after the resize back to 512x512, mid-drag")
    c0, cm, c1 = (420, 250), (330, 330), (200, 300)  # cm and c1 are inside both windows
    v.drag(line(c0, cm, 4) + line(cm, c1, 4)[1:], action_at=(4, back_to_512))
    # up to the resize: the 700x400 ball; from there on: the 512x512 ball, from the same cursor
    qc = predict(predict(qb, wide, c0, cm), SIZE, cm, c1)
    last = s.check_prediction(v, model, qc, SIZE, "drag resized to 512x512 midway")
    check_orientation(v.quit(), qc, "resize session")
    out = s.workdir / "replay" / "replay.png"
    r = Viewer(s, model, "--no-hud", "--replay", rec, "--screenshot", out, cwd=out.parent, wait=False)
    check_orientation(r.wait_exit(60), qc, "replay of the resize session")
    s.images.append(out)
    s.compare(out, last, True, "replay of the resize session vs the last live S screenshot")


def wm_state(v):
    prop = v.window.get_full_property(v.s.display.intern_atom("WM_STATE"), X.AnyPropertyType)
    return {1: "normal", 3: "iconic", 0: "withdrawn"}.get(prop.value[0], str(prop.value[0])) if prop else None


def wait_wm_state(v, state, timeout=10):
    deadline = time.monotonic() + timeout
    while wm_state(v) != state:
        if time.monotonic() > deadline:
            raise Failure(f"WM_STATE is {wm_state(v)}, not {state}, after {timeout} s")
        time.sleep(0.05)


def visible_windows(v):
    p = v.s.run(["xdotool", "search", "--onlyvisible", "--pid", v.proc.pid, "--name", "^quatview - "], check=False)
    return [int(w) for w in p.stdout.split()]


def minimised_viewer(s, model):
    s.start_window_manager()
    v = Viewer(s, model, "--size", "512x512", "--no-hud")
    wait_wm_state(v, "normal")
    return v


def minimise(v):
    v.s.xdotool("windowminimize", "--sync", v.wid)
    wait_wm_state(v, "iconic")
    if visible_windows(v):
        raise Failure("the window is still viewable after windowminimize")
    log("ok: the window is iconified (WM_STATE Iconic, not viewable)")


def restore(v):
    v.s.xdotool("windowmap", "--sync", v.wid)
    wait_wm_state(v, "normal")
    if visible_windows(v) != [v.wid]:
        raise Failure("the window is not viewable after windowmap")
    # A person clicks into the window to type again; twm gives the focus back only on pointer
    # moves. (Without focus xdotool would fall back to XSendEvent key events with time 0, which
    # GLFW drops for a key it has seen with a real time: its XIM duplicate filter.)
    v.s.xdotool("windowfocus", "--sync", v.wid)
    v.wait_idle()
    log("ok: the window is back (WM_STATE Normal, viewable, focused)")


def case_minimise(s):
    """Under a window manager (twm), minimising the window really iconifies it; quatview survives,
    keeps running, and after it is mapped again S and the arcball still work."""
    model = s.model("letter_f.glb")
    v = minimised_viewer(s, model)
    a0, a1 = (200, 180), (330, 290)
    v.drag(line(a0, a1))
    qa = predict(IDENTITY, SIZE, a0, a1)
    before = s.check_prediction(v, model, qa, SIZE, "before minimising")
    minimise(v)
    time.sleep(0.5)
    v.require_alive("0.5 s after being minimised")
    restore(v)
    v.require_alive("after being restored")
    after = v.screenshot("after_restoring")
    s.compare(after, before, True, "S after restoring vs S before minimising")
    b0, b1 = (260, 330), (180, 200)
    v.drag(line(b0, b1))
    qb = predict(qa, SIZE, b0, b1)
    s.check_prediction(v, model, qb, SIZE, "drag after restoring")
    check_orientation(v.quit(), qb, "minimise session")


class XdndSource:
    """A minimal XDND (version 5) drag source: what a file manager does when a file is dropped on
    a window. Owns XdndSelection and serves it as text/uri-list."""

    def __init__(self, s):
        self.d = s.display
        self.atom = {n: self.d.intern_atom(n) for n in (
            "XdndAware", "XdndSelection", "XdndEnter", "XdndPosition", "XdndStatus", "XdndDrop",
            "XdndFinished", "XdndLeave", "XdndActionCopy", "text/uri-list")}
        self.window = s.root.create_window(-10, -10, 1, 1, 0, X.CopyFromParent)
        self.d.sync()

    def send(self, target, kind, data):
        e = xevent.ClientMessage(window=target, client_type=self.atom[kind], data=(32, data + [0] * (5 - len(data))))
        target.send_event(e, event_mask=0, propagate=False)
        self.d.flush()

    def wait_event(self, wanted, timeout=10):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            while self.d.pending_events():
                e = self.d.next_event()
                result = wanted(e)
                if result is not None:
                    return result
            self.d.sync()
            time.sleep(0.01)
        return None

    def drop(self, viewer, path):
        target = viewer.window
        aware = target.get_full_property(self.atom["XdndAware"], Xatom.ATOM)
        if not aware or aware.value[0] < 5:
            raise Failure(f"the window does not accept XDND version 5 (XdndAware = {aware and list(aware.value)})")
        uri = "file://" + urllib.parse.quote(str(path)) + "\r\n"
        self.window.set_selection_owner(self.atom["XdndSelection"], X.CurrentTime)
        self.d.sync()
        me = self.window.id
        self.send(target, "XdndEnter", [me, 5 << 24, self.atom["text/uri-list"]])
        w, h = viewer.geometry()
        pos = s_root_coords(viewer, w // 2, h // 2)
        self.send(target, "XdndPosition", [me, 0, (pos[0] << 16) | pos[1], X.CurrentTime, self.atom["XdndActionCopy"]])

        def status(e):
            if e.type == X.ClientMessage and e.client_type == self.atom["XdndStatus"]:
                return e.data[1][1]
            return None
        accepted = self.wait_event(status)
        if accepted is None or not accepted & 1:
            self.send(target, "XdndLeave", [me])
            raise Failure(f"the window did not accept the drag (XdndStatus: {accepted})")
        self.send(target, "XdndDrop", [me, 0, X.CurrentTime])

        def serve(e):
            if e.type == X.SelectionRequest and e.selection == self.atom["XdndSelection"]:
                requestor = e.requestor
                prop = e.property or e.target
                ok = e.target == self.atom["text/uri-list"]
                if ok:
                    requestor.change_property(prop, e.target, 8, uri.encode())
                reply = xevent.SelectionNotify(time=e.time, requestor=requestor, selection=e.selection,
                                               target=e.target, property=prop if ok else X.NONE)
                requestor.send_event(reply, event_mask=0, propagate=False)
                self.d.flush()
                return None
            if e.type == X.ClientMessage and e.client_type == self.atom["XdndFinished"]:
                return e.data[1][1]
            return None
        finished = self.wait_event(serve)
        if finished is None:
            raise Failure("no XdndFinished from the window")
        if not finished:  # GLFW 3.3 puts the byte count of the data here, not just bit 0
            raise Failure("the window reported the drop as not accepted (XdndFinished)")
        viewer.wait_idle()
        log(f"ok: dropped {path} (XdndStatus accepted, data served, XdndFinished)")


def s_root_coords(viewer, x, y):
    t = viewer.s.root.translate_coords(viewer.window, x, y)
    return (t.x, t.y)


def wait_title(v, title, timeout=10):
    deadline = time.monotonic() + timeout
    while v.title() != title:
        if time.monotonic() > deadline:
            raise Failure(f"the window title is {v.title()!r}, not {title!r}")
        time.sleep(0.05)
    log(f"ok: the window title is {title!r}")


def case_drop(s):
    """Dropping an invalid file (XDND, as a file manager does) prints one error line and leaves
    the window running with its model; dropping a valid one opens it at the same orientation."""
    letter = s.model("letter_f.glb")
    v = Viewer(s, AXES, "--size", "512x512")  # HUD on: it shows the load error
    a0, a1 = (330, 220), (240, 330)
    v.drag(line(a0, a1))
    q = predict(IDENTITY, SIZE, a0, a1)
    before = s.check_prediction(v, AXES, q, SIZE, "axes after a drag")
    source = XdndSource(s)
    bad = DATA / "not_gltf.gltf"
    source.drop(v, bad)
    deadline = time.monotonic() + 10
    while not v.stderr and time.monotonic() < deadline:
        time.sleep(0.02)
    expected = re.compile(r"^quatview: error: .*not_gltf\.gltf: not a glTF file")
    if len(v.stderr) != 1 or not expected.match(v.stderr[0]):
        raise Failure("expected one line 'quatview: error: .../not_gltf.gltf: not a glTF file ...' on stderr")
    log(f"ok: one error line: {v.stderr[0]}")
    v.require_alive("after the invalid drop")
    wait_title(v, "quatview - quatview_axes.gltf")
    after_bad = v.screenshot("after_invalid_drop")
    s.compare(after_bad, before, True, "S after the invalid drop vs before it (the model stays)")
    source.drop(v, letter)
    wait_title(v, "quatview - letter_f.glb")
    after_good = v.screenshot("after_valid_drop")
    s.compare(after_good, before, False, "S after dropping letter_f.glb vs before (the model changed)")
    s.check_prediction(v, letter, q, SIZE, "letter_f.glb after the drop", screenshot=after_good)
    check_orientation(v.quit(), q, "drop session")
    if len(v.stderr) != 1:
        raise Failure("the valid drop wrote to stderr")


# --- bugs these cases found, fixed: each keeps them fixed -----------------------------------------

def case_quick_drag_press_position(s):
    """A quick drag (no pause between the press and the first move) on a busy window (HUD on,
    100k triangles, 1280x720): the rotation must still start where the button was pressed."""
    model = s.model("bench_100k.glb")
    size = (1280, 720)
    v = Viewer(s, model, "--size", "1280x720")
    press, release = (700, 400), (820, 460)
    chain = ["mousemove", "--window", v.wid, 600, 380, "sleep", "0.05"]  # hover: the HUD redraws
    for x, y in line(press, release, 4):
        chain += ["mousemove", "--window", v.wid, x, y]
        if (x, y) == press:
            chain += ["mousedown", "1"]
    chain += ["mouseup", "1"]
    s.xdotool(*chain)
    v.wait_idle()
    predicted = predict(IDENTITY, size, press, release)
    check_orientation(v.quit(), predicted, "quick drag")


def case_restore_redraw(s):
    """After the window is minimised and mapped again, it must show the model again (not stay
    blank until the next input event)."""
    model = s.model("letter_f.glb")
    v = minimised_viewer(s, model)
    ref = s.render(model, IDENTITY, SIZE, "identity")
    minimise(v)
    restore(v)
    time.sleep(0.5)
    shown = v.save_capture("on_screen_after_restore")
    s.compare(shown, ref, True, "the window's pixels after restoring vs render")
    v.quit()


def case_minimised_idle(s):
    """A minimised window with a redraw pending (a key arrived) must not spin the CPU."""
    model = s.model("letter_f.glb")
    v = minimised_viewer(s, model)
    minimise(v)
    s.xdotool("key", "--window", v.wid, "o")  # any live event asks for a redraw
    stat = Path(f"/proc/{v.proc.pid}/stat")

    def cpu():
        fields = stat.read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    time.sleep(0.2)
    c0, t0 = cpu(), time.monotonic()
    time.sleep(1.0)
    used = (cpu() - c0) / (time.monotonic() - t0)
    if used > 0.05:
        raise Failure(f"quatview used {used:.0%} of a core per second while minimised")
    log(f"ok: {used:.1%} of a core while minimised")
    restore(v)
    v.quit()


def write_recording(path, events, frames, window=(160, 120)):
    path.write_text(json.dumps({"quatview_events": 1, "window": list(window), "frames": frames, "events": events}))


def key_event(frame, key, action=1, mods=0):
    return {"frame": frame, "type": "key", "key": key, "action": action, "mods": mods}


KEY_K, KEY_S, MOD_SHIFT, MOD_CONTROL = 75, 83, 1, 2


def case_replay_many_keys(s):
    """4,000 K presses replayed (each adds a keyframe: it rebuilt every squad control and the HUD made a
    row per key every frame, quadratic: 24 s) and then Ctrl+S: the saved file has all 4,000 keys. The
    last event is at frame 2^53 (the most a recording may have): frames without events are not drawn
    again, so the replay ends at once instead of never."""
    rec = s.workdir / "keys.json"
    events = []
    for i in range(4000):  # two presses a frame: 2,000 frames, each drawn with the keys so far
        events += [key_event(i // 2, KEY_K), key_event(i // 2, KEY_K, 0)]
    events += [key_event(2000, KEY_S, 1, MOD_CONTROL), {"frame": 2 ** 53, "type": "scroll", "x": 0, "y": 0}]
    write_recording(rec, events, 2 ** 53)
    out = s.workdir / "run" / "last.png"
    r = Viewer(s, s.model("letter_f.glb"), "--replay", rec, "--screenshot", out, cwd=out.parent, wait=False)
    check_orientation(r.wait_exit(90), IDENTITY, "4,000 K presses")
    saved = json.loads((out.parent / "quatview_keyframes.json").read_text())
    if len(saved["keyframes"]) != 4000 or saved["keyframes"][-1]["time"] != 3999:
        raise Failure(f"Ctrl+S saved {len(saved['keyframes'])} keys, expected 4000 (last at 3999 s)")
    log("ok: the replay added 4,000 keys and Ctrl+S saved them all")


def waiting_for_input(pid):
    """How quatview's main thread waits for input (x86-64 /proc/PID/syscall): "forever" in poll() with
    no timeout (glfwWaitEvents), "timed" in ppoll() (glfwWaitEventsTimeout: a draft is shown), or None
    (drawing, or a wait stopped and continued, which shows as restart_syscall)."""
    try:
        fields = Path(f"/proc/{pid}/syscall").read_text().split()
    except OSError:
        return None
    if len(fields) < 4 or int(fields[2], 16) < 2:
        return None
    if fields[0] == "7" and int(fields[3], 16) & 0xFFFFFFFF == 0xFFFFFFFF:
        return "forever"
    return "timed" if fields[0] == "271" else None


BENCHMARK_LINE = re.compile(r"frames: (\d+), mean frame time: [\d.]+ ms, 99th percentile: [\d.]+ ms, max: [\d.]+ ms")
DRAFT_LINE = re.compile(r"draft frames: (\d+) \(1/2 size, 1 sample, (\d+) of (\d+) triangles\), mean [\d.]+ ms")


def drag_recording(path, moves, pause_after=None):
    """A left drag at 512x512 from (320, 170) towards (200, 360): press at frame 0, one move a frame,
    no release (the button is still held at the end). `pause_after=i`: no event in the frame after
    move i (the live session drew the full frame there: the pointer had stopped)."""
    events = [{"frame": 0, "type": "cursor", "x": 320, "y": 170},
              {"frame": 0, "type": "button", "x": 320, "y": 170, "button": 0, "action": 1, "mods": 0}]
    frame = 0
    for i, (x, y) in enumerate(line((320, 170), (200, 360), moves)[1:], start=1):
        frame += 2 if pause_after is not None and i == pause_after + 1 else 1
        events.append({"frame": frame, "type": "cursor", "x": x, "y": y})
    write_recording(path, events, frame + 1, SIZE)


def case_drag_draft(s):
    """While the pointer moves the view the window draws drafts (half size, one sample, scaled up), and
    the full frame, `render`'s own pixels, once the pointer stops (view_command.cpp: kSettleDelay).
    Live: quatview stopped (SIGSTOP) while it waits out the delay after a move (ppoll() with a timeout)
    shows a picture that differs from the render at its orientation; let go (SIGCONT) it draws the full
    frame with the button still held, which matches. S then is `render`'s PNG byte for byte (and not a
    render 1 degree off). Replayed: a drag that ends with the button held gives a --screenshot that is
    the same bytes as the render; --benchmark prints today's frame-time line and then how many frames
    were drafts: the 4 moves of the drag, in 6 frames (the press, 4 drafts, the full frame after); with
    a pause in the drag, 7 frames (the replay draws the full frame where the session did)."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "512x512", "--no-hud")
    v.move(320, 170)
    s.xdotool("mousedown", "1")
    v.wait_idle()
    caught = None
    for attempt, (x, y) in enumerate(line((320, 170), (200, 360), 40)[1:]):
        s.xdotool("mousemove", "--window", v.wid, x, y)
        deadline = time.monotonic() + 2
        while waiting_for_input(v.proc.pid) != "timed" and time.monotonic() < deadline and v.alive():
            time.sleep(0.001)
        os.kill(v.proc.pid, signal.SIGSTOP)
        try:
            if waiting_for_input(v.proc.pid) == "timed":  # stopped before the full frame: a draft is shown
                time.sleep(0.2)  # Xvfb finishes the swap it was sent
                caught = v.save_capture("draft_on_screen")
        finally:
            os.kill(v.proc.pid, signal.SIGCONT)
        if caught:
            log(f"ok: stopped quatview on a draft after move {attempt + 1}")
            break
        # Missed (the full frame came first): the next move. (No wait_idle here: a poll() stopped and
        # continued shows as restart_syscall until it returns.)
    if not caught:
        raise Failure("quatview never waited with a timeout after a move (no draft was ever shown)")
    v.wait_idle()  # the full frame, the button still held
    full = v.save_capture("full_on_screen")
    shot = v.screenshot("settled")
    s.xdotool("mouseup", "1")
    v.wait_idle()
    q = v.quit()
    ref = s.render(model, q, SIZE, "render_at_printed")
    s.compare(caught, ref, False, "the draft on screen vs render")
    s.compare(full, ref, True, "the window's pixels after the pointer stopped vs render")
    require_same(shot, ref, "S after the pointer stopped vs render")
    off = s.render(model, q, SIZE, "render_off", ["--axis-angle", OFF_TURN])
    require_different(s, shot, off, "S vs render 1 degree off")

    rec = s.workdir / "held_drag.json"
    drag_recording(rec, 4)
    out = s.workdir / "replay" / "held.png"
    r = Viewer(s, model, "--replay", rec, "--screenshot", out, cwd=out.parent, wait=False)
    q = r.wait_exit(60)
    s.images.append(out)
    require_same(out, s.render(model, q, SIZE, "render_replayed"),
                 "--screenshot of a drag replayed with the button held vs render")
    for rec_name, pause, frames in (("held_drag.json", None, 6), ("paused_drag.json", 2, 7)):
        rec = s.workdir / rec_name
        drag_recording(rec, 4, pause)
        r = Viewer(s, model, "--replay", rec, "--benchmark", "--no-hud", wait=False)
        r.wait_exit(60)
        out_lines = [l for l in r.stdout if not l.startswith("orientation:")]
        if len(out_lines) != 2 or not BENCHMARK_LINE.fullmatch(out_lines[0]) or not DRAFT_LINE.fullmatch(out_lines[1]):
            raise Failure(f"--benchmark of {rec_name} printed {out_lines}")
        drafts = DRAFT_LINE.fullmatch(out_lines[1])
        got = (int(BENCHMARK_LINE.fullmatch(out_lines[0]).group(1)), int(drafts.group(1)))
        if got != (frames, 4):
            raise Failure(f"--benchmark of {rec_name}: {got[0]} frames, {got[1]} drafts; expected {frames} and 4")
        if drafts.group(2) != drafts.group(3) or drafts.group(3) != "36":  # the letter F: drawn whole
            raise Failure(f"--benchmark of {rec_name}: a draft of the 36-triangle letter F drew {drafts.group(2)} "
                          f"of {drafts.group(3)} triangles (a scene within the draft budget is drawn whole)")
        log(f"ok: {rec_name} replayed in {frames} frames, 4 of them drafts: {out_lines}")


def message_line(line):
    """A message as quatview prints it: at most 300 characters, the middle elided (core/error.h)."""
    if len(line) <= 300:
        return line
    head = 297 * 2 // 3
    return line[:head] + "..." + line[len(line) - (297 - head):]


def case_write_failures(s):
    """Outputs that cannot be written keep the previous file, and only --record (written at exit) ends
    the viewer: Ctrl+S into a file whose temporary cannot be made (a 250-byte name: the temporary's name
    would pass 255) prints the error and the viewer goes on; a FIFO and a missing file dropped on the
    window print their error (the FIFO is never opened, so nothing blocks) and the model stays; at the
    end --record fails the same way: exit 3, the old recording as it was."""
    work = s.workdir / "run"
    work.mkdir()
    keys = work / ("k" * 245 + ".json")
    keys_before = '{"keyframes": [{"time": 0, "orientation": [1, 0, 0, 0]}]}'
    keys.write_text(keys_before)
    record = work / ("r" * 245 + ".json")
    record.write_text("previous")
    os.mkfifo(work / "fifo.gltf")
    rec = work / "session.json"
    write_recording(rec, [key_event(0, KEY_K), key_event(1, KEY_S, 1, MOD_CONTROL),
                          {"frame": 2, "type": "drop", "paths": ["fifo.gltf"]},
                          {"frame": 3, "type": "drop", "paths": ["missing.glb"]},
                          key_event(4, KEY_K), key_event(5, KEY_S, 1, MOD_CONTROL)], 6)
    out = work / "last.png"
    r = Viewer(s, s.model("letter_f.glb"), "--replay", rec, "--screenshot", out, "--keyframes", keys.name,
               "--record", record.name, cwd=work, wait=False)
    try:
        rc = r.proc.wait(60)
    except subprocess.TimeoutExpired:
        raise Failure("quatview did not exit within 60 s (a dropped FIFO blocking?)")
    r.wait_readers()
    errors = [l for l in r.stderr if l.startswith("quatview: error: ")]
    too_long = ": cannot write: File name too long"
    expected = [keys.name + too_long, "fifo.gltf: cannot open: a FIFO",
                "missing.glb: cannot open: No such file or directory", keys.name + too_long, record.name + too_long]
    expected = [message_line("quatview: error: " + e) for e in expected]
    if rc != 3 or errors != expected:
        raise Failure(f"exit {rc}, errors {errors}; expected exit 3 and {expected}")
    if not out.exists():
        raise Failure("the viewer did not go on to the end of the replay (no --screenshot)")
    if keys.read_text() != keys_before or record.read_text() != "previous":
        raise Failure("a failed write changed the previous file")
    leftovers = [p.name for p in work.iterdir() if p.name.startswith(".")]
    if leftovers:
        raise Failure(f"temporaries left behind: {leftovers}")
    log("ok: every failed write kept the previous file, the viewer went on, --record's failure is exit 3")


def hud_type(v, x, y, text):
    """Click the HUD field at (x, y), select all of it and type `text`, then Enter."""
    v.move(x, y)
    v.s.xdotool("click", "1")
    v.wait_idle()
    # ImGui 1.86 (Debian's) reads a key as held or not at each frame's start: a press and release that
    # both arrive before the next frame are lost. A person's key stays down for a frame or more; so
    # here: down, a drawn frame, up. (Text characters are queued and need no such care.)
    def press(keys):
        v.s.xdotool("keydown", "--window", v.wid, keys)
        v.wait_idle()
        v.s.xdotool("keyup", "--window", v.wid, keys)
        v.wait_idle()
    press("ctrl+a")
    v.s.xdotool("type", "--window", v.wid, text)
    v.wait_idle()
    press("Return")


# The HUD's typed fields (ImGui's default style, panel at (10, 10), opened): the first and last of the
# four "axis, deg" numbers, below the title, nine lines of text (the frame times have their own) and
# two separators.
HUD_AXIS_X, HUD_ANGLE, HUD_AXIS_ROW = (52, 231), (269, 231), 231
HUD_OPEN = (20, 19)  # the main panel's collapse arrow


def open_hud(v):
    """Open the main panel: in a window with no room for it beside the model it opens collapsed."""
    v.move(*HUD_OPEN)
    v.s.xdotool("click", "1")
    v.wait_idle()


def case_hud_overlong_number(s):
    """An overlong number typed in the HUD's axis field (ImGui reads it as infinity) used to end the
    viewer (rotationFromAxisAngle threw; exit 3); now the HUD shows why and the viewer goes on: the
    angle field then still turns the model (90 degrees about the axis shown, so the clicks did reach
    the fields)."""
    v = Viewer(s, s.model("letter_f.glb"), "--size", "512x512")
    open_hud(v)
    hud_type(v, *HUD_AXIS_X, "1" + "9" * 60)
    v.require_alive("after an overlong number in the axis field")
    # The draft is not applied and stays, to be mended; a click on the model drops it (the fields show
    # the model's axis again) and the angle field then starts a new draft.
    v.move(400, 450)
    v.s.xdotool("click", "1")
    v.wait_idle()
    hud_type(v, *HUD_ANGLE, "90")
    # Leave the field as a user does, by clicking the model (a click without motion turns nothing):
    # while a HUD field holds the keyboard, Q is a letter typed into it, not quit.
    v.move(400, 450)
    v.s.xdotool("click", "1")
    v.wait_idle()
    q = v.quit()
    angle = 2 * math.degrees(math.acos(min(1.0, abs(q[0]))))
    if abs(angle - 90) > 0.01:
        raise Failure(f"the typed angle did not apply: the orientation {wxyz(q)} is {angle:.3f} degrees")
    log("ok: the viewer went on, and a typed angle of 90 degrees applied")


# --- the file's animation and the light (issues 9 and 10) ------------------------------------------

ANIM_SIZE = (256, 256)
# Tilted towards the viewer, so the slab's turn about +Y shows its top; the same flags for view and render.
ANIM_LOOK = ("--axis-angle", "1,0,0,30", "--environment", "none")


def animated_model(s):
    """tests/window/make_animated.py's model (numpy: this interpreter's, else Debian's python3)."""
    path = s.workdir / "animated.gltf"
    script = Path(__file__).resolve().parent / "make_animated.py"
    python = sys.executable
    if subprocess.run([python, "-c", "import numpy"], capture_output=True).returncode != 0:
        python = "/usr/bin/python3"
    s.run([python, script, path])
    return path


def wait_drawn_busy(v, timeout=15):
    """Until the window shows more than one colour. While an animation plays the viewer never waits
    for input (every frame is drawn), so this waits for pixels only, not for idleness."""
    deadline = time.monotonic() + timeout
    while True:
        _, _, rgba = v.capture()
        if len({rgba[i:i + 4] for i in range(0, len(rgba), 4 * 7)}) > 1:
            break
        if not v.alive() or time.monotonic() > deadline:
            raise Failure("the window stayed blank")
        time.sleep(0.05)
    log("ok: the window has drawn")


def same_bytes(a, b):
    return Path(a).read_bytes() == Path(b).read_bytes()


def require_same(a, b, what):
    if not same_bytes(a, b):
        raise Failure(f"{what}: {a} and {b} differ")
    log(f"ok: {what}: {Path(a).name} and {Path(b).name} are the same bytes")


def require_different(s, a, b, what):
    if same_bytes(a, b):
        raise Failure(f"{what}: {a} and {b} are the same bytes")
    s.compare(Path(a), Path(b), False, what)


def printed_animation(v):
    """The `animation: N, time: T s, playing|paused` line quatview prints at exit."""
    found = [l for l in v.stdout if l.startswith("animation:")]
    m = re.fullmatch(r"animation: (-?\d+), time: (\S+) s, (playing|paused)", found[0]) if len(found) == 1 else None
    if not m:
        raise Failure(f"expected one 'animation: N, time: T s, ...' line, got {found}")
    return int(m.group(1)), float(m.group(2)), m.group(3)


def replay_screenshots(s, model, rec, flags, count, stem):
    """Replays `rec` in a fresh folder: the S presses in it save quatview_screenshot_0001... again."""
    work = s.workdir / stem
    out = work / "last.png"
    r = Viewer(s, model, *flags, "--replay", rec, "--screenshot", out, cwd=work, wait=False)
    r.wait_exit(60)
    shots = [work / f"quatview_screenshot_{i:04d}.png" for i in range(1, count + 1)]
    missing = [p.name for p in shots if not p.exists()]
    if missing or (work / f"quatview_screenshot_{count + 1:04d}.png").exists():
        raise Failure(f"the replay saved other screenshots than the {count} recorded (missing {missing})")
    s.images += shots + [out]
    return shots, out


def case_animation_playback(s):
    """Issue 10, proof 5: the file's first animation plays on open (two screenshots a moment apart
    differ), P pauses it (two screenshots a moment apart are the same bytes), Right scrubs it 0.1 s on
    (the picture changes); the paused picture is `quatview render --animation 0 --time T` at the time
    the viewer printed, and not the one 0.05 s later (so the comparison can fail); a replay of the
    recording saves every screenshot again, byte for byte (and with its ticks 2% longer, not)."""
    model = animated_model(s)
    rec = s.workdir / "playback.json"
    flags = ["--size", f"{ANIM_SIZE[0]}x{ANIM_SIZE[1]}", "--no-hud", *ANIM_LOOK]
    size = f"{ANIM_SIZE[0]}x{ANIM_SIZE[1]}"
    # The first frame is the animation's start (no time has passed yet): `view --screenshot` is
    # `render --animation 0`, byte for byte.
    first = s.name("first_frame.png")
    Viewer(s, model, *flags, "--screenshot", first, wait=False).wait_exit()
    start = s.name("render_start.png")
    s.run([s.quatview, "render", model, "--size", size, *ANIM_LOOK, "--animation", "0", "-o", start])
    s.images += [first, start]
    require_same(first, start, "view --screenshot vs render --animation 0")
    v = Viewer(s, model, *flags, "--record", rec, wait=False)
    v.find_window()
    wait_drawn_busy(v)
    playing_a = v.screenshot("playing_a", idle=False)
    time.sleep(0.3)
    playing_b = v.screenshot("playing_b", idle=False)
    require_different(s, playing_a, playing_b, "playing on open: screenshots 0.3 s apart")
    v.s.xdotool("key", "--window", v.wid, "p")
    v.wait_idle()  # paused, the viewer waits for input again: no Tick events
    paused_a = v.screenshot("paused_a")
    time.sleep(0.3)
    paused_b = v.screenshot("paused_b")
    require_same(paused_a, paused_b, "paused: screenshots 0.3 s apart")
    v.s.xdotool("key", "--window", v.wid, "Right")
    v.wait_idle()
    scrubbed = v.screenshot("scrubbed")
    require_different(s, paused_b, scrubbed, "Right: 0.1 s on")
    v.quit()
    index, t, state = printed_animation(v)
    if index != 0 or state != "paused" or not 0.1 < t < 2.0:
        raise Failure(f"quatview printed animation {index}, time {t}, {state}: expected 0, paused, within the turn")
    at = s.name(f"render_at_{t:.6f}.png")
    s.run([s.quatview, "render", model, "--size", size, *ANIM_LOOK, "--animation", "0", "--time", repr(t), "-o", at])
    later = s.name(f"render_at_{t + 0.05:.6f}.png")
    s.run([s.quatview, "render", model, "--size", size, *ANIM_LOOK, "--animation", "0", "--time", repr(t + 0.05),
           "-o", later])
    s.images += [at, later]
    s.compare(scrubbed, at, True, f"scrubbed window vs render --animation 0 --time {t!r}")
    s.compare(scrubbed, later, False, f"scrubbed window vs render 0.05 s later")
    shots, last = replay_screenshots(s, model, rec, flags, 5, "replay")
    for live, again in zip([playing_a, playing_b, paused_a, paused_b, scrubbed], shots):
        require_same(live, again, "replay")
    require_same(scrubbed, last, "replay's --screenshot")
    # The check can fail: the same recording with every tick 2% longer ends elsewhere.
    recording = json.loads(rec.read_text())
    for e in recording["events"]:
        if e["type"] == "tick":
            e["seconds"] *= 1.02
    slower = s.workdir / "playback_ticks_changed.json"
    slower.write_text(json.dumps(recording))
    shots, last = replay_screenshots(s, model, slower, flags, 5, "replay_ticks_changed")
    require_different(s, shots[1], playing_b, "a replay with ticks 2% longer")
    require_different(s, last, scrubbed, "a replay with ticks 2% longer, its last frame")


def case_animation_keys(s):
    """N, C, Shift+G and the light's keys, replayed from a recording: N moves on to the second animation
    ("bob": the slab rises), C looks through the file's first camera, Shift+G shows the second scene (a green
    cube), B, E, T, ] and M change the picture as `quatview render` with --background environment,
    --environment none, --tonemap, --exposure and --shading say; each check also against a picture it
    must not match."""
    model = animated_model(s)
    size = f"{ANIM_SIZE[0]}x{ANIM_SIZE[1]}"
    KEY = {"B": 66, "E": 69, "T": 84, "RIGHT_BRACKET": 93, "M": 77, "N": 78, "P": 80, "C": 67, "G": 71, "RIGHT": 262}
    events, frame = [], 0

    def press(*names):
        nonlocal frame
        for name in names:
            shifted = name.startswith("Shift+")  # G alone is the ground grid; Shift+G the next scene
            key = name[len("Shift+"):] if shifted else name
            events.append(key_event(frame, KEY_S if key == "S" else KEY[key], mods=MOD_SHIFT if shifted else 0))
            frame += 1

    # At rest (P pauses the first animation at its start, t = 0), with the image light of the studio:
    # B shows it behind the model, and back; E turns it off; T: aces; ]: +0.5 EV; M: base-color; N:
    # "bob" (playing: paused by P at its start, then Right 0.1 s on); C: the front camera; Shift+G: the
    # second scene.
    press("P", "S", "B", "S", "B", "E", "S", "T", "S", "RIGHT_BRACKET", "S", "M", "S", "M", "M", "M", "M", "M", "M", "M", "M", "M",
          "N", "P", "RIGHT", "S", "C", "S", "Shift+G", "S")
    rec = s.workdir / "keys.json"
    write_recording(rec, events, frame, window=ANIM_SIZE)
    shots, _ = replay_screenshots(s, model, rec, ["--axis-angle", "1,0,0,30"], 9, "replay")
    rest, backdrop, no_ibl, aces, brighter, base_color, bob, camera, cube = shots

    def render(stem, *flags):
        out = s.name(stem + ".png")
        s.run([s.quatview, "render", model, "--size", size, "--axis-angle", "1,0,0,30", *flags, "-o", out])
        s.images.append(out)
        return out

    posed = ("--animation", "0", "--time", "0")
    s.compare(rest, render("studio", *posed), True, "the studio's light vs render")
    s.compare(backdrop, render("backdrop", "--background", "environment", *posed), True,
              "B vs render --background environment")
    s.compare(backdrop, rest, False, "B: the environment behind vs the colour")
    require_different(s, rest, no_ibl, "E: the image light off")
    s.compare(no_ibl, render("no_ibl", "--environment", "none", *posed), True, "E vs render --environment none")
    s.compare(aces, render("aces", "--environment", "none", "--tonemap", "aces", *posed), True,
              "T vs render --tonemap aces")
    s.compare(aces, no_ibl, False, "T: aces vs pbr-neutral")
    s.compare(brighter, render("brighter", "--environment", "none", "--tonemap", "aces", "--exposure", "0.5", *posed),
              True, "] vs render --exposure 0.5")
    s.compare(brighter, aces, False, "]: +0.5 EV vs 0 EV")
    s.compare(base_color, render("base_color", "--environment", "none", "--tonemap", "aces", "--exposure", "0.5",
                                 "--shading", "base-color", *posed), True, "M vs render --shading base-color")
    s.compare(base_color, brighter, False, "M: base-color vs lit")
    # Ten M presses in all: base-color, eight more debug views, lit again.
    look = ("--environment", "none", "--tonemap", "aces", "--exposure", "0.5")
    s.compare(bob, render("bob", *look, "--animation", "1", "--time", "0.1"), True, "N, P, Right vs render bob at 0.1 s")
    s.compare(bob, render("turn", *look, "--animation", "0", "--time", "0.1"), False, "N: bob vs turn")
    s.compare(camera, render("camera", *look, "--animation", "1", "--time", "0.1", "--camera", "0"), True,
              "C vs render --camera 0")
    s.compare(camera, bob, False, "C: the file's camera vs the framing one")
    require_different(s, camera, cube, "Shift+G: the second scene")
    s.compare(cube, render("cube", *look, "--scene", "1"), True, "Shift+G vs render --scene 1")


# The HUD's Animation section (ImGui's default style, panel at (10, 10) and opened, a file with animations): the
# time slider's row, from its left to its right end.
HUD_TIME_ROW, HUD_TIME_LEFT, HUD_TIME_RIGHT = 318, 20, 224


def case_hud_animation(s):
    """The HUD's time slider scrubs: after P, a click three quarters along it pauses the animation near
    1.5 s of its 2 s; the screenshot is `quatview render --animation 0 --time T` at the time printed
    (and not 0.05 s later); the click was recorded as a Control event with that time, so a replay of
    the session (the HUD's own input is not replayed, only its events) saves the same bytes."""
    model = animated_model(s)
    rec = s.workdir / "hud.json"
    size = (640, 640)
    flags = ["--size", f"{size[0]}x{size[1]}", *ANIM_LOOK]
    v = Viewer(s, model, *flags, "--record", rec, wait=False)
    v.find_window()
    wait_drawn_busy(v)
    v.s.xdotool("key", "--window", v.wid, "p")
    v.wait_idle()
    open_hud(v)
    x = HUD_TIME_LEFT + 0.75 * (HUD_TIME_RIGHT - HUD_TIME_LEFT)
    v.move(x, HUD_TIME_ROW)
    v.s.xdotool("click", "1")
    v.wait_idle()
    v.move(600, 600)  # off the HUD
    shot = v.screenshot("scrubbed_by_the_hud")
    v.quit()
    index, t, state = printed_animation(v)
    if index != 0 or state != "paused" or not 1.3 < t < 1.7:
        raise Failure(f"quatview printed animation {index}, time {t}, {state}: expected 0, paused, near 1.5 s")
    scrubs = [e for e in json.loads(rec.read_text())["events"]
              if e["type"] == "control" and e["control"] == "animation-time"]
    if not scrubs or scrubs[-1]["values"] != [t]:
        raise Failure(f"the recording's animation-time events {scrubs} do not end at the time printed, {t!r}")
    log(f"ok: the click scrubbed to {t!r} s, recorded as {len(scrubs)} animation-time event(s)")
    at, later = s.name("render_at.png"), s.name("render_later.png")
    for out, time_ in ((at, t), (later, t + 0.05)):
        s.run([s.quatview, "render", model, "--size", f"{size[0]}x{size[1]}", *ANIM_LOOK, "--animation", "0",
               "--time", repr(time_), "-o", out])
        s.images.append(out)
    s.compare(shot, at, True, f"HUD scrub vs render --time {t!r}")
    s.compare(shot, later, False, "HUD scrub vs render 0.05 s later")
    shots, last = replay_screenshots(s, model, rec, flags, 1, "replay")
    require_same(shot, shots[0], "replay of the HUD scrub")
    require_same(shot, last, "replay's --screenshot")


# --- the viewer at first sight (issue 12, item 6) -------------------------------------------------

KEY_Y, KEY_PAGE_DOWN, KEY_PAGE_UP = 89, 267, 266


def hud_layouts(v):
    """Every `hud-layout: display WxH; NAME X Y W H open|collapsed; ...; gizmo CX CY R` line printed so far,
    as dicts: {"display": (w, h), "panels": {name: (x, y, w, h, collapsed)}, "gizmo": (cx, cy, length, extent) or None}."""
    layouts = []
    for l in v.stdout:
        if not l.startswith("hud-layout: "):
            continue
        parts = l[len("hud-layout: "):].split("; ")
        w, h = (int(n) for n in parts[0].split()[1].split("x"))
        layout = {"display": (w, h), "panels": {}, "gizmo": None, "line": l}
        for part in parts[1:]:
            f = part.split()
            if f[0] == "gizmo":
                layout["gizmo"] = tuple(float(n) for n in f[1:5])
            else:
                layout["panels"][f[0]] = (*(float(n) for n in f[1:5]), f[5] == "collapsed")
        layouts.append(layout)
    if not layouts:
        raise Failure("quatview printed no hud-layout line")
    return layouts


def rect_inside(rect, display):
    x, y, w, h = rect[:4]
    return x >= 0 and y >= 0 and x + w <= display[0] and y + h <= display[1]


def rect_covers_disc(rect, display):
    """Whether the rectangle reaches into the disc the model is framed in (centre, radius min(w, h) / 2)."""
    cx, cy, r = display[0] / 2, display[1] / 2, min(display) / 2
    x, y, w, h = rect[:4]
    nx, ny = min(max(cx, x), x + w), min(max(cy, y), y + h)
    return math.hypot(nx - cx, ny - cy) < r


def pixel(rgba, width, x, y):
    i = (y * width + x) * 4
    return rgba[i], rgba[i + 1], rgba[i + 2]


def read_png_rgb(path):
    """An 8-bit RGB or RGBA PNG (what quatview writes), as (width, height, RGBA bytes)."""
    data = Path(path).read_bytes()
    pos, chunks = 8, {}
    idat = b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IDAT":
            idat += body
        else:
            chunks[kind] = body
        pos += 12 + n
    w, h, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][:10])
    if depth != 8 or colour not in (2, 6):
        raise Failure(f"{path}: expected 8-bit RGB or RGBA")
    channels = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), w * channels
    out, prev = bytearray(), bytearray(stride)
    for y in range(h):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        for x in range(w):
            out += line[x * channels:x * channels + 3] + b"\xff"
    return w, h, bytes(out)


def differing_fraction(a, b, width, rect, levels=24):
    """The share of the rectangle's pixels in which images a and b (RGBA bytes, `width` wide) differ by more
    than `levels` in some channel."""
    x0, y0, w, h = (int(round(c)) for c in rect[:4])
    differ = total = 0
    for y in range(y0, y0 + h):
        for x in range(x0, x0 + w):
            total += 1
            if max(abs(p - q) for p, q in zip(pixel(a, width, x, y), pixel(b, width, x, y))) > levels:
                differ += 1
    return differ / max(1, total)


def case_hud_first_frame(s):
    """The HUD is on the very first frame (it used to appear only after the first mouse move): with no
    input at all, the window on the screen shows the panel where --hud-layout says it is (most of its
    pixels differ from `quatview render`'s), and with --no-hud the same region is render's picture (so
    the check can fail)."""
    model = s.model("letter_f.glb")
    size = (1280, 720)
    ref = s.render(model, IDENTITY, size, "render")
    _, _, expected = read_png_rgb(ref)
    v = Viewer(s, model, "--size", f"{size[0]}x{size[1]}", "--hud-layout")
    layout = hud_layouts(v)[0]
    shot = v.save_capture("first_frame_with_hud")
    w, _, shown = read_png_rgb(shot)
    panel = layout["panels"].get("quatview")
    if not panel or panel[4] or panel[3] < 200:
        raise Failure(f"the first frame's layout has no open HUD panel: {layout['line']}")
    share = differing_fraction(shown, expected, w, panel)
    if share < 0.5:
        raise Failure(f"the first frame shows no HUD: only {share:.1%} of the panel's rectangle differs from render")
    log(f"ok: the first frame shows the HUD panel ({share:.0%} of its rectangle differs from render)")
    v.quit()
    bare = Viewer(s, model, "--size", f"{size[0]}x{size[1]}", "--no-hud")
    _, _, bare_rgba = read_png_rgb(bare.save_capture("first_frame_no_hud"))
    share = differing_fraction(bare_rgba, expected, w, panel)
    if share > 0.01:
        raise Failure(f"--no-hud: {share:.1%} of the panel's rectangle differs from render (the check cannot fail)")
    log(f"ok: with --no-hud the same rectangle is render's picture ({share:.2%} differs)")
    bare.quit()


def keys_recording(path, size, presses, extra=()):
    """`presses` K presses, one a frame, then `extra` events (frame numbers after the presses)."""
    events = []
    for i in range(presses):
        events += [key_event(i, KEY_K), key_event(i, KEY_K, 0)]
    events += [dict(e, frame=presses + e["frame"]) for e in extra]
    write_recording(path, events, presses + (max((e["frame"] for e in extra), default=0) + 1), size)


def check_layouts(layouts, keep_off_disc):
    """Every panel and the gizmo inside the window in every layout; off the framed disc where `keep_off_disc(display)`."""
    for layout in layouts:
        display = layout["display"]
        things = list(layout["panels"].items())
        if layout["gizmo"]:
            cx, cy, _, extent = layout["gizmo"]
            things.append(("gizmo", (cx - extent, cy - extent, 2 * extent, 2 * extent)))
        for name, rect in things:
            if not rect_inside(rect, display):
                raise Failure(f"{name} is outside the {display[0]}x{display[1]} window: {layout['line']}")
            if keep_off_disc(display) and rect_covers_disc(rect, display):
                raise Failure(f"{name} covers the model's framed disc: {layout['line']}")
    log(f"ok: {len(layouts)} layouts, every panel inside the window")


def case_hud_layout(s):
    """30 keyframes added by replayed K presses: at 800x600 every panel (collapsed: no room beside the
    model) and the gizmo stay inside the window and off the disc the model is framed in, and the window's
    pixels in that disc are the screenshot's (S: no HUD); at 1280x720 the panels are open in the strips
    beside the disc, the keyframe list scrolls (the panel does not grow off the window as it did), and
    after a resize to 640x360 every panel is still inside."""
    model = s.model("letter_f.glb")
    # 800x600: collapsed panels, nothing over the model.
    rec = s.workdir / "keys_800.json"
    keys_recording(rec, (800, 600), 30)
    v = Viewer(s, model, "--replay", rec, "--hud-layout", cwd=s.workdir / "run800")
    shot = v.screenshot("800x600_screenshot")
    shown = v.save_capture("800x600_on_screen")
    layouts = hud_layouts(v)
    v.quit()
    check_layouts(layouts, lambda display: True)
    last = layouts[-1]
    if "keyframes" not in last["panels"] or not last["panels"]["quatview"][4]:
        raise Failure(f"expected the keyframes panel and a collapsed main panel at 800x600: {last['line']}")
    w, h, on_screen = read_png_rgb(shown)
    _, _, saved = read_png_rgb(shot)
    r = min(w, h) / 2
    inside = [(x, y) for y in range(0, h, 3) for x in range(0, w, 3) if math.hypot(x - w / 2, y - h / 2) < r]
    bad = sum(1 for x, y in inside
              if max(abs(p - q) for p, q in zip(pixel(on_screen, w, x, y), pixel(saved, w, x, y))) > 24)
    if bad > len(inside) * 0.001:
        raise Failure(f"800x600: {bad} of {len(inside)} pixels in the framed disc differ from the screenshot (HUD over the model)")
    log(f"ok: 800x600: the framed disc on the screen is the screenshot's picture ({bad} of {len(inside)} pixels differ)")
    # Twin: outside the disc the HUD is on the screen (so the comparison sees it where it is).
    panel = last["panels"]["keyframes"]
    if differing_fraction(on_screen, saved, w, panel, levels=10) < 0.3:
        raise Failure("the keyframes panel is not on the screen where --hud-layout puts it (the check cannot fail)")
    # 1280x720: open panels in the strips; then a resize.
    rec = s.workdir / "keys_1280.json"
    keys_recording(rec, (1280, 720), 30, [{"frame": 0, "type": "resize", "width": 640, "height": 360}])
    v = Viewer(s, model, "--replay", rec, "--hud-layout", cwd=s.workdir / "run1280")
    layouts = hud_layouts(v)
    v.quit()
    wide = [l for l in layouts if l["display"] == (1280, 720)]
    check_layouts(layouts, lambda display: display == (1280, 720))
    keys = wide[-1]["panels"].get("keyframes")
    if not keys or keys[4] or wide[-1]["panels"]["quatview"][4]:
        raise Failure(f"expected both panels open at 1280x720: {wide[-1]['line']}")
    if not any(l["display"] == (640, 360) for l in layouts):
        raise Failure("no layout at 640x360 after the resize")
    log(f"ok: 1280x720: panels open beside the disc, the keyframes panel {keys[2]:.0f}x{keys[3]:.0f} after 30 keys")


def text_rows(rgba, width, rect):
    """The runs of rows (heights) within the rectangle that hold text pixels (all channels > 200: ImGui's
    white text; the panel's background and the model behind it are darker)."""
    x0, y0, w, h = (int(round(c)) for c in rect[:4])
    runs, run = [], 0
    for y in range(y0, y0 + h):
        has = any(min(pixel(rgba, width, x, y)) > 200 for x in range(x0, x0 + w))
        if has:
            run += 1
        elif run:
            runs.append(run)
            run = 0
    if run:
        runs.append(run)
    return runs


def case_hud_scale(s):
    """--hud-scale 2 draws the HUD's text twice as tall (the runs of pixel rows that hold text in the main
    panel: the title, the model's name, the triangle count) and the gizmo twice as large as --hud-scale 1;
    without the flag (Xvfb's content scale is 1) the rows are those of --hud-scale 1, so the ratio check
    can fail."""
    model = s.model("letter_f.glb")
    size = "1900x700"  # the strips beside the disc hold the panel at scale 2 (20 font sizes: 520 px)
    measured = {}
    for name, flags in (("1", ["--hud-scale", "1"]), ("2", ["--hud-scale", "2"]), ("default", [])):
        v = Viewer(s, model, "--size", size, "--hud-layout", *flags)
        layout = hud_layouts(v)[-1]
        w, _, rgba = read_png_rgb(v.save_capture(f"scale_{name}"))
        v.quit()
        panel = layout["panels"]["quatview"]
        if panel[4]:
            raise Failure(f"--hud-scale {name}: the panel is collapsed: {layout['line']}")
        runs = text_rows(rgba, w, panel)[:3]
        if len(runs) < 3:
            raise Failure(f"--hud-scale {name}: fewer than three rows of text in the panel: {runs}")
        measured[name] = (runs, layout["gizmo"])
        log(f"ok: scale {name}: text rows {runs} px, gizmo axes {layout['gizmo'][2]:.0f} px")
    one, two = measured["1"], measured["2"]
    ratios = [b / a for a, b in zip(one[0], two[0])] + [two[1][2] / one[1][2]]
    if not all(1.75 <= r <= 2.25 for r in ratios):
        raise Failure(f"--hud-scale 2 vs 1: ratios {ratios}, expected about 2")
    if measured["default"][0] != one[0]:
        raise Failure(f"the default (content scale 1) rows {measured['default'][0]} differ from --hud-scale 1's {one[0]}")
    log(f"ok: --hud-scale 2 vs 1: text rows and gizmo {', '.join(f'{r:.2f}' for r in ratios)} times; default = 1")


GIZMO_COLOURS = {0: lambda r, g, b: r > 150 and g < 120 and b < 120,
                 1: lambda r, g, b: g > 150 and r < 120 and b < 120,
                 2: lambda r, g, b: b > 180 and r < 130 and g < 170}


def rotate(q, v):
    p = qmul(qmul(q, (0.0,) + tuple(v)), (q[0], -q[1], -q[2], -q[3]))
    return p[1:]


def gizmo_mismatches(rgba, width, gizmo, q):
    """Where the gizmo does not show the axes of orientation q: for each axis whose turned direction shows
    (projected length over 0.35), the pixels around 70% along it must be the axis's colour."""
    cx, cy, radius, _ = gizmo
    wrong = []
    for axis in range(3):
        d = rotate(q, AXIS["xyz"[axis]])
        if math.hypot(d[0], d[1]) < 0.35:
            continue
        px, py = cx + 0.7 * radius * d[0], cy - 0.7 * radius * d[1]
        near = [pixel(rgba, width, int(px) + dx, int(py) + dy) for dx in range(-2, 3) for dy in range(-2, 3)]
        if not any(GIZMO_COLOURS[axis](*p) for p in near):
            wrong.append(f"{'XYZ'[axis]} at ({px:.0f}, {py:.0f}): {near[12]}")
    return wrong


def case_gizmo(s):
    """The axes gizmo turns with the model: at rest X (red) points right and Y (green) up; after a replayed
    drag of 90 degrees about the view's y axis (Y held), Z (blue) points right and Y up, as the rotation
    computed here says; each picture fails the other's rotation (the check can fail). The screenshot (S)
    is still `quatview render`'s picture (no gizmo in it)."""
    model = s.model("letter_f.glb")
    size = (600, 600)
    v = Viewer(s, model, "--size", f"{size[0]}x{size[1]}", "--hud-layout")
    gizmo = hud_layouts(v)[-1]["gizmo"]
    w, _, at_rest = read_png_rgb(v.save_capture("gizmo_at_rest"))
    v.quit()
    centre = (300, 300)
    release = (300 + round(300 * math.sin(math.radians(45))), 300)
    turned = predict(IDENTITY, size, centre, release, "y")
    if abs(angle_between(turned, IDENTITY) - 90) > 0.2:
        raise Failure(f"test error: the drag turns {angle_between(turned, IDENTITY):.2f} degrees")
    events = [{"frame": 0, "type": "cursor", "x": centre[0], "y": centre[1]}, key_event(0, KEY_Y),
              {"frame": 1, "type": "button", "x": centre[0], "y": centre[1], "button": 0, "action": 1, "mods": 0},
              {"frame": 2, "type": "cursor", "x": release[0], "y": release[1]},
              {"frame": 3, "type": "button", "x": release[0], "y": release[1], "button": 0, "action": 0, "mods": 0},
              key_event(4, KEY_Y, 0)]
    rec = s.workdir / "drag_about_y.json"
    write_recording(rec, events, 5, size)
    r = Viewer(s, model, "--replay", rec, "--hud-layout", cwd=s.workdir / "replay")
    gizmo_after = hud_layouts(r)[-1]["gizmo"]
    _, _, after = read_png_rgb(r.save_capture("gizmo_after_drag"))
    shot = r.screenshot("after_drag")
    check_orientation(r.quit(), turned, "the drag about y")
    s.check_prediction(None, model, turned, size, "after the drag about y", screenshot=shot)
    for name, rgba, g, q, other in (("at rest", at_rest, gizmo, IDENTITY, turned),
                                    ("after the drag", after, gizmo_after, turned, IDENTITY)):
        wrong = gizmo_mismatches(rgba, w, g, q)
        if wrong:
            raise Failure(f"the gizmo {name} does not show the axes of {wxyz(q)}: {wrong}")
        if not gizmo_mismatches(rgba, w, g, other):
            raise Failure(f"the gizmo {name} also fits {wxyz(other)}: the check cannot fail")
        log(f"ok: the gizmo {name} shows the axes of {wxyz(q)}, and not those of {wxyz(other)}")


def gltf_square(rgb, glb=False):
    """A unit square (two triangles, +Z facing) of base colour `rgb`, as .gltf text or .glb bytes."""
    positions = struct.pack("<12f", -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0)
    normals = struct.pack("<12f", *(0, 0, 1) * 4)
    indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    data = positions + normals + indices
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
           "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [*rgb, 1], "metallicFactor": 0}}],
           "buffers": [{"byteLength": len(data)}],
           "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                           {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                          "min": [-1, -1, 0], "max": [1, 1, 0]},
                         {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                         {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]}
    if not glb:
        import base64
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
        return json.dumps(doc)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(data), b"BIN\0") + data
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def case_model_folder(s):
    """Page Down / Page Up step through the .gltf/.glb files of the model's folder in name order: from
    a.gltf (red), Page Down reaches b.gltf (broken: its one-line error, the viewer stays up on a.gltf),
    again c.glb (blue), again a.gltf (wrapped), Page Up c.glb; each screenshot is `quatview render` of
    that model at the orientation the viewer started with (kept across loads), not at the rest
    orientation."""
    folder = s.workdir / "models"
    folder.mkdir()
    (folder / "a.gltf").write_text(gltf_square((0.9, 0.1, 0.1)))
    (folder / "b.gltf").write_text('{"asset": {"version": "2.0"}, "meshes": [')
    (folder / "c.glb").write_bytes(gltf_square((0.1, 0.2, 0.9), glb=True))
    (folder / "notes.txt").write_text("not a model")
    look = ["--axis-angle", "0,1,0,40"]
    size = (256, 256)
    events = []
    for frame, key in enumerate([KEY_PAGE_DOWN, KEY_PAGE_DOWN, KEY_PAGE_DOWN, KEY_PAGE_UP]):
        events += [key_event(2 * frame, key), key_event(2 * frame, key, 0), key_event(2 * frame + 1, KEY_S),
                   key_event(2 * frame + 1, KEY_S, 0)]
    rec = s.workdir / "pages.json"
    write_recording(rec, events, 8, size)
    shots, _ = replay_screenshots(s, folder / "a.gltf", rec, look, 4, "replay")
    errors = [l for l in s.viewers[-1].stderr if "error" in l]
    if len(errors) != 1 or "b.gltf" not in errors[0]:
        raise Failure(f"expected one error line naming b.gltf, got {errors}")
    log(f"ok: the broken model gave one error line: {errors[0]}")
    for shot, name in zip(shots, ["a.gltf", "c.glb", "a.gltf", "c.glb"]):
        at = s.render(folder / name, IDENTITY, size, f"render_{name}", look)
        require_same(shot, at, f"after stepping to {name}: screenshot vs render at the start orientation")
        rest = s.render(folder / name, IDENTITY, size, f"render_{name}_at_rest")
        require_different(s, shot, rest, f"after stepping to {name}: screenshot vs render at rest")


def case_overlays(s):
    """G shows the ground grid and W the wireframe, pressed live in the window: after G the screenshot is
    `quatview render --grid` byte for byte, after G again the plain render's bytes; the same for W and
    `--wireframe`; G and W together give `render --grid --wireframe`; each picture differs from the one
    before it (so each byte check can fail). The Z-up twin of the model (tests/overlays/tower_model.py)
    opened with --up +Z: G gives `render --up +Z --grid`, not the grid of the same turn made by
    --axis-angle."""
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "overlays"))
    from tower_model import tower_gltf
    size = (256, 256)
    look = ["--axis-angle", "1,1,0,20"]
    model = s.workdir / "tower.gltf"
    model.write_text(tower_gltf("Y"))
    v = Viewer(s, model, "--size", f"{size[0]}x{size[1]}", *look)

    def press(key):
        s.xdotool("key", "--window", v.wid, key)
        v.wait_idle()

    def render(stem, *flags, on=model):
        return s.render(on, IDENTITY, size, stem, [*look, *flags])

    plain = v.screenshot("plain")
    require_same(plain, render("render_plain"), "at start: screenshot vs render")
    steps = [("g", "grid", ["--grid"]), ("g", "grid_off", []), ("w", "wireframe", ["--wireframe"]),
             ("w", "wireframe_off", []), ("g", "grid_again", ["--grid"]), ("w", "both", ["--grid", "--wireframe"])]
    before = plain
    for key, stem, flags in steps:
        press(key)
        shot = v.screenshot(stem)
        require_same(shot, render("render_" + stem, *flags), f"{key.upper()} ({stem}): screenshot vs render {' '.join(flags)}")
        require_different(s, shot, before, f"{key.upper()} ({stem}): vs the picture before")
        before = shot
    v.quit()

    z_up = s.workdir / "tower_z.gltf"
    z_up.write_text(tower_gltf("Z"))
    look = ["--up", "+Z"]
    v = Viewer(s, z_up, "--size", f"{size[0]}x{size[1]}", *look)
    press("g")
    shot = v.screenshot("z_up_grid")
    require_same(shot, render("render_z_up_grid", "--grid", on=z_up), "--up +Z, G: screenshot vs render --up +Z --grid")
    v.quit()
    turned = s.render(z_up, IDENTITY, size, "render_z_turned_grid", ["--axis-angle", "1,0,0,-90", "--grid"])
    require_different(s, shot, turned, "--up +Z, G vs the grid of --axis-angle 1,0,0,-90 (across the scene's Y)")


def case_watch(s):
    """--watch reloads the model when its file changes on disk, keeping the orientation: the test rewrites
    it in place (red, then green) while the viewer idles and the screenshot becomes `quatview render` of
    the green model; a broken rewrite (half a file, as while an exporter writes) shows its error and keeps
    the green model, the viewer stays up; the next good rewrite (blue) is loaded."""
    path = s.workdir / "watched.gltf"
    path.write_text(gltf_square((0.9, 0.1, 0.1)))
    look = ["--axis-angle", "0,1,0,30"]
    size = (256, 256)
    v = Viewer(s, path, "--size", f"{size[0]}x{size[1]}", "--no-hud", "--watch", *look, watching=True)
    previous = v.screenshot("red")
    for name, rgb in (("green", (0.1, 0.8, 0.1)), ("broken", None), ("blue", (0.1, 0.2, 0.9))):
        before = v.capture()[2]
        errors = len([l for l in v.stderr if "error" in l])
        path.write_text(gltf_square(rgb) if rgb else gltf_square((1, 1, 0))[:200])
        deadline = time.monotonic() + 10
        while True:  # until the viewer has noticed: a new picture, or a new error line
            if (v.capture()[2] != before if rgb else len([l for l in v.stderr if "error" in l]) > errors):
                break
            if time.monotonic() > deadline:
                raise Failure(f"the viewer did not notice the {name} rewrite within 10 s")
            time.sleep(0.05)
        v.wait_idle()
        shot = v.screenshot(name)
        v.require_alive(f"after the {name} rewrite")
        if rgb:
            ref = s.render(path, IDENTITY, size, f"render_{name}", look)
            require_same(shot, ref, f"after the {name} rewrite: screenshot vs render of the new file")
            require_different(s, shot, previous, f"after the {name} rewrite: screenshot vs the one before")
            previous = shot
        else:
            log(f"ok: the broken rewrite: {v.stderr[-1]}")
            require_same(shot, previous, "after the broken rewrite: the model before stays")
    v.quit()


# --- view presets, typed orientations, the orbit (issue 23) ---------------------------------------

PRESET_SIZE = (256, 256)
PRESET_START = ("--axis-angle", "0.3,1,0.2,50")  # a start that is none of the presets


def press_key(v, keys):
    """A key as a person presses it (held for a drawn frame); the preset's turn plays in between and
    wait_idle returns once it has landed (the viewer waits for input again)."""
    v.s.xdotool("keydown", "--window", v.wid, keys)
    v.wait_idle()
    v.s.xdotool("keyup", "--window", v.wid, keys)
    v.wait_idle()


def case_view_presets(s):
    """Issue 23, items 4 and 12: each preset key (the digits 1, 3, 7, 9, the keypad, Ctrl for the opposite
    side) turns the view to the preset; once the turn has landed S is `quatview render --view NAME` byte
    for byte and differs from the picture before; with --up +Z, 7 is `render --up +Z --view top` and not
    the +Y top; the recorded session replays to the same bytes."""
    model = s.model("letter_f.glb")
    size = PRESET_SIZE
    rec = s.workdir / "presets.json"
    v = Viewer(s, model, "--size", f"{size[0]}x{size[1]}", *PRESET_START, "--record", rec)
    before = v.screenshot("start")
    steps = [("7", "top"), ("ctrl+7", "bottom"), ("3", "right"), ("ctrl+3", "left"), ("KP_1", "front"),
             ("ctrl+1", "back"), ("9", "iso"), ("KP_7", "top"), ("ctrl+KP_3", "left")]
    # Every preset's `render --view` in one process (a batch job's PNG is the single render's bytes).
    renders = {name: s.name(f"render_view_{name}.png") for _, name in steps}
    jobs = s.workdir / "views.jsonl"
    jobs.write_text("".join(json.dumps({"model": str(model), "output": str(out), "size": f"{size[0]}x{size[1]}",
                                        "view": name}) + "\n" for name, out in renders.items()))
    s.run([s.quatview, "render", "--batch", jobs, "--quiet"])
    s.images += list(renders.values())
    for keys, name in steps:
        press_key(v, keys)
        shot = v.screenshot(f"key_{keys}")
        require_same(shot, renders[name], f"{keys}: screenshot vs render --view {name}")
        require_different(s, shot, before, f"{keys}: vs the picture before")
        before = shot
    v.quit()
    out = s.workdir / "replay" / "last.png"
    r = Viewer(s, model, "--size", f"{size[0]}x{size[1]}", *PRESET_START, "--replay", rec, "--screenshot", out,
               cwd=out.parent, wait=False)
    r.wait_exit(60)
    s.images.append(out)
    require_same(out, before, "the replay of the session vs its last screenshot")
    for i, (keys, name) in enumerate(steps, start=2):
        require_same(out.parent / f"quatview_screenshot_{i:04d}.png", renders[name], f"replayed {keys}")

    z_up = s.workdir / "tower_z.gltf"
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "overlays"))
    from tower_model import tower_gltf
    z_up.write_text(tower_gltf("Z"))
    v = Viewer(s, z_up, "--size", f"{size[0]}x{size[1]}", "--up", "+Z")
    press_key(v, "7")
    shot = v.screenshot("z_up_top")
    require_same(shot, s.render(z_up, IDENTITY, size, "render_z_up_top", ["--up", "+Z", "--view", "top"]),
                 "--up +Z, 7: screenshot vs render --up +Z --view top")
    require_different(s, shot, s.render(z_up, IDENTITY, size, "render_z_y_top", ["--view", "top"]),
                      "--up +Z, 7 vs the top view of +Y up")
    v.quit()


# The main panel's typed fields at 512x512 (opened): the four numbers of the "axis, deg" row and the
# Apply button below them (shown while a draft is edited).
HUD_AXIS_FIELDS = [(52, 231), (124, 231), (197, 231), (269, 231)]
HUD_APPLY = (38, 254)


def typed_turn_check(s, v, model, what, renders):
    """S is the render at 90 degrees about +Y (compare's tolerance: the typed and the flag's quaternion
    may differ in the last bit), not the one about +X that the old fields gave (each rendered once)."""
    shot = v.screenshot(what.replace(" ", "_"))
    for axis in ("0,1,0", "1,0,0"):
        if axis not in renders:
            renders[axis] = s.render(model, IDENTITY, SIZE, f"render_{axis}_90", ["--axis-angle", axis + ",90"])
    s.compare(shot, renders["0,1,0"], True, f"{what}: screenshot vs render --axis-angle 0,1,0,90")
    s.compare(shot, renders["1,0,0"], False, f"{what}: screenshot vs render --axis-angle 1,0,0,90 (the turn about x)")


def case_hud_typed_orientation(s):
    """Issue 23, items 8 and 12: 0 Tab 1 Tab 0 Tab 90 Enter typed into the HUD's axis fields turns the
    model 90 degrees about +Y (S is `render --axis-angle 0,1,0,90`, not the turn about +X); then after R,
    the same typed field by field with a click on each field and on Apply; a pasted-style "0,-1,0,90" in
    one field fills all four; an invalid draft (a zero axis) is not applied."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "512x512")
    open_hud(v)
    renders = {}

    def type_text(text):
        v.s.xdotool("type", "--window", v.wid, text)
        v.wait_idle()

    def click(x, y):
        v.move(x, y)
        v.s.xdotool("click", "1")
        v.wait_idle()

    click(*HUD_AXIS_FIELDS[0])
    for i, text in enumerate(["0", "1", "0", "90"]):
        if i:
            v.s.xdotool("key", "--window", v.wid, "Tab")  # a quick press: kept between frames
            v.wait_idle()
        type_text(text)
    v.s.xdotool("key", "--window", v.wid, "Return")
    v.wait_idle()
    typed_turn_check(s, v, model, "Tab", renders)

    press_key(v, "r")
    for (x, y), text in zip(HUD_AXIS_FIELDS, ["0", "1", "0", "90"]):
        click(x, y)
        type_text(text)
    click(*HUD_APPLY)
    typed_turn_check(s, v, model, "clicks", renders)

    # A zero axis is shown, never applied: Enter leaves the model where it is.
    click(*HUD_AXIS_FIELDS[0])
    for i, text in enumerate(["0", "0", "0", "30"]):
        if i:
            v.s.xdotool("key", "--window", v.wid, "Tab")
            v.wait_idle()
        type_text(text)
    v.s.xdotool("key", "--window", v.wid, "Return")
    v.wait_idle()
    # The draft stays (S would be a letter in it); Esc drops it, and does not quit from a field.
    v.s.xdotool("key", "--window", v.wid, "Escape")
    v.wait_idle()
    v.require_alive("after Esc in a field")
    typed_turn_check(s, v, model, "zero axis", renders)

    click(*HUD_AXIS_FIELDS[2])
    type_text("0,-1,0,-90")  # the whole orientation in one field: -90 about -Y is +90 about +Y
    v.s.xdotool("key", "--window", v.wid, "Return")
    v.wait_idle()
    typed_turn_check(s, v, model, "one field", renders)
    q = v.quit()
    if abs(2 * math.degrees(math.acos(min(1.0, abs(q[0])))) - 90) > 1e-3 or abs(abs(q[2]) - math.sqrt(0.5)) > 1e-6:
        raise Failure(f"the printed orientation {wxyz(q)} is not 90 degrees about y")
    log(f"ok: the printed orientation {wxyz(q)} is 90 degrees about y")


def orbit_predict(start, size, press, release, up=(0.0, 1.0, 0.0), limit=89.0):
    """docs' orbit, computed here: azimuth k dx about the model's up, tilt k dy about the screen's x, the
    elevation of the up axis clamped to +-limit degrees; k = 2 pi / min(w, h)."""
    k = 2 * math.pi / min(size)
    a, t = k * (release[0] - press[0]), k * (release[1] - press[1])
    v = rotate(start, up)
    e0 = math.atan2(v[2], v[1])
    lim = math.radians(limit)
    e = min(max(e0 + t, min(-lim, e0)), max(lim, e0))
    t = e - e0
    about = (math.cos(a / 2),) + tuple(math.sin(a / 2) * c for c in up)
    tilt = (math.cos(t / 2), math.sin(t / 2), 0.0, 0.0)
    return qnormalise(qmul(qmul(tilt, start), about))


def case_orbit_drag(s):
    """Issue 23, items 10 and 12: with --rotation orbit a drag turns about the model's up axis and tilts
    it, as the formula computed here says (S is `render` at the prediction, not 1 degree off), and the
    screen's up stays the model's up (the printed orientation keeps +Y in the screen's y-z plane), where
    the arcball's prediction for the same drag leans it; A switches back to the arcball; the recording
    (which starts with the mode) replays to the same bytes without --rotation."""
    model = s.model("letter_f.glb")
    rec = s.workdir / "orbit.json"
    v = Viewer(s, model, "--size", "512x512", "--no-hud", "--rotation", "orbit", "--record", rec)
    press, release = (200, 330), (330, 240)
    v.drag(line(press, (420, 420), 4) + line((420, 420), release, 4)[1:])
    predicted = orbit_predict(IDENTITY, SIZE, press, release)
    arcball = predict(IDENTITY, SIZE, press, release)
    for q, name, leans in ((predicted, "orbit", False), (arcball, "arcball", True)):
        x = rotate(q, (0.0, 1.0, 0.0))[0]
        if (abs(x) > 1e-3) != leans:
            raise Failure(f"the {name} prediction's up leans {x:.6f} sideways")
    log("ok: the orbit's prediction keeps the up axis upright; the arcball's leans it")
    live = s.check_prediction(v, model, predicted, SIZE, "orbit drag")
    press_key(v, "a")
    press2, release2 = (256, 256), (300, 200)
    v.drag(line(press2, release2))
    after = predict(predicted, SIZE, press2, release2)
    last = s.check_prediction(v, model, after, SIZE, "arcball after A")
    q = v.quit()
    check_orientation(q, after, "orbit, then A and an arcball drag")
    out = s.workdir / "replay" / "last.png"
    r = Viewer(s, model, "--size", "512x512", "--no-hud", "--replay", rec, "--screenshot", out, cwd=out.parent,
               wait=False)
    r.wait_exit(60)
    s.images.append(out)
    require_same(out.parent / "quatview_screenshot_0001.png", live, "replayed orbit drag vs the live S")
    require_same(out, last, "the replay's last frame vs the live S")

    # A long drag down stops short of the pole: the up axis still points up (its y > 0).
    v = Viewer(s, model, "--size", "512x512", "--no-hud", "--rotation", "orbit")
    v.drag(line((256, 20), (256, 500)))
    q = v.quit()
    up = rotate(q, (0.0, 1.0, 0.0))
    if abs(up[0]) > 1e-6 or abs(up[1] - math.cos(math.radians(89))) > 1e-5:
        raise Failure(f"after a long drag down the up axis is at {up}")
    log(f"ok: a long drag down stops at {math.degrees(math.asin(up[2])):.3f} degrees, up still up")


def load_case_modules():
    """The cases of each feature's own file (tests/window/cases_*.py, `from window_test import *`)."""
    sys.modules.setdefault("window_test", sys.modules[__name__])  # one Failure, one Session class
    found = {}
    for path in sorted(Path(__file__).parent.glob("cases_*.py")):
        module = __import__(path.stem)
        found.update({name: f for name, f in vars(module).items() if name.startswith("case_")})
    return found


CASES = {name[5:]: f for name, f in sorted({**globals(), **load_case_modules()}.items())
         if name.startswith("case_")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="cases:\n" + "\n".join(f"  {n}: {' '.join(f.__doc__.split())}"
                                                                  for n, f in CASES.items()))
    parser.add_argument("case", choices=sorted(CASES))
    parser.add_argument("--quatview", required=True)
    parser.add_argument("--workdir", required=True)
    parser.add_argument("--models")
    parser.add_argument("--trim-counter", help="idle_trim: the preload library that logs malloc_trim's calls")
    args = parser.parse_args()
    start = time.monotonic()
    s = None

    def give_up(signum, _frame):  # before CTest's TIMEOUT (120 s) kills us without clean-up
        raise Failure(f"the case took over {WATCHDOG} s" if signum == signal.SIGALRM else f"signal {signum}")
    signal.signal(signal.SIGALRM, give_up)
    signal.signal(signal.SIGTERM, give_up)
    signal.alarm(WATCHDOG)
    try:
        s = Session(args)
        log(f"case {args.case}: {' '.join(CASES[args.case].__doc__.split())}")
        CASES[args.case](s)
    except Failure as e:
        print(f"FAIL: {e}", flush=True)
        if s:
            for v in s.viewers:
                print(v.report(), end="", flush=True)
            print(f"images and logs in {s.workdir}:", " ".join(p.name for p in s.images), flush=True)
        return 1
    finally:
        signal.alarm(0)
        if s:
            s.cleanup()
    log(f"PASS {args.case} in {time.monotonic() - start:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
