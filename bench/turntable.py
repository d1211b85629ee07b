#!/usr/bin/env python3
"""Benchmark: a 360-frame turntable in one `quatview render` process against 360 processes.

The model is the generated ~100k-triangle .glb (assets/generate_models.py bench). The one-process
run is `quatview render MODEL --turntable 360 -o DIR/frame_%03d.png --size 512x512`: one context,
one load, and PNG encoding on a second thread while the next frame renders. It prints one line
per frame, `PATH w,x,y,z`. The per-process run renders exactly those 360 orientations, one
`quatview render MODEL --orientation w,x,y,z -o OUT.png` process each; its frames must be
byte-identical to the one-process frames. f3d renders one view (one Xvfb for all its runs, as in
bench/render_vs_f3d.py) as a reference.

To explain the figure, the same turntable is also timed for the tiny default model
(assets/quatview_axes.gltf: the per-frame cost that does not depend on the mesh), and both models
at a smaller size (does the time scale with pixels or with triangles?). Every turntable is also
run with --turntable 1, so "per frame after the first" = (T(360) - T(1)) / 359 leaves out the
start-up.

Each round runs every configuration once, so machine noise hits them alike; one warm-up round
(not counted, without the per-process run) comes first. The table gives medians over the rounds.
The script also reports how busy the machine was with other work during each round (from
/proc/stat, minus this script's own CPU time and its children's).

Goal (docs/PERFORMANCE.md): at least 100 frames per second for the one-process turntable of the
benchmark model at 512x512, PNG writing included. This is a benchmark, not a test: the exit
status is 0 whether the goal is met or not, nonzero only when a tool fails, writes a missing or
blank frame, or when the per-process frames differ from the one-process frames.

Python 3 standard library only. Reuses the helpers of bench/render_vs_f3d.py.
"""
import argparse
import filecmp
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_vs_f3d as rvf  # noqa: E402  (measure, start_xvfb, stop, machine_lines, ...)
from render_vs_f3d import BenchError, MIB  # noqa: E402

REPO = rvf.REPO
TINY_MODEL = os.path.join(REPO, "assets", "quatview_axes.gltf")
FPS_GOAL = 100.0


# ---------------------------------------------------------------------------------------------
# machine load
# ---------------------------------------------------------------------------------------------

def cpu_busy_seconds():
    """Seconds of CPU time (all cores) spent not idle since boot, from /proc/stat."""
    with open("/proc/stat") as f:
        fields = [int(v) for v in f.readline().split()[1:]]
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0)   # idle + iowait
    guest = sum(fields[8:10]) if len(fields) > 9 else 0        # already counted in user/nice
    return (sum(fields) - idle - guest) / float(os.sysconf("SC_CLK_TCK"))


