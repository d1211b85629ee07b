#!/usr/bin/env python3
"""Benchmark: the same snapshots by two quatview binaries, side by side in one run.

  bench/snapshot_ab.py --before OLD/quatview --after build/quatview [--runs 7] [--size 512x512] MODEL...

Renders each MODEL with each binary at --size, the two alternating run by run so that the machine's
load falls on both alike, and prints per model the median wall time and CPU time (user + sys, every
thread) of each, the after/before ratios, and whether the two images are the same bytes. Exits 1 when
an image differs. For a change that must leave renders alone and cost nothing ("no snapshot slower").
Standard library only.
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time


def timed(command):
    """(wall seconds, CPU seconds of the child) of one run; raises when it fails."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--before", required=True, help="the binary before the change")
    parser.add_argument("--after", required=True, help="the binary after it")
    parser.add_argument("--runs", type=int, default=7, help="runs of each binary per model (default 7)")
    parser.add_argument("--size", default="512x512", help="image size (default 512x512)")
    parser.add_argument("models", nargs="+", help="the models to render")
    args = parser.parse_args(argv)
    differ = 0
    with tempfile.TemporaryDirectory() as out:
        print("%-28s %9s %9s %6s %9s %9s %6s  %s" % ("model", "wall old", "wall new", "ratio", "cpu old",
                                                      "cpu new", "ratio", "image"))
        for model in args.models:
            times = {"before": [], "after": []}
            for run in range(args.runs):
                for which in ("before", "after") if run % 2 == 0 else ("after", "before"):
                    png = os.path.join(out, which + ".png")
                    times[which].append(timed([getattr(args, which), "render", model, "-o", png,
                                               "--size", args.size]))
            with open(os.path.join(out, "before.png"), "rb") as a, open(os.path.join(out, "after.png"), "rb") as b:
                same = a.read() == b.read()
            differ += not same
            med = {w: (statistics.median(t[0] for t in times[w]), statistics.median(t[1] for t in times[w]))
                   for w in times}
            print("%-28s %8.3fs %8.3fs %6.3f %8.3fs %8.3fs %6.3f  %s" % (
                os.path.basename(model)[:28], med["before"][0], med["after"][0], med["after"][0] / med["before"][0],
                med["before"][1], med["after"][1], med["after"][1] / med["before"][1],
                "same bytes" if same else "DIFFERS"), flush=True)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
