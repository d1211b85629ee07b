#!/usr/bin/env python3
"""Benchmark: what the ground grid and the wireframe overlay cost a frame, side by side.

  bench/overlay_cost.py --quatview build/quatview [--runs 7] [--frames 24] [--size 512x512] [--model FILE]

Renders a turntable of --frames frames of the generated ~100k-triangle benchmark model (one process,
one context, so the frames dominate the start-up) in four variants, alternating run by run: plain,
--grid, --wireframe, --grid --wireframe. Prints the median wall and CPU time (user + system, from
wait4: less sensitive to the machine's other load than wall time) of each, and what each overlay adds
per frame over the plain run. Standard library only.
"""
import argparse
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_vs_f3d import BenchError, foreground_fraction, machine_lines, prepare_model, run_child, run_main  # noqa: E402

VARIANTS = [("plain", []), ("--grid", ["--grid"]), ("--wireframe", ["--wireframe"]),
            ("--grid --wireframe", ["--grid", "--wireframe"])]


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quatview", required=True)
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--frames", type=int, default=24)
    parser.add_argument("--size", default="512x512")
    parser.add_argument("--model")
    args = parser.parse_args(argv)
    work = tempfile.mkdtemp(prefix="quatview-overlays-")
    log = os.path.join(work, "log.txt")
    model = prepare_model(args.model, work)
    env = dict(os.environ, XDG_CACHE_HOME=os.path.join(work, "cache"))
    env.pop("DISPLAY", None)

    def argv_of(flags):
        out = os.path.join(work, "frame_%03d.png")
        return [args.quatview, "render", model, "--size", args.size, "--turntable", str(args.frames),
                "--axis-angle", "1,0,0,20", *flags, "-o", out]

    samples = {name: [] for name, _ in VARIANTS}
    for _, flags in VARIANTS:  # warm-up: the disk cache, the environment cache
        run_child(argv_of(flags), env, log)
    for _ in range(args.runs):
        for name, flags in VARIANTS:
            wall, usage, code = run_child(argv_of(flags), env, log)
            if code != 0:
                raise SystemExit("%s failed (exit %d); see %s" % (name, code, log))
            samples[name].append((wall, usage.ru_utime + usage.ru_stime))
            last = os.path.join(work, "frame_%03d.png" % (args.frames - 1))
            if not os.path.exists(last) or foreground_fraction(last) == 0:
                raise BenchError("%s wrote a missing or blank %s" % (name, last))
    print("\n".join(machine_lines()))
    print("\n%d runs of a %d-frame turntable at %s, alternating\n" % (args.runs, args.frames, args.size))
    print("| variant | median wall s | median CPU s | wall / plain | added per frame, wall ms | added per frame, CPU ms |")
    print("|---|---:|---:|---:|---:|---:|")
    plain_wall = statistics.median(s[0] for s in samples["plain"])
    plain_cpu = statistics.median(s[1] for s in samples["plain"])
    for name, _ in VARIANTS:
        wall = statistics.median(s[0] for s in samples[name])
        cpu = statistics.median(s[1] for s in samples[name])
        print("| %s | %.3f | %.3f | %.3f | %.1f | %.1f |" % (name, wall, cpu, wall / plain_wall,
                                                          1000 * (wall - plain_wall) / args.frames,
                                                          1000 * (cpu - plain_cpu) / args.frames))
    return 0


if __name__ == "__main__":
    run_main("overlay_cost", main)