def own_cpu_seconds():
    """CPU seconds of this script and its reaped children."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def loadavg_text():
    return " ".join("%.2f" % x for x in os.getloadavg())


def other_cores(seconds):
    """Cores busy with other work over the next `seconds` (this script sleeps meanwhile)."""
    busy0, own0, t0 = cpu_busy_seconds(), own_cpu_seconds(), time.perf_counter()
    time.sleep(seconds)
    return max(0.0, (cpu_busy_seconds() - busy0 - (own_cpu_seconds() - own0))
               / (time.perf_counter() - t0))


def wait_for_quiet(threshold, longest):
    """Wait (at most `longest` seconds) until other work uses under `threshold` cores."""
    start = time.perf_counter()
    while True:
        busy = other_cores(5.0)
        waited = time.perf_counter() - start
        if busy < threshold:
            return waited, busy, True
        if waited >= longest:
            return waited, busy, False


# ---------------------------------------------------------------------------------------------
# the runs
# ---------------------------------------------------------------------------------------------

def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=3,
                   help="timed rounds (default 3; one round takes about 2.5 minutes on 2 cores)")
    p.add_argument("--frames", type=int, default=360, help="turntable frames (default 360)")
    p.add_argument("--size", default="512x512", help="image size WxH (default 512x512)")
    p.add_argument("--small-size", default="256x256",
                   help="the second size, to see whether time scales with pixels (default 256x256)")
    p.add_argument("--quatview", default=os.path.join(REPO, "build", "quatview"),
                   help="quatview binary (default: build/quatview in the repository)")
    p.add_argument("--f3d", default="f3d", help="f3d binary (default: f3d on PATH)")
    p.add_argument("--model", help="use this .glb instead of generating the bench model")
    p.add_argument("--tiny-model", default=TINY_MODEL,
                   help="the small model for the mesh-independent cost (default: "
                        "assets/quatview_axes.gltf)")
    p.add_argument("--no-per-process", action="store_true",
                   help="skip the 360-process run (it takes most of a round's time)")
    p.add_argument("--quiet", type=float, default=0.3, metavar="CORES",
                   help="before each round, wait until other work uses under CORES cores, "
                        "measured over 5 s from /proc/stat (default 0.3)")
    p.add_argument("--quiet-wait", type=float, default=600, metavar="SECONDS",
                   help="wait at most this long for that, then run anyway (default 600; 0: "
                        "do not wait)")
    p.add_argument("--keep-frames", metavar="DIR",
                   help="copy the one-process frames of the benchmark model to DIR")
    args = p.parse_args(argv)
    for name in ("size", "small_size"):
        try:
            w, h = (int(v) for v in getattr(args, name).lower().split("x"))
            if w <= 0 or h <= 0:
                raise ValueError
        except ValueError:
            p.error("--%s must be WxH, e.g. 512x512" % name.replace("_", "-"))
        setattr(args, name, "%dx%d" % (w, h))
    if args.runs < 1:
        p.error("--runs must be at least 1")
    if args.frames < 2:
        p.error("--frames must be at least 2")
    return args


class Bench:
    def __init__(self, args, quatview, f3d, work, log_path):
        self.args, self.quatview, self.f3d = args, quatview, f3d
        self.work, self.log_path = work, log_path
        self.env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        self.f3d_env = None
        # name -> list of (wall s, peak RSS bytes, CPU s of the child(ren))
        self.samples = {}

    def fresh_dir(self, name):
        path = os.path.join(self.work, name)
        shutil.rmtree(path, ignore_errors=True)
        os.makedirs(path)
        return path

    def turntable(self, model, size, frames, out_dir):
        """One process renders `frames` frames; returns (wall, usage, [(path, wxyz), ...])."""
        pattern = os.path.join(out_dir, "frame_%03d.png")
        stdout_path = os.path.join(self.work, "turntable.out")
        argv = [self.quatview, "render", model, "--turntable", str(frames), "-o", pattern,
                "--size", size]
        wall, usage, code = rvf.run_child(argv, self.env, self.log_path, stdout_path=stdout_path)
        with open(stdout_path) as f:
            lines = [line.split() for line in f.read().splitlines() if line.strip()]
        if code != 0 or len(lines) != frames or any(len(x) != 2 for x in lines):
            raise BenchError("quatview turntable failed (exit %d, %d frame lines of %d):\n$ %s\n%s"
                             % (code, len(lines), frames, " ".join(argv), rvf.tail(self.log_path)))
        for path, _ in lines:
            if not os.path.isfile(path) or os.path.getsize(path) == 0:
                raise BenchError("quatview turntable: frame %s is missing" % path)
        return wall, usage, [(x[0], x[1]) for x in lines]

    def record(self, name, wall, usage):
        cpu = usage.ru_utime + usage.ru_stime
        self.samples.setdefault(name, []).append((wall, usage.ru_maxrss * 1024, cpu))

    def per_process(self, model, size, views, out_dir):
        """One process per view; returns (total wall, list of (wall, rss, cpu) per process)."""
        children = []
        start = time.perf_counter()
        for k, (_, wxyz) in enumerate(views):
            out = os.path.join(out_dir, "view_%03d.png" % k)
            argv = [self.quatview, "render", model, "--orientation", wxyz, "-o", out,
                    "--size", size]
            wall, usage, code = rvf.run_child(argv, self.env, self.log_path)
            if code != 0 or not os.path.isfile(out) or os.path.getsize(out) == 0:
                raise BenchError("quatview single view failed (exit %d):\n$ %s\n%s"
                                 % (code, " ".join(argv), rvf.tail(self.log_path)))
            children.append((wall, usage.ru_maxrss * 1024, usage.ru_utime + usage.ru_stime))
        return time.perf_counter() - start, children

    def f3d_view(self, model, size):
        out = os.path.join(self.work, "f3d.png")
        if os.path.exists(out):
            os.unlink(out)
        w, h = size.split("x")
        argv = [self.f3d, "--dry-run", "--output=" + out, "--resolution=%s,%s" % (w, h), model]
        wall, usage, code = rvf.run_child(argv, self.f3d_env, self.log_path)
        if code != 0 or not os.path.isfile(out) or os.path.getsize(out) == 0:
            raise BenchError("f3d failed (exit %d):\n$ %s\n%s"
                             % (code, " ".join(argv), rvf.tail(self.log_path)))
        return wall, usage, out


def turntable_name(label, size, frames):
    return "%s %s, --turntable %d" % (label, size, frames)


def run_round(bench, configs, big_model, views_ref, counted):
    """Runs every configuration once. Returns the views of the benchmark model's turntable."""
    args = bench.args
    views = views_ref
    for label, model, size in configs:
        for frames in (args.frames, 1):
            out_dir = bench.fresh_dir("frames")
            wall, usage, lines = bench.turntable(model, size, frames, out_dir)
            name = turntable_name(label, size, frames)
            if counted:
                bench.record(name, wall, usage)
            if label == "bench" and size == args.size and frames == args.frames:
                keep = bench.fresh_dir("one_process")
                for path, _ in lines:
                    os.rename(path, os.path.join(keep, os.path.basename(path)))
                views = [(os.path.join(keep, os.path.basename(p)), q) for p, q in lines]
                if views_ref and [q for _, q in views_ref] != [q for _, q in views]:
                    raise BenchError("the turntable printed different orientations this time")
            print("  %-44s %7.3f s  %6.1f MiB  CPU %.2f s"
                  % (name, wall, usage.ru_maxrss / 1024.0, usage.ru_utime + usage.ru_stime),
                  flush=True)
    if not args.no_per_process and counted:   # 360 start-ups warm nothing the others have not
        out_dir = bench.fresh_dir("per_process")
        total, children = bench.per_process(big_model, args.size, views, out_dir)
        same = sum(filecmp.cmp(os.path.join(out_dir, "view_%03d.png" % k), path, shallow=False)
                   for k, (path, _) in enumerate(views))
        if same != len(views):
            raise BenchError("%d of %d per-process frames differ from the one-process frames"
                             % (len(views) - same, len(views)))
        name = "bench %s, %d processes" % (args.size, len(views))
        if counted:
            bench.samples.setdefault(name, []).append(
                (total, statistics.median(c[1] for c in children), sum(c[2] for c in children)))
            bench.samples.setdefault("bench %s, one view per process" % args.size, []).extend(
                children)
        print("  %-44s %7.3f s  %6.1f MiB  CPU %.2f s  (median process %.3f s; %d/%d frames "
              "byte-identical)" % (name, total, statistics.median(c[1] for c in children) / MIB,
                                   sum(c[2] for c in children),
                                   statistics.median(c[0] for c in children), same, len(views)),
              flush=True)
    wall, usage, _ = bench.f3d_view(big_model, args.size)
    name = "f3d %s, one view (Xvfb)" % args.size
    if counted:
        bench.record(name, wall, usage)
    print("  %-44s %7.3f s  %6.1f MiB" % (name, wall, usage.ru_maxrss / 1024.0), flush=True)
    return views


