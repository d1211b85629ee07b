#!/usr/bin/env python3
"""Benchmark: what image-based light costs a snapshot, side by side in one run.

  bench/light_cost.py --quatview build/quatview [--baseline OLD/quatview] [--runs 11]

Renders the generated ~100k-triangle benchmark model at 512x512, alternating runs of:
  - the baseline binary (a build of quatview before PBR, fixed Lambert light), when given;
  - quatview with the bundled studio environment (the default);
  - quatview with --environment none (punctual/default lights only);
and reports median wall time and peak RSS of each, and the ratios to the baseline (goal: the default
within +20% of it). Then a user HDR of 2048x1024 (written by the script): the first render with a cold
cache ($XDG_CACHE_HOME in a scratch folder) and a cached one, against --environment none, to show the
prefilter's cost (goal: ready in under 2 s the first time). Standard library only.
"""
import argparse
import math
import os
import statistics
import struct
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_vs_f3d import MIB, machine_lines, measure, prepare_model, run_main  # noqa: E402


def write_hdr(path, width, height):
    """A sky-like equirectangular Radiance HDR (flat scanlines): bright zenith, a sun, a dark ground."""
    rows = []
    for j in range(height):
        theta = math.pi * (j + 0.5) / height
        for i in range(width):
            phi = 2 * math.pi * (i + 0.5) / width
            y = math.cos(theta)
            sun = 40.0 if abs(theta - 0.8) < 0.05 and abs(phi - 1.0) < 0.05 else 0.0
            v = (0.2 + 0.8 * max(y, 0.0)) if y > 0 else 0.1
            r, g, b = v + sun, v + sun, v * 1.2 + sun
            m = max(r, g, b)
            f, e = math.frexp(m)
            s = f * 256.0 / m
            rows.append(bytes((min(255, int(r * s)), min(255, int(g * s)), min(255, int(b * s)), e + 128)))
    with open(path, "wb") as f:
        f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (height, width))
        f.write(b"".join(rows))


def row(name, samples):
    walls = [s[0] for s in samples]
    rss = [s[1] for s in samples]
    return name, statistics.median(walls), min(walls), max(walls), statistics.median(rss) / MIB


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quatview", required=True)
    parser.add_argument("--baseline", help="a quatview binary from before image-based light")
    parser.add_argument("--runs", type=int, default=11)
    parser.add_argument("--model")
    args = parser.parse_args(argv)
    work = tempfile.mkdtemp(prefix="quatview-light-")
    log = os.path.join(work, "log.txt")
    model = prepare_model(args.model, work)
    out = os.path.join(work, "out.png")
    env = dict(os.environ, XDG_CACHE_HOME=os.path.join(work, "cache"))
    env.pop("DISPLAY", None)
    base = ["render", model, "--size", "512x512", "-o", out]
    tools = []
    if args.baseline:
        tools.append(("baseline (Lambert, before PBR)", [args.baseline] + base))
    tools.append(("quatview (studio environment)", [args.quatview] + base))
    tools.append(("quatview --environment none", [args.quatview] + base + ["--environment", "none"]))
    samples = {name: [] for name, _ in tools}
    for name, argv in tools:  # warm-up
        measure(argv, env, log)
    for _ in range(args.runs):
        for name, argv in tools:
            wall, rss, code = measure(argv, env, log)
            if code != 0:
                raise SystemExit("%s failed (exit %d); see %s" % (name, code, log))
            samples[name].append((wall, rss))
    print("\n".join(machine_lines()))
    print("\n| run | median wall s | min s | max s | median peak RSS MiB |\n|---|---:|---:|---:|---:|")
    rows = [row(name, samples[name]) for name, _ in tools]
    for r in rows:
        print("| %s | %.3f | %.3f | %.3f | %.1f |" % r)
    if args.baseline:
        b = rows[0]
        for r in rows[1:]:
            print("\n%s / baseline: wall %.2f, RSS %.2f" % (r[0], r[1] / b[1], r[4] / b[4]))
    hdr = os.path.join(work, "sky_2048x1024.hdr")
    write_hdr(hdr, 2048, 1024)
    cold = []
    for k in range(3):
        cache = os.path.join(work, "cold%d" % k)
        wall, rss, code = measure([args.quatview] + base + ["--environment", hdr], dict(env, XDG_CACHE_HOME=cache), log)
        if code != 0:
            raise SystemExit("HDR render failed; see %s" % log)
        cold.append((wall, rss))
    warm = [measure([args.quatview] + base + ["--environment", hdr], dict(env, XDG_CACHE_HOME=os.path.join(work, "cold0")),
                    log)[:2] for _ in range(5)]
    none = samples["quatview --environment none"]
    print("\n| user HDR 2048x1024 | median wall s | median peak RSS MiB |\n|---|---:|---:|")
    for name, s in (("first render (cold cache: decode + prefilter)", cold), ("cached", warm), ("--environment none", none)):
        print("| %s | %.3f | %.1f |" % (name, statistics.median(x[0] for x in s), statistics.median(x[1] for x in s) / MIB))
    print("\nprefilter and cache write: %.3f s" % (statistics.median(x[0] for x in cold) - statistics.median(x[0] for x in none)))
    return 0


if __name__ == "__main__":
    run_main("light_cost", main)
