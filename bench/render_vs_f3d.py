#!/usr/bin/env python3
"""Benchmark: `quatview render` against Debian's `f3d --output`, side by side in one run.

Both tools render the same generated ~100k-triangle .glb (assets/generate_models.py bench) to a
PNG of the same size. For each run the script records the wall time (fork to reap) and the peak
resident set size of the child process (ru_maxrss from os.wait4, exact per child). One warm-up
run of each tool comes first (disk cache, not counted); then the runs alternate quatview, f3d,
quatview, f3d, ... so that machine noise hits both tools alike.

f3d needs an X server: ONE Xvfb is started before the runs and stopped after them, so its
start-up is not part of f3d's time. quatview runs without DISPLAY (OSMesa, no display needed).

A third program runs in the same rotation: bench/osmesa_floor.cpp (compiled here with c++), the least an
OSMesa renderer does for one snapshot of the same file at the same size (a bare tinygltf parse, every
triangle into one array, context, a two-line shader, one indexed draw with 4x MSAA, readback, PNG). Its ratio to f3d is the machine's limit for the
time goal while quatview draws on Debian's OSMesa; quatview/floor is what quatview adds to it.

Goals (docs/PERFORMANCE.md): quatview's median wall time <= 1/5 of f3d's and its median peak
RSS <= 1/2 of f3d's. This is a benchmark, not a test: the exit status is 0 whether the goals are
met or not, nonzero only when a tool fails to run (or its output is missing or blank).

Python 3 standard library only.
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import zlib

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATOR = os.path.join(REPO, "assets", "generate_models.py")
TIME_GOAL = 0.2   # quatview median wall time / f3d median wall time
RSS_GOAL = 0.5    # quatview median peak RSS / f3d median peak RSS
MIB = 1024.0 * 1024.0


class BenchError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# running one child and measuring it
# ---------------------------------------------------------------------------------------------

def run_child(argv, env, log_path, stdout_path=None):
    """Run argv; return (wall seconds, resource usage from os.wait4, exit status).

    stderr (and stdout, unless stdout_path names a file to write it to instead) goes to log_path.
    """
    with open(log_path, "ab") as log:
        log.write(("$ " + " ".join(argv) + "\n").encode())
        log.flush()
        out = open(stdout_path, "wb") if stdout_path else log
        try:
            start = time.perf_counter()
            proc = subprocess.Popen(argv, env=env, stdin=subprocess.DEVNULL, stdout=out,
                                    stderr=log)
            _, status, usage = os.wait4(proc.pid, 0)
            wall = time.perf_counter() - start
        finally:
            if stdout_path:
                out.close()
        proc.returncode = os.waitstatus_to_exitcode(status)  # already reaped: keep Popen quiet
    return wall, usage, proc.returncode


def measure(argv, env, log_path):
    """Run argv; return (wall seconds, peak RSS bytes, exit status). Output goes to log_path."""
    wall, usage, code = run_child(argv, env, log_path)
    return wall, usage.ru_maxrss * 1024, code  # ru_maxrss is in KiB on Linux


def tail(path, lines=20):
    try:
        with open(path, "rb") as f:
            return b"\n".join(f.read().splitlines()[-lines:]).decode(errors="replace")
    except OSError:
        return ""


# ---------------------------------------------------------------------------------------------
# a small PNG reader (8-bit grey/RGB/RGBA, not interlaced) to check a frame is not blank
# ---------------------------------------------------------------------------------------------

def png_stream(path):
    """Return (IHDR fields as a tuple, the decompressed IDAT stream: filtered scanlines)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise BenchError("%s is not a PNG" % path)
    pos, idat, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    return header, zlib.decompress(b"".join(idat))


