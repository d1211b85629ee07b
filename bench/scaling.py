#!/usr/bin/env python3
"""Benchmark: how quatview and f3d scale with triangles, image size and frame count.

Three sweeps, each point timed side by side (quatview, f3d, quatview, f3d, ... in one run):
  triangles  the bumpy torus of bench/make_models.py at 10k, 30k, 100k, 300k, 1M and 4M triangles,
             rendered at 512x512; beside it `quatview info` and a bare tinygltf parse of the same file
             (bench/tinygltf_parse.cpp, the loader's reference);
  size       the 100k model at 256, 512, 1024, 2048 and 4096 pixels square;
  frames     the 100k model as a turntable of 1, 10 and 100 frames (--frame-counts) at 512x512: one quatview process
             (`--turntable N`) against N f3d processes (f3d has no turntable), their times summed.
Per point: the median wall time (fork to reap) and the median peak RSS (ru_maxrss from wait4) of
--runs runs after one warm-up. f3d runs under one Xvfb started before the sweeps, as in
bench/render_vs_f3d.py. Prints Markdown tables and draws docs/images/scaling.png (matplotlib).

This is a benchmark, not a test: exit 0 whatever the figures, nonzero when a tool fails to run or
writes a blank image. Python 3 standard library, numpy (make_models.py) and matplotlib.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_vs_f3d as rvf  # noqa: E402  (measure, start_xvfb, stop, machine_lines, foreground_fraction)
from render_vs_f3d import BenchError, MIB  # noqa: E402

REPO = rvf.REPO
MAKE_MODELS = os.path.join(REPO, "bench", "make_models.py")
SIZES = [256, 512, 1024, 2048, 4096]
# The series bench/make_models.py writes (not imported: numpy would raise this process's RSS, which
# every child's ru_maxrss includes until its exec).
SERIES = [("10k", 10_000), ("30k", 30_000), ("100k", 100_000), ("300k", 300_000), ("1m", 1_000_000),
          ("4m", 4_000_000)]


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--runs", type=int, default=3, help="timed runs per point (default 3)")
    p.add_argument("--quatview", default=os.path.join(REPO, "build", "quatview"))
    p.add_argument("--tinygltf-parse", default=os.path.join(REPO, "build", "bench", "tinygltf_parse"),
                   help="the bare-parse reference (cmake --build build --target tinygltf_parse)")
    p.add_argument("--f3d", default=shutil.which("f3d") or "f3d")
    p.add_argument("--models", help="folder for the generated models (kept; reused when present)")
    p.add_argument("--sweeps", default="triangles,size,frames", help="comma-separated: triangles,size,frames")
    p.add_argument("--frame-counts", default="1,10,100", help="turntable lengths of the frames sweep")
    p.add_argument("--max-triangles", type=int, default=4_000_000, help="leave out bigger series models")
    p.add_argument("--plot", default=os.path.join(REPO, "docs", "images", "scaling.png"))
    p.add_argument("--keep-images", help="copy each point's last images here")
    return p.parse_args(argv)


class Bench:
    """Runs children in a work folder, one log; every run must exit 0."""

    def __init__(self, args, work):
        self.args, self.work = args, work
        self.log = os.path.join(work, "log.txt")
        self.env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
        self.f3d_env = None

    def time(self, argv, env=None):
        wall, rss, code = rvf.measure(argv, env or self.env, self.log)
        if code != 0:
            raise BenchError("%s exited %d:\n%s" % (" ".join(argv), code, rvf.tail(self.log)))
        return wall, rss

    def points(self, runners):
        """runners: {name: function() -> (wall, rss)}. One warm-up each, then --runs alternating rounds."""
        for run in runners.values():
            run()
        samples = {name: [] for name in runners}
        for _ in range(self.args.runs):
            for name, run in runners.items():
                samples[name].append(run())
        return {name: (statistics.median(w for w, _ in s), statistics.median(r for _, r in s))
                for name, s in samples.items()}

    def check_image(self, path, label):
        _, _, fraction = rvf.foreground_fraction(path)
        if fraction < 0.01:
            raise BenchError("%s wrote a blank image: %s" % (label, path))
        if self.args.keep_images:
            os.makedirs(self.args.keep_images, exist_ok=True)
            shutil.copy(path, os.path.join(self.args.keep_images, label + ".png"))

    def quatview_render(self, model, size, frames=0):
        out = os.path.join(self.work, "q_%03d.png" if frames else "q.png")
        argv = [self.args.quatview, "render", model, "-o", out, "--size", "%dx%d" % (size, size)]
        if frames:
            argv += ["--turntable", str(frames)]
        return self.time(argv)

    def f3d_render(self, model, size, runs=1):
        out = os.path.join(self.work, "f.png")
        total, peak = 0.0, 0
        for _ in range(runs):
            wall, rss = self.time([self.args.f3d, "--dry-run", "--output=" + out, "--resolution=%d,%d" % (size, size),
                                   model], self.f3d_env)
            total, peak = total + wall, max(peak, rss)
        return total, peak


def models(args, folder):
    """{triangles: path} of the series, generated into folder unless already there."""
    os.makedirs(folder, exist_ok=True)
    out = {}
    for name, triangles in SERIES:
        if triangles > args.max_triangles:
            continue
        path = os.path.join(folder, "series_%s.glb" % name)
        if not os.path.exists(path):
            subprocess.run([sys.executable, MAKE_MODELS, "surface", path, "--triangles", str(triangles)], check=True,
                           stdout=subprocess.DEVNULL)
        out[triangles] = path
    return out


def ratio(a, b):
    return "%.2f" % (a / b) if b else "-"


def triangles_sweep(bench, series):
    rows = []
    for triangles, model in series.items():
        runners = {"quatview": lambda m=model: bench.quatview_render(m, 512),
                   "f3d": lambda m=model: bench.f3d_render(m, 512),
                   "info": lambda m=model: bench.time([bench.args.quatview, "info", m])}
        if os.path.exists(bench.args.tinygltf_parse):
            runners["tinygltf"] = lambda m=model: bench.time([bench.args.tinygltf_parse, m])
        result = bench.points(runners)
        bench.check_image(os.path.join(bench.work, "q.png"), "quatview_%d" % triangles)
        bench.check_image(os.path.join(bench.work, "f.png"), "f3d_%d" % triangles)
        rows.append((triangles, result))
        print("  %d triangles: %s" % (triangles, fmt(result)), file=sys.stderr)
    return rows


def size_sweep(bench, model):
    rows = []
    for size in SIZES:
        result = bench.points({"quatview": lambda s=size: bench.quatview_render(model, s),
                               "f3d": lambda s=size: bench.f3d_render(model, s)})
        bench.check_image(os.path.join(bench.work, "q.png"), "quatview_%dpx" % size)
        bench.check_image(os.path.join(bench.work, "f.png"), "f3d_%dpx" % size)
        rows.append((size, result))
        print("  %d px: %s" % (size, fmt(result)), file=sys.stderr)
    return rows


def frames_sweep(bench, model):
    rows = []
    for frames in [int(n) for n in bench.args.frame_counts.split(",")]:
        result = bench.points({"quatview": lambda n=frames: bench.quatview_render(model, 512, n),
                               "f3d": lambda n=frames: bench.f3d_render(model, 512, n)})
        bench.check_image(os.path.join(bench.work, "q_%03d.png" % (frames - 1)), "quatview_%dframes" % frames)
        rows.append((frames, result))
        print("  %d frames: %s" % (frames, fmt(result)), file=sys.stderr)
    return rows


def fmt(result):
    return ", ".join("%s %.3f s %.0f MiB" % (name, wall, rss / MIB) for name, (wall, rss) in result.items())


def table(title, first, rows, names):
    print("\n### %s\n" % title)
    header = "| %s | " % first + " | ".join("%s s | %s MiB" % (n, n) for n in names)
    header += " | quatview/f3d time | quatview/f3d RSS |"
    if "tinygltf" in names:
        header += " info/tinygltf time | info/tinygltf RSS |"
    print(header)
    print("|" + "---:|" * (header.count("|") - 1))
    for key, result in rows:
        cells = ["%.3f | %.1f" % (result[n][0], result[n][1] / MIB) for n in names]
        line = "| %s | %s | %s | %s |" % (format(key, ","), " | ".join(cells), ratio(result["quatview"][0],
                                                                                    result["f3d"][0]),
                                          ratio(result["quatview"][1], result["f3d"][1]))
        if "tinygltf" in names:
            line += " %s | %s |" % (ratio(result["info"][0], result["tinygltf"][0]),
                                    ratio(result["info"][1], result["tinygltf"][1]))
        print(line)


def plot(path, sweeps):
    """Draws in a forked child: matplotlib in this process would raise the RSS the next children report."""
    pid = os.fork()
    if pid == 0:
        try:
            draw(path, sweeps)
        finally:
            os._exit(0)
    os.waitpid(pid, 0)


def draw(path, sweeps):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    axes_titles = {"triangles": "triangles (512x512)", "size": "image side, pixels (100k triangles)",
                   "frames": "turntable frames (100k, 512x512; f3d: one process a frame)"}
    fig, axes = plt.subplots(2, len(sweeps), figsize=(5 * len(sweeps), 8), squeeze=False)
    styles = {"quatview": "o-", "f3d": "s--", "info": "^-", "tinygltf": "v:"}
    labels = {"quatview": "quatview render", "f3d": "f3d", "info": "quatview info", "tinygltf": "bare tinygltf parse"}
    for column, (sweep, rows) in enumerate(sweeps.items()):
        xs = [key for key, _ in rows]
        for name in rows[0][1]:
            axes[0][column].plot(xs, [r[name][0] for _, r in rows], styles[name], label=labels[name])
            axes[1][column].plot(xs, [r[name][1] / MIB for _, r in rows], styles[name], label=labels[name])
        for row, unit in ((0, "wall time, s"), (1, "peak RSS, MiB")):
            ax = axes[row][column]
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(axes_titles[sweep])
            ax.set_ylabel(unit)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=8)
    fig.suptitle("quatview and f3d side by side (medians)", fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path + ".part.png", dpi=80)
    os.replace(path + ".part.png", path)


def main(argv):
    args = parse_args(argv)
    for tool in (args.quatview, args.f3d):
        if not shutil.which(tool) and not os.access(tool, os.X_OK):
            raise BenchError("not found: %s" % tool)
    work = tempfile.mkdtemp(prefix="quatview-scaling-")
    xvfb = None
    try:
        bench = Bench(args, work)
        series = models(args, args.models or os.path.join(work, "models"))
        print("\n".join("- " + line for line in rvf.machine_lines()))
        print("- harness floor (peak RSS `/bin/true` reports, inherited from this process): %.1f MiB"
              % (bench.time(["/bin/true"])[1] / MIB))
        xvfb, display = rvf.start_xvfb(bench.log, screen="4160x4160x24")
        bench.f3d_env = dict(bench.env, DISPLAY=display)
        wanted = args.sweeps.split(",")
        sweeps = {}
        middle = series.get(100_000) or next(iter(series.values()))
        titles = {"triangles": ("Time and peak RSS against triangles (512x512)", "triangles"),
                  "size": ("Against image size (100k triangles)", "pixels a side"),
                  "frames": ("Against frame count (100k triangles, 512x512; f3d: N processes)", "frames")}
        runs = {"triangles": lambda: triangles_sweep(bench, series), "size": lambda: size_sweep(bench, middle),
                "frames": lambda: frames_sweep(bench, middle)}
        for sweep in ("triangles", "size", "frames"):
            if sweep not in wanted:
                continue
            sweeps[sweep] = runs[sweep]()
            table(*titles[sweep], sweeps[sweep], list(sweeps[sweep][0][1]))
            sys.stdout.flush()
            plot(args.plot, sweeps)  # after every sweep: an interrupted run keeps what it measured
        print("\n- load average at the end: %s" % " ".join("%.2f" % x for x in os.getloadavg()))
        print("- plot: %s" % args.plot)
    finally:
        rvf.stop(xvfb)
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    rvf.run_main("scaling.py", main)
