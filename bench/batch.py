#!/usr/bin/env python3
"""100 snapshots in one `quatview render --batch` against 100 single quatview runs and 100 f3d runs.

Ten generated models (assets/generate_models.py and tests/pbr/models.py) at ten turns about +Y each
(36 degrees apart), 512x512, side by side in one run: each round times the three rows in a rotating
order, so machine noise hits them alike. Every batch PNG must be byte-identical to the single run's
(checked in the first round), and none blank. Prints Markdown tables; exit 0 whether or not a goal is
met (bench/README.md). Standard library only, plus f3d and Xvfb (Debian packages f3d, xvfb).

usage: bench/batch.py [--runs N] [--size WxH] [--quatview PATH] [--f3d PATH] [--keep DIR]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_vs_f3d as rvf  # noqa: E402  (run_child, start_xvfb, stop, machine_lines, foreground_fraction)
import turntable as tt  # noqa: E402  (cpu_busy_seconds, own_cpu_seconds, loadavg_text)
from render_vs_f3d import BenchError, MIB  # noqa: E402

REPO = rvf.REPO
PBR_MODELS = ["textured_lit_sphere.gltf", "unlit_sphere.gltf", "emissive_sphere.gltf", "mirror_sphere.gltf",
              "grid_orange.gltf"]
SCENE_MODELS = ["quatview_axes.gltf", "hierarchy_textured.gltf", "letter_f.glb", "cameras.gltf", "bench_100k.glb"]
TURNS = [36 * k for k in range(10)]
GOAL_F3D, GOAL_SINGLE = 10.0, 5.0


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=3, help="rounds, each timing all three rows (default 3)")
    p.add_argument("--size", default="512x512")
    p.add_argument("--quatview", default=os.path.join(REPO, "build", "quatview"))
    p.add_argument("--f3d", default=shutil.which("f3d") or "f3d")
    p.add_argument("--keep", help="keep the models, jobs and images in this folder")
    return p.parse_args(argv)


def python_with_numpy():
    """tests/pbr/models.py needs numpy (Debian's python3-numpy): this Python, or the system's."""
    for python in (sys.executable, "/usr/bin/python3"):
        if subprocess.run([python, "-c", "import numpy"], stderr=subprocess.DEVNULL).returncode == 0:
            return python
    raise BenchError("no Python with numpy for tests/pbr/models.py (Debian package python3-numpy)")


def make_models(folder):
    subprocess.run([sys.executable, os.path.join(REPO, "assets", "generate_models.py"), "all", folder], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run([python_with_numpy(), os.path.join(REPO, "tests", "pbr", "models.py"), os.path.join(folder, "pbr")],
                   check=True, stdout=subprocess.DEVNULL)
    models = [os.path.join(folder, m) for m in SCENE_MODELS] + [os.path.join(folder, "pbr", m) for m in PBR_MODELS]
    for m in models:
        if not os.path.exists(m):
            raise BenchError("model not generated: " + m)
    return models


def snapshots(models, folder):
    """(model, turn, output) for the 100 snapshots, model by model."""
    return [(m, turn, os.path.join(folder, "%02d_%03d.png" % (i, turn))) for i, m in enumerate(models) for turn in TURNS]


def timed(argvs, env, log, stdin_path=None):
    """Runs each argv in turn; returns (total wall s, largest peak RSS bytes, CPU s)."""
    total, peak, cpu = 0.0, 0, 0.0
    for argv in argvs:
        if stdin_path:
            argv = argv + ["--batch", stdin_path]
        wall, usage, code = rvf.run_child(argv, env, log)
        if code != 0:
            raise BenchError("%s exited %d:\n%s" % (" ".join(argv), code, rvf.tail(log)))
        total += wall
        peak = max(peak, usage.ru_maxrss * 1024)
        cpu += usage.ru_utime + usage.ru_stime
    return total, peak, cpu


def main(argv):
    args = parse_args(argv)
    quatview, f3d = os.path.abspath(args.quatview), args.f3d
    if not os.access(quatview, os.X_OK):
        raise BenchError("no quatview at %s (build it first)" % quatview)
    if not shutil.which(f3d):
        raise BenchError("f3d not found (Debian package f3d)")
    work = args.keep or tempfile.mkdtemp(prefix="quatview-batch-bench-")
    os.makedirs(work, exist_ok=True)
    log = os.path.join(work, "log.txt")
    width, height = args.size.split("x")
    models = make_models(os.path.join(work, "models"))
    out = {row: os.path.join(work, row) for row in ("batch", "single", "f3d")}
    for folder in out.values():
        os.makedirs(folder, exist_ok=True)

    jobs = os.path.join(work, "jobs.jsonl")
    with open(jobs, "w") as f:
        for model, turn, png in snapshots(models, out["batch"]):
            f.write(json.dumps({"model": model, "output": png, "axis-angle": "0,1,0,%d" % turn}) + "\n")
    base_env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    rows = {
        "batch": lambda env: timed([[quatview, "render", "--size", args.size]], env, log, jobs),
        "single": lambda env: timed([[quatview, "render", m, "--size", args.size, "--axis-angle", "0,1,0,%d" % t,
                                      "-o", png] for m, t, png in snapshots(models, out["single"])], env, log),
        "f3d": lambda env: timed([[f3d, "--dry-run", "--output=" + png, "--resolution=%s,%s" % (width, height),
                                   "--camera-azimuth-angle=%d" % t, m] for m, t, png in snapshots(models, out["f3d"])],
                                 env, log),
    }
    names = {"batch": "`quatview render --batch` (1 process)", "single": "`quatview render` x 100",
             "f3d": "`f3d --output` x 100 (Xvfb)"}

    xvfb, display = rvf.start_xvfb(log)
    try:
        envs = {"batch": base_env, "single": base_env, "f3d": dict(base_env, DISPLAY=display)}
        print("\n".join(rvf.machine_lines()))
        print("warm-up round (not counted) ...", file=sys.stderr)
        for row in rows:
            rows[row](envs[row])
        samples = {row: [] for row in rows}
        order = list(rows)
        for r in range(args.runs):
            busy0, own0, t0 = tt.cpu_busy_seconds(), tt.own_cpu_seconds(), time.perf_counter()
            for row in order:
                samples[row].append(rows[row](envs[row]))
            other = max(0.0, (tt.cpu_busy_seconds() - busy0 - (tt.own_cpu_seconds() - own0)) / (time.perf_counter() - t0))
            print("round %d: order %s, other work used %.2f cores, load average %s"
                  % (r + 1, ",".join(order), other, tt.loadavg_text()), file=sys.stderr)
            order = order[1:] + order[:1]
    finally:
        rvf.stop(xvfb)

    differ = [png for (_, _, png), (_, _, single) in zip(snapshots(models, out["batch"]), snapshots(models, out["single"]))
              if open(png, "rb").read() != open(single, "rb").read()]
    if differ:
        raise BenchError("%d batch images differ from their single renders, e.g. %s" % (len(differ), differ[0]))
    for i in range(len(models)):  # one view of each model, each tool
        for row in ("batch", "f3d"):
            png = snapshots(models, out[row])[i * len(TURNS) + 1][2]
            if rvf.foreground_fraction(png)[2] < 0.01:
                raise BenchError("blank image: " + png)

    print("load average at the end: %s" % tt.loadavg_text())
    print("\n| run (100 snapshots, %s) | rounds | median wall s | min s | max s | ms a snapshot | "
          "peak RSS MiB | CPU s |" % args.size)
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    median = {}
    for row in rows:
        walls = [s[0] for s in samples[row]]
        median[row] = statistics.median(walls)
        print("| %s | %d | %.3f | %.3f | %.3f | %.1f | %.1f | %.2f |"
              % (names[row], len(walls), median[row], min(walls), max(walls), median[row] * 10,
                 statistics.median(s[1] for s in samples[row]) / MIB, statistics.median(s[2] for s in samples[row])))
    print("\n| speed-up of the batch | measured | goal | met? |")
    print("|---|---:|---:|---|")
    for row, goal in (("f3d", GOAL_F3D), ("single", GOAL_SINGLE)):
        ratio = median[row] / median["batch"]
        print("| over %s | %.1fx | >= %.0fx | %s |" % (names[row], ratio, goal, "yes" if ratio >= goal else "**no**"))
    print("\nAll %d batch images are byte-identical to the single renders." % len(snapshots(models, out["batch"])))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    rvf.run_main("batch.py", main)
