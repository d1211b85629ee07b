#!/usr/bin/env python3
"""Benchmark: `quatview render --backend B` for each offscreen backend side by side in one run (and f3d).

For every case (a model at a size) the runs alternate over the backends (osmesa, egl, ... then again), so
machine noise hits every backend alike; one warm-up run of each comes first. Each run is one child process:
wall time (fork to reap), CPU time (user + system, from os.wait4: less sensitive to other processes'
load than the wall) and peak RSS (ru_maxrss). Every run must write an image that is not blank, and the last
images of all backends are compared byte for byte (on llvmpipe they are the same pixels).

--f3d adds Debian's f3d (under one Xvfb, as bench/render_vs_f3d.py). --callgrind also counts the
instructions of one run per backend and case under valgrind (load-independent; the second of two runs,
as the timed runs find Mesa's shader cache warm; slow: use it with small cases). bench/gpu.sh runs this on a machine with a GPU. A benchmark, not a test: exit 0 unless a tool fails.

Python 3 standard library only. Reuses the helpers of bench/render_vs_f3d.py.
"""
import argparse
import filecmp
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_vs_f3d as rvf  # noqa: E402  (run_child, start_xvfb, stop, machine_lines, ...)
from render_vs_f3d import BenchError, MIB  # noqa: E402

REPO = rvf.REPO
GENERATOR = rvf.GENERATOR
# Models by name: the bundled default, a tiny .glb (start-up cost), the 100k-triangle bench knot.
MODELS = {"default": os.path.join(REPO, "assets", "quatview_axes.gltf"), "tiny": ("glb", "tiny.glb"),
          "bench": ("bench", "bench.glb")}


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=7, help="timed runs of each backend per case (default 7)")
    p.add_argument("--backends", default="osmesa,egl", help="comma-separated --backend values (default osmesa,egl)")
    p.add_argument("--cases", default="tiny@16x16,default@512x512,bench@512x512,bench@1024x1024",
                   help="comma-separated MODEL@WxH; MODEL is default, tiny, bench or a file (default: %(default)s)")
    p.add_argument("--quatview", default=os.path.join(REPO, "build", "quatview"))
    p.add_argument("--f3d", nargs="?", const="f3d", help="also time f3d (default binary: f3d on PATH)")
    p.add_argument("--callgrind", action="store_true", help="also count instructions of one run under valgrind")
    p.add_argument("--keep-images", metavar="DIR", help="copy the last image of each backend and case to DIR")
    args = p.parse_args(argv)
    if args.runs < 1:
        p.error("--runs must be at least 1")
    args.backends = [b for b in args.backends.split(",") if b]
    cases, args.cases = args.cases, []
    for case in cases.split(","):
        match = re.fullmatch(r"(.+)@(\d+)x(\d+)", case)
        if not match:
            p.error("a case is MODEL@WxH, e.g. bench@512x512: %r" % case)
        args.cases.append((match.group(1), int(match.group(2)), int(match.group(3))))
    return args


def model_path(name, work):
    """A named model (generated into work once) or a file."""
    known = MODELS.get(name)
    if known is None:
        return os.path.abspath(name)
    if isinstance(known, str):
        return known
    path = os.path.join(work, known[1])
    if not os.path.exists(path):
        subprocess.run([sys.executable, GENERATOR, known[0], path], check=True, stdout=subprocess.DEVNULL)
    return path


def timed(argv, env, log_path, out):
    """One run: (wall s, CPU s, peak RSS bytes); the output must exist and not be blank."""
    if os.path.exists(out):
        os.unlink(out)
    wall, usage, code = rvf.run_child(argv, env, log_path)
    if code != 0 or not os.path.isfile(out):
        raise BenchError("exit %d, output %s:\n$ %s\n%s" % (code, "present" if os.path.isfile(out) else "missing",
                                                           " ".join(argv), rvf.tail(log_path)))
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss * 1024


def instructions(argv, env, work, log_path):
    """Instructions of the whole process (every thread, libraries, llvmpipe's JIT code) under callgrind.

    Counted on the second run: valgrind's CPU reports other features than the real one, which changes
    the key of Mesa's shader disk cache, so the first run under valgrind compiles every shader again
    while the timed runs found them cached."""
    valgrind = shutil.which("valgrind")
    if not valgrind:
        raise BenchError("--callgrind needs valgrind (Debian package valgrind)")
    out = os.path.join(work, "callgrind.out")
    for _ in range(2):
        rvf.run_child([valgrind, "--tool=callgrind", "--callgrind-out-file=" + out] + argv, env, log_path)
    with open(out) as f:
        for line in f:
            if line.startswith("summary:") or line.startswith("totals:"):
                return int(line.split()[1])
    raise BenchError("callgrind wrote no totals:\n" + rvf.tail(log_path))


def render_banner(args, quatview, display, env_note):
    print("# quatview render, offscreen backends side by side")
    for line in rvf.machine_lines():
        print(line)
    print("backends: %s%s; %d timed runs each per case after 1 warm-up, alternating"
          % (", ".join(args.backends), " and f3d" if args.f3d else "", args.runs))
    print("command: %s render MODEL -o OUT.png --size WxH --backend B (%s)" % (quatview, env_note))
    for backend in args.backends:
        print("backend %s: %s" % (backend, describe(quatview, backend)))
    if display:
        print("f3d: f3d --dry-run --output=OUT.png --resolution=W,H MODEL, DISPLAY=%s (one Xvfb, not timed)" % display)
    print()