def read_png(path):
    header, raw = png_stream(path)
    width, height, depth, colour, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace:
        raise BenchError("%s: unsupported PNG layout (depth %d, colour %d)" % (path, depth, colour))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        ftype = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if ftype == 1:
            for i in range(channels, stride):
                line[i] = (line[i] + line[i - channels]) & 255
        elif ftype == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif ftype == 3:
            for i in range(stride):
                left = line[i - channels] if i >= channels else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif ftype == 4:
            for i in range(stride):
                a = line[i - channels] if i >= channels else 0
                b = prev[i]
                c = prev[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def foreground_fraction(path):
    """Fraction of pixels whose colour differs from the top-left (background) pixel."""
    width, height, channels, rows = read_png(path)
    background = rows[0][:channels]
    differ = 0
    for row in rows:
        for x in range(0, width * channels, channels):
            if row[x:x + channels] != background:
                differ += 1
    return width, height, differ / float(width * height)


# ---------------------------------------------------------------------------------------------
# Xvfb
# ---------------------------------------------------------------------------------------------

def run_main(name, main):
    """Runs a benchmark's main(argv): a tool that fails to run is exit 1 with one line, ^C is 130."""
    try:
        sys.exit(main(sys.argv[1:]))
    except (BenchError, subprocess.CalledProcessError) as e:
        print("%s: error: %s" % (name, e), file=sys.stderr)
        sys.exit(1)
    except KeyboardInterrupt:
        sys.exit(130)


def prepare_model(model_arg, work):
    """The model to time: the given file, or a fresh benchmark model in `work`."""
    if model_arg:
        return os.path.abspath(model_arg)
    model = os.path.join(work, "bench.glb")
    subprocess.run([sys.executable, GENERATOR, "bench", model], check=True, stdout=subprocess.DEVNULL)
    return model


def build_floor(work):
    """Compile bench/osmesa_floor.cpp into work; return its path."""
    source = os.path.join(REPO, "bench", "osmesa_floor.cpp")
    binary = os.path.join(work, "osmesa_floor")
    flags = subprocess.run(["pkg-config", "--cflags", "--libs", "osmesa", "libpng", "tinygltf", "glm"], check=True,
                           capture_output=True, text=True).stdout.split()
    subprocess.run(["c++", "-O2", source, "-o", binary] + flags, check=True)
    return binary


def model_triangles(quatview, model, env):
    out = subprocess.run([quatview, "info", model, "--json"], env=env, check=True,
                         capture_output=True, text=True).stdout
    return int(json.loads(out)["triangles"])


def start_xvfb(log_path, screen="1280x1024x24"):
    """Start one Xvfb on a free display; return (Popen, ":N") once it accepts connections."""
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        raise BenchError("Xvfb not found (Debian package xvfb)")
    read_fd, write_fd = os.pipe()
    log = open(log_path, "ab")
    proc = subprocess.Popen([xvfb, "-displayfd", str(write_fd), "-screen", "0", screen,
                             "-nolisten", "tcp"], pass_fds=(write_fd,), stdin=subprocess.DEVNULL,
                            stdout=log, stderr=log)
    os.close(write_fd)
    number = b""
    with os.fdopen(read_fd, "rb") as pipe:   # Xvfb writes the display number when it is ready
        while not number.endswith(b"\n"):
            chunk = pipe.read(1)
            if not chunk:
                break
            number += chunk
    log.close()
    if not number.strip():
        proc.kill()
        proc.wait()
        raise BenchError("Xvfb did not start:\n" + tail(log_path))
    return proc, ":" + number.decode().strip()


def stop(proc):
    if proc and proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


# ---------------------------------------------------------------------------------------------
# machine description
# ---------------------------------------------------------------------------------------------

def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def package_version(name):
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", name], capture_output=True,
                             text=True, check=False)
        return out.stdout.strip() or "not installed"
    except OSError:
        return "unknown"


def machine_lines():
    return [
        "date: %s" % datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
        "machine: %d cores (nproc), %s, %s" % (os.cpu_count() or 0, cpu_model(), platform.release()),
        "Mesa: libosmesa6 %s (quatview), libgl1-mesa-dri %s (f3d via Xvfb GLX); f3d package %s"
        % (package_version("libosmesa6"), package_version("libgl1-mesa-dri"),
           package_version("f3d")),
        "load average at start: %s" % " ".join("%.2f" % x for x in os.getloadavg()),
    ]


# ---------------------------------------------------------------------------------------------
# main
# ---------------------------------------------------------------------------------------------