def png_encode_estimate(path, repeats=5):
    """Seconds for zlib level 1 (quatview's PNG setting) to compress one frame's filtered data."""
    _, raw = rvf.png_stream(path)
    best = None
    for _ in range(repeats):
        start = time.perf_counter()
        # libpng's defaults for a filtered image: 32 KiB window, memLevel 8, Z_FILTERED
        z = zlib.compressobj(1, zlib.DEFLATED, 15, 8, zlib.Z_FILTERED)
        compressed = z.compress(raw) + z.flush()
        t = time.perf_counter() - start
        best = t if best is None else min(best, t)
    return best, len(raw), len(compressed)


def summary(samples):
    walls = [s[0] for s in samples]
    return {"runs": len(samples), "median": statistics.median(walls), "min": min(walls),
            "max": max(walls), "rss": statistics.median(s[1] for s in samples) / MIB,
            "cpu": statistics.median(s[2] for s in samples)}


def main(argv):
    args = parse_args(argv)
    quatview = os.path.abspath(args.quatview)
    if not os.access(quatview, os.X_OK):
        raise BenchError("quatview binary not found: %s (build it: cmake --build build)" % quatview)
    f3d = shutil.which(args.f3d)
    if not f3d:
        raise BenchError("f3d not found (Debian package f3d)")
    tiny = os.path.abspath(args.tiny_model)
    if not os.path.isfile(tiny):
        raise BenchError("tiny model not found: %s" % tiny)

    work = tempfile.mkdtemp(prefix="quatview-turntable-")
    log_path = os.path.join(work, "bench.log")
    xvfb = None
    try:
        model = rvf.prepare_model(args.model, work)
        bench = Bench(args, quatview, f3d, work, log_path)
        xvfb, display = rvf.start_xvfb(log_path)
        bench.f3d_env = dict(bench.env, DISPLAY=display)

        configs = [("bench", model, args.size), ("bench", model, args.small_size),
                   ("tiny", tiny, args.size), ("tiny", tiny, args.small_size)]
        n = args.frames
        print("# quatview turntable: one process against one process per view")
        for line in rvf.machine_lines():
            print(line)
        version = subprocess.run([quatview, "--version"], capture_output=True, text=True)
        print("quatview: %s (%s)" % (quatview, (version.stdout.strip().splitlines() or ["?"])[0]))
        print("models: bench = %s (%.1f MB), tiny = %s (%.1f kB)"
              % (os.path.basename(model) if args.model else "generate_models.py bench",
                 os.path.getsize(model) / 1e6, os.path.relpath(tiny, REPO),
                 os.path.getsize(tiny) / 1e3))
        print("%d timed rounds after 1 warm-up round; each round runs every row once" % args.runs)
        print("commands (no DISPLAY for quatview; f3d on one Xvfb, %s, not timed):" % display)
        print("  quatview render MODEL --turntable N -o DIR/frame_%%03d.png --size WxH"
              "   (N = %d and N = 1)" % n)
        if not args.no_per_process:
            print("  quatview render bench.glb --orientation W,X,Y,Z -o DIR/view_KKK.png --size %s"
                  "   (x%d, the printed orientations)" % (args.size, n))
        print("  f3d --dry-run --output=f3d.png --resolution=%s bench.glb"
              % args.size.replace("x", ","))
        print()

        views = None
        for r in range(args.runs + 1):
            counted = r > 0
            if args.quiet_wait > 0:
                waited, busy, quiet = wait_for_quiet(args.quiet, args.quiet_wait)
                if waited > 6 or not quiet:
                    print("(waited %.0f s for other work to drop under %.2f cores: %s, now %.2f)"
                          % (waited, args.quiet, "it did" if quiet else "it did not", busy),
                          flush=True)
            busy0, own0, t0 = cpu_busy_seconds(), own_cpu_seconds(), time.perf_counter()
            print("%s (load average %s):" % ("round %d/%d" % (r, args.runs) if counted
                                              else "warm-up round", loadavg_text()), flush=True)
            views = run_round(bench, configs, model, views, counted)
            elapsed = time.perf_counter() - t0
            other = (cpu_busy_seconds() - busy0 - (own_cpu_seconds() - own0)) / elapsed
            print("  round: %.1f s; other work on the machine used %.2f cores on average"
                  % (elapsed, max(other, 0.0)), flush=True)
            if counted:
                bench.samples.setdefault("_other", []).append((max(other, 0.0), 0, 0))
        print()

        # ---- tables ------------------------------------------------------------------------
        s = {name: summary(v) for name, v in bench.samples.items()}
        rows = []
        order = []
        for label, _, size in configs:
            order += [turntable_name(label, size, n), turntable_name(label, size, 1)]
        if not args.no_per_process:
            order += ["bench %s, %d processes" % (args.size, n),
                      "bench %s, one view per process" % args.size]
        order.append("f3d %s, one view (Xvfb)" % args.size)
        for name in order:
            rows.append(dict(s[name], tool=name))
        print("## wall time (each quatview turntable row is one process)")
        rvf.print_table(rows, first="run")
        print()

        print("## frame rates (medians; 'after the first' = (T(%d) - T(1)) / %d)" % (n, n - 1))
        print("| %-30s | total s | frames/s incl. start-up | ms/frame after the first | "
              "frames/s after the first | CPU cores busy |" % "turntable")
        print("|%s|--------:|------------------------:|-------------------------:|"
              "-------------------------:|---------------:|" % ("-" * 32))
        per_frame = {}
        for label, _, size in configs:
            a, b = s[turntable_name(label, size, n)], s[turntable_name(label, size, 1)]
            steady = (a["median"] - b["median"]) / (n - 1)
            per_frame[(label, size)] = steady
            print("| %-30s | %7.3f | %23.1f | %24.2f | %24.1f | %14.2f |"
                  % ("%s %s" % (label, size), a["median"], n / a["median"], 1000 * steady,
                     1 / steady if steady > 0 else float("inf"), a["cpu"] / a["median"]))
        if not args.no_per_process:
            p = s["bench %s, %d processes" % (args.size, n)]
            print("| %-30s | %7.3f | %23.1f | %24.2f | %24.1f | %14.2f |"
                  % ("bench %s, %d processes" % (args.size, n), p["median"], n / p["median"],
                     1000 * p["median"] / n, n / p["median"], p["cpu"] / p["median"]))
        print()

        main_row = s[turntable_name("bench", args.size, n)]
        fps = n / main_row["median"]
        print("one process, bench %s: %d frames in %.3f s = %.1f frames/s including start-up and "
              "PNG writing (goal >= %.0f: %s); peak RSS %.1f MiB"
              % (args.size, n, main_row["median"], fps, FPS_GOAL,
                 "met" if fps >= FPS_GOAL else "NOT met", main_row["rss"]))
        steady = per_frame[("bench", args.size)]
        print("  excluding the first frame's start-up: %.2f ms/frame = %.1f frames/s"
              % (1000 * steady, 1 / steady))
        if not args.no_per_process:
            p = s["bench %s, %d processes" % (args.size, n)]
            one = s["bench %s, one view per process" % args.size]
            print("%d processes: %.3f s = %.1f frames/s (median process %.3f s, %.1f MiB); "
                  "one process is %.1fx faster"
                  % (n, p["median"], n / p["median"], one["median"], one["rss"],
                     p["median"] / main_row["median"]))
        f = s["f3d %s, one view (Xvfb)" % args.size]
        print("f3d, one view: %.3f s, %.1f MiB (x%d views would be %.0f s, not measured)"
              % (f["median"], f["rss"], n, n * f["median"], ))
        tb, ts = per_frame[("bench", args.size)], per_frame[("bench", args.small_size)]
        xb, xs = per_frame[("tiny", args.size)], per_frame[("tiny", args.small_size)]
        print("per frame after the first (ms): bench %s %.2f, bench %s %.2f, tiny %s %.2f, "
              "tiny %s %.2f" % (args.size, 1000 * tb, args.small_size, 1000 * ts, args.size,
                                1000 * xb, args.small_size, 1000 * xs))
        print("  the mesh adds %.2f ms at %s and %.2f ms at %s; the mesh-independent cost is "
              "%.2f ms at %s" % (1000 * (tb - xb), args.size, 1000 * (ts - xs), args.small_size,
                                  1000 * xb, args.size))
        other = statistics.median(o[0] for o in bench.samples["_other"])
        print("other work during the timed rounds: median %.2f cores; load average at the end %s"
              % (other, loadavg_text()))

        # ---- frames ------------------------------------------------------------------------
        print()
        first = views[0][0]
        w, h, frac = rvf.foreground_fraction(first)
        print("frame 0 of the one-process turntable: %dx%d, %.1f%% of pixels differ from the "
              "background" % (w, h, 100 * frac))
        if "%dx%d" % (w, h) != args.size:
            raise BenchError("the turntable wrote a %dx%d frame, not %s" % (w, h, args.size))
        if frac < 0.01:
            raise BenchError("the turntable wrote a blank frame (%s)" % first)
        quarter = views[len(views) // 4][0]
        w, h, frac = rvf.foreground_fraction(quarter)
        print("frame %d: %.1f%% of pixels differ from the background" % (len(views) // 4,
                                                                         100 * frac))
        if frac < 0.01:
            raise BenchError("the turntable wrote a blank frame (%s)" % quarter)
        t, raw_len, packed = png_encode_estimate(first)
        sizes = [os.path.getsize(path) for path, _ in views]
        print("PNG: median %.0f kB per frame; zlib level 1 of frame 0's %.1f MB of filtered "
              "rows takes %.2f ms here (the encode thread's main cost, off the render thread)"
              % (statistics.median(sizes) / 1e3, raw_len / 1e6, 1000 * t))
        if args.keep_frames:
            os.makedirs(args.keep_frames, exist_ok=True)
            for path, _ in views:
                shutil.copyfile(path, os.path.join(args.keep_frames, os.path.basename(path)))
            print("frames kept in %s" % os.path.abspath(args.keep_frames))
    finally:
        rvf.stop(xvfb)
        shutil.rmtree(work, ignore_errors=True)
    return 0


def terminated(signum, frame):
    raise KeyboardInterrupt   # so that `finally` stops Xvfb and removes the temporary files


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, terminated)
    rvf.run_main("turntable", main)