def describe(quatview, backend):
    """What the backend draws with: the first line of `verify`'s report."""
    result = subprocess.run([quatview, "verify", "--backend", backend, "--axis-angle", "0,1,0,30", "--size", "64x64"],
                            capture_output=True, text=True)
    first = result.stdout.splitlines()[0] if result.stdout else ""
    return first[len("backend: "):] if first.startswith("backend: ") else "unavailable: " + result.stderr.strip()


def main(argv):
    args = parse_args(argv)
    quatview = os.path.abspath(args.quatview)
    if not os.access(quatview, os.X_OK):
        raise BenchError("quatview binary not found: %s (build it: cmake --build build)" % quatview)
    f3d = shutil.which(args.f3d) if args.f3d else None
    if args.f3d and not f3d:
        raise BenchError("f3d not found (Debian package f3d)")
    work = tempfile.mkdtemp(prefix="quatview-backends-")
    log_path = os.path.join(work, "bench.log")
    xvfb = display = None
    try:
        base_env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        if f3d:
            xvfb, display = rvf.start_xvfb(log_path)
        render_banner(args, quatview, display, "no DISPLAY")
        rows = []
        for name, width, height in args.cases:
            model = model_path(name, work)
            size = "%dx%d" % (width, height)
            tools = []
            for backend in args.backends:
                out = os.path.join(work, "%s.png" % backend)
                tools.append(("quatview --backend " + backend,
                              [quatview, "render", model, "-o", out, "--size", size, "--backend", backend],
                              base_env, out))
            if f3d:
                out = os.path.join(work, "f3d.png")
                tools.append(("f3d (Xvfb)", [f3d, "--dry-run", "--output=" + out, "--resolution=%d,%d" % (width, height),
                                             model], dict(base_env, DISPLAY=display), out))
            for tool in tools:  # warm-up
                timed(tool[1], tool[2], log_path, tool[3])
            samples = {tool[0]: [] for tool in tools}
            for _ in range(args.runs):
                for tool in tools:
                    samples[tool[0]].append(timed(tool[1], tool[2], log_path, tool[3]))
            counts = {}
            if args.callgrind:
                for tool in tools[:len(args.backends)]:
                    counts[tool[0]] = instructions(tool[1], tool[2], work, log_path)
            images = [tool[3] for tool in tools[:len(args.backends)]]
            for path in images:
                w, h, fraction = rvf.foreground_fraction(path)
                if (w, h) != (width, height) or fraction < 0.01:
                    raise BenchError("%s: a %dx%d image with %.1f%% foreground" % (path, w, h, 100 * fraction))
            same = all(filecmp.cmp(images[0], other, shallow=False) for other in images[1:])
            if args.keep_images:
                os.makedirs(args.keep_images, exist_ok=True)
                for tool in tools:
                    shutil.copyfile(tool[3], os.path.join(args.keep_images, "%s_%s_%s.png"
                                                          % (os.path.basename(model).split(".")[0], size,
                                                             tool[0].split()[-1].strip("()"))))
            reference = statistics.median(s[0] for s in samples[tools[0][0]])
            for tool in tools:
                walls = [s[0] for s in samples[tool[0]]]
                rows.append({"case": "%s %s" % (name, size), "tool": tool[0], "wall": statistics.median(walls),
                             "min": min(walls), "cpu": statistics.median(s[1] for s in samples[tool[0]]),
                             "rss": statistics.median(s[2] for s in samples[tool[0]]) / MIB,
                             "ratio": statistics.median(walls) / reference, "instructions": counts.get(tool[0]),
                             "same": "yes" if same else "NO"})
            print("%s %s done (load %.2f)" % (name, size, os.getloadavg()[0]), file=sys.stderr, flush=True)
        print_rows(rows, args.callgrind, tools[0][0])
        print()
        print("load average at end: %s" % " ".join("%.2f" % x for x in os.getloadavg()))
    finally:
        rvf.stop(xvfb)
        shutil.rmtree(work, ignore_errors=True)
    return 0


def print_rows(rows, callgrind, first):
    extra = " Ginstr |" if callgrind else ""
    print("| case | tool | median wall s | min s | median CPU s | median peak RSS MiB | wall / %s | "
          "same bytes as %s |%s" % (first.split()[-1], first.split()[-1], extra))
    print("|---|---|---:|---:|---:|---:|---:|:---:|%s" % ("---:|" if callgrind else ""))
    for r in rows:
        count = ""
        if callgrind:
            count = " %s |" % ("%.3f" % (r["instructions"] / 1e9) if r["instructions"] else "")
        same = r["same"] if r["tool"].startswith("quatview") else "-"
        print("| %s | %s | %.3f | %.3f | %.3f | %.1f | %.2f | %s |%s" % (r["case"], r["tool"], r["wall"], r["min"],
                                                                       r["cpu"], r["rss"], r["ratio"], same, count))


if __name__ == "__main__":
    rvf.run_main("backends", main)