def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=7, help="timed runs of each tool (default 7)")
    p.add_argument("--size", default="512x512", help="image size WxH (default 512x512)")
    p.add_argument("--quatview", default=os.path.join(REPO, "build", "quatview"),
                   help="quatview binary (default: build/quatview in the repository)")
    p.add_argument("--f3d", default="f3d", help="f3d binary (default: f3d on PATH)")
    p.add_argument("--model", help="use this .glb instead of generating the bench model")
    p.add_argument("--keep-images", metavar="DIR",
                   help="copy the last image of each tool to DIR/quatview.png and DIR/f3d.png")
    p.add_argument("--breakdown", action="store_true",
                   help="also time quatview steps (start-up only, load, tiny render, ...) "
                        "and f3d's start-up, to show where the time goes")
    args = p.parse_args(argv)
    try:
        w, h = (int(v) for v in args.size.lower().split("x"))
        if w <= 0 or h <= 0:
            raise ValueError
    except ValueError:
        p.error("--size must be WxH, e.g. 512x512")
    if args.runs < 1:
        p.error("--runs must be at least 1")
    args.width, args.height = w, h
    return args


def summarise(name, samples):
    walls = [s[0] for s in samples]
    rss = [s[1] for s in samples]
    return {"tool": name, "runs": len(samples), "median": statistics.median(walls),
            "min": min(walls), "max": max(walls), "rss": statistics.median(rss) / MIB,
            "rss_min": min(rss) / MIB, "rss_max": max(rss) / MIB}


def print_table(rows, first="tool"):
    print("| %-40s | runs | median wall s | min s | max s | median peak RSS MiB |" % first)
    print("|%s|-----:|--------------:|------:|------:|--------------------:|" % ("-" * 42))
    for r in rows:
        print("| %-40s | %4d | %13.3f | %5.3f | %5.3f | %19.1f |"
              % (r["tool"], r["runs"], r["median"], r["min"], r["max"], r["rss"]))


def main(argv):
    args = parse_args(argv)
    quatview = os.path.abspath(args.quatview)
    if not os.access(quatview, os.X_OK):
        raise BenchError("quatview binary not found: %s (build it: cmake --build build)" % quatview)
    f3d = shutil.which(args.f3d)
    if not f3d:
        raise BenchError("f3d not found (Debian package f3d)")

    work = tempfile.mkdtemp(prefix="quatview-bench-")
    log_path = os.path.join(work, "bench.log")
    xvfb = None
    try:
        model = prepare_model(args.model, work)
        size_mb = os.path.getsize(model) / 1e6

        base_env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        xvfb, display = start_xvfb(log_path)
        f3d_env = dict(base_env, DISPLAY=display)

        q_png = os.path.join(work, "quatview.png")
        f_png = os.path.join(work, "f3d.png")
        o_png = os.path.join(work, "floor.png")
        size = "%dx%d" % (args.width, args.height)
        floor_binary = build_floor(work)
        triangles = model_triangles(quatview, model, base_env)
        tools = [
            ("quatview", [quatview, "render", model, "-o", q_png, "--size", size], base_env, q_png),
            # --dry-run: ignore any user f3d config file, so the defaults are what is measured
            ("f3d", [f3d, "--dry-run", "--output=" + f_png,
                     "--resolution=%d,%d" % (args.width, args.height), model], f3d_env, f_png),
            ("floor", [floor_binary, o_png, str(args.width), str(args.height), model], base_env, o_png),
        ]

        def run(tool):
            name, argv_, env, out = tool
            if os.path.exists(out):
                os.unlink(out)
            wall, rss, code = measure(argv_, env, log_path)
            if code != 0 or not os.path.isfile(out) or os.path.getsize(out) == 0:
                raise BenchError("%s failed (exit %d, output %s):\n$ %s\n%s"
                                 % (name, code, "present" if os.path.isfile(out) else "missing",
                                    " ".join(argv_), tail(log_path)))
            return wall, rss

        harness = measure(["/bin/true"], base_env, log_path)[1] / MIB

        print("# quatview render vs f3d --output")
        for line in machine_lines():
            print(line)
        print("model: %s (%.1f MB), image %s, %d timed runs each after 1 warm-up, alternating"
              % (os.path.basename(model) if args.model else "generate_models.py bench",
                 size_mb, size, args.runs))
        print("X server: one Xvfb on %s for all f3d runs (its start-up is not timed)" % display)
        print("commands:")
        for name, argv_, env, _ in tools:
            prefix = "DISPLAY=%s " % display if "DISPLAY" in env else "(no DISPLAY) "
            print("  %s%s" % (prefix, " ".join(argv_)))
        print()

        for tool in tools:          # warm-up: page cache, font cache, ...
            run(tool)
        samples = {t[0]: [] for t in tools}
        for i in range(args.runs):
            line = []
            for tool in tools:
                wall, rss = run(tool)
                samples[tool[0]].append((wall, rss))
                line.append("%s %.3f s %.1f MiB" % (tool[0], wall, rss / MIB))
            print("run %d/%d: %s" % (i + 1, args.runs, ", ".join(line)), flush=True)
        print()

        rows = [summarise("quatview render", samples["quatview"]),
                summarise("f3d --output (Xvfb)", samples["f3d"]),
                summarise("osmesa_floor (the file, %d triangles)" % triangles, samples["floor"])]
        print_table(rows)
        q, f, o = rows
        t_ratio, r_ratio = q["median"] / f["median"], q["rss"] / f["rss"]
        print()
        print("quatview/f3d wall time: %.2f (goal <= %.2f: %s)"
              % (t_ratio, TIME_GOAL, "met" if t_ratio <= TIME_GOAL else "NOT met"))
        print("quatview/f3d peak RSS:  %.2f (goal <= %.2f: %s)"
              % (r_ratio, RSS_GOAL, "met" if r_ratio <= RSS_GOAL else "NOT met"))
        print("floor/f3d wall time: %.2f, peak RSS: %.2f (the limit of any OSMesa renderer here)"
              % (o["median"] / f["median"], o["rss"] / f["rss"]))
        print("quatview/floor wall time: %.2f, peak RSS: %.2f" % (q["median"] / o["median"],
                                                               q["rss"] / o["rss"]))
        print("(peak RSS floor of this harness, /bin/true: %.1f MiB)" % harness)

        print()
        for name, path in (("quatview", q_png), ("f3d", f_png), ("floor", o_png)):
            w, h, frac = foreground_fraction(path)
            print("image %s: %dx%d, %.1f%% of pixels differ from the background" % (name, w, h,
                                                                                   100 * frac))
            if (w, h) != (args.width, args.height):
                raise BenchError("%s wrote a %dx%d image, not %s" % (name, w, h, size))
            if frac < 0.01:
                raise BenchError("%s wrote a blank frame (%s)" % (name, path))
        if args.keep_images:
            os.makedirs(args.keep_images, exist_ok=True)
            shutil.copyfile(q_png, os.path.join(args.keep_images, "quatview.png"))
            shutil.copyfile(f_png, os.path.join(args.keep_images, "f3d.png"))
            print("images kept in %s" % os.path.abspath(args.keep_images))

        if args.breakdown:
            breakdown(args, quatview, f3d, model, work, base_env, f3d_env, log_path)
    finally:
        stop(xvfb)
        shutil.rmtree(work, ignore_errors=True)
    return 0


