#!/usr/bin/env python3
"""The thumbnailer's watchdog during the PNG's write: a rename held back by slow_rename.so (LD_PRELOAD)
keeps the complete temporary `.OUT.png.XXXXXX` beside OUT.png when the --time-limit passes. The process
must end with exit 3 and its one line, and leave neither OUT.png nor any temporary in the folder."""
import argparse
import os
import shutil
import subprocess
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quatview", required=True)
    parser.add_argument("--shim", required=True, help="slow_rename.so")
    parser.add_argument("--model", required=True)
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()

    shutil.rmtree(args.workdir, ignore_errors=True)
    out_dir = os.path.join(args.workdir, "out")
    os.makedirs(out_dir)
    mark = os.path.join(args.workdir, "rename_started")
    env = dict(os.environ, LD_PRELOAD=args.shim, QUATVIEW_TEST_RENAME_MARK=mark,
               ASAN_OPTIONS=os.environ.get("ASAN_OPTIONS", "") + ":verify_asan_link_order=0")
    output = os.path.join(out_dir, "thumb.png")
    # 5 s: far more than drawing the axes model takes, far less than the shim's 60 s wait.
    run = subprocess.run([args.quatview, "thumbnail", args.model, output, "64", "--time-limit", "5"],
                         env=env, capture_output=True, text=True, timeout=60)
    failures = []
    if not os.path.exists(mark):
        failures.append("the watchdog ended the thumbnailer before the write (the shim never saw the rename)")
    if run.returncode != 3:
        failures.append(f"exit {run.returncode}, expected 3 (the documented watchdog status)")
    expected = f"quatview: error: {args.model}: the thumbnail took longer than 5 s (--time-limit)\n"
    if run.stderr != expected:
        failures.append(f"stderr {run.stderr!r}, expected {expected!r}")
    left = sorted(os.listdir(out_dir))
    if left:
        failures.append(f"the output folder holds {left}, expected nothing (no thumbnail, no temporary)")
    for failure in failures:
        print("FAIL:", failure)
    if not failures:
        print("ok: exit 3, one line, nothing left in", out_dir)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