def breakdown(args, quatview, f3d, model, work, base_env, f3d_env, log_path):
    """Time cumulative steps of quatview (and f3d's start-up) to show where the time goes."""
    tiny = os.path.join(work, "tiny.glb")
    subprocess.run([sys.executable, GENERATOR, "glb", tiny], check=True, stdout=subprocess.DEVNULL)
    out = os.path.join(work, "step.png")
    size = "%dx%d" % (args.width, args.height)
    steps = [
        ("quatview --version", [quatview, "--version"], base_env),
        ("quatview info MODEL", [quatview, "info", model], base_env),
        ("quatview render tiny.glb 16x16", [quatview, "render", tiny, "-o", out, "--size",
                                            "16x16"], base_env),
        ("quatview render tiny.glb " + size, [quatview, "render", tiny, "-o", out, "--size", size],
         base_env),
        ("quatview render MODEL 16x16", [quatview, "render", model, "-o", out, "--size", "16x16"],
         base_env),
        ("quatview render MODEL " + size, [quatview, "render", model, "-o", out, "--size", size],
         base_env),
        ("f3d --version", [f3d, "--version"], f3d_env),
        ("f3d --no-render MODEL", [f3d, "--dry-run", "--no-render", model], f3d_env),
    ]
    rows = []
    for name, argv_, env in steps:
        measure(argv_, env, log_path)   # warm-up
        samples = []
        for _ in range(args.runs):
            wall, rss, code = measure(argv_, env, log_path)
            if code != 0:
                raise BenchError("%s failed (exit %d):\n%s" % (name, code, tail(log_path)))
            samples.append((wall, rss))
        rows.append(summarise(name, samples))
    print()
    print("## breakdown (MODEL = the bench model; each quatview row adds one thing to the row above)")
    print_table(rows, first="step")


if __name__ == "__main__":
    run_main("render_vs_f3d", main)
