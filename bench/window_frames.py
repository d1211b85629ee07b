#!/usr/bin/env python3
"""Frame times of the real window: record a drag on the ~100k-triangle benchmark model, then replay
it with `quatview view --replay REC --benchmark` (vsync off) and report the mean and 99th percentile
frame time quatview prints. A benchmark, not a test: it prints numbers and exits 0 unless a tool fails.

    python3 bench/window_frames.py [--runs 5] [--size 1280x720] [--screen 1920x1080x24] [--moves 240]
                                   [--quatview build/quatview] [--model FILE] [--keep DIR] [--no-floor]

Each step runs in its own `xvfb-run -a` X server (llvmpipe renders, as in CI). The recording is made
live: xdotool presses the left button, moves the real pointer around a circle (one move per drawn
frame: the next move is sent once quatview waits for input again), releases it and presses Q.
The floor row replays the same recording on the 36-triangle letter F (`generate_models.py glb`): what
a frame costs without the mesh (the window's clear, scale-up, HUD and swap through Xvfb).
Needs xvfb-run and xdotool; the Python standard library only.
"""
import argparse
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DRAFTS = re.compile(r"draft frames: (\d+) \(([^)]*)\), mean ([\d.]+) ms")
SUMMARY = re.compile(r"frames: (\d+), mean frame time: ([\d.]+) ms, 99th percentile: ([\d.]+) ms, max: ([\d.]+) ms")


def wait_idle(pid, timeout=30, timed=False):
    """Until quatview's main thread sits in glfwWaitEvents' poll() (x86-64 Linux; else a pause).
    `timed`: or in glfwWaitEventsTimeout's ppoll(), where it waits out the settle delay after a draft,
    so that the next move of a drag comes before the full frame, as it does from a moving hand."""
    deadline = time.monotonic() + timeout
    seen = 0
    while time.monotonic() < deadline:
        try:
            f = Path(f"/proc/{pid}/syscall").read_text().split()
        except OSError:
            return
        if os.uname().machine != "x86_64" or not f or not (f[0] == "running" or f[0].isdigit()):
            time.sleep(0.25)
            return
        idle = len(f) >= 4 and f[0] == "7" and int(f[2], 16) >= 2 and int(f[3], 16) & 0xFFFFFFFF == 0xFFFFFFFF
        idle = idle or (timed and len(f) >= 3 and f[0] == "271" and int(f[2], 16) >= 2)
        seen = seen + 1 if idle else 0
        if seen >= 2:
            return
        time.sleep(0.002)
    raise SystemExit("window_frames: quatview did not become idle")


def record(args):
    """Runs inside xvfb-run: the live session that writes the recording."""
    w, h = map(int, args.size.split("x"))
    proc = subprocess.Popen([args.quatview, "view", args.model, "--size", args.size, "--record", args.record],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        wid = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--pid", str(proc.pid),
                              "--name", "^quatview - "], capture_output=True, text=True, timeout=30).stdout.split()[0]
        time.sleep(0.5)
        wait_idle(proc.pid)

        def xdo(*a, timed=False):
            subprocess.run(["xdotool", *map(str, a)], check=True)
            wait_idle(proc.pid, timed=timed)
        cx, cy, r = w / 2, h / 2, 0.3 * min(w, h)
        xdo("mousemove", "--window", wid, round(cx + r), round(cy))
        xdo("mousedown", "1")
        for i in range(1, args.moves + 1):  # once and a half around the circle: the model tumbles
            a = 3 * math.pi * i / args.moves
            xdo("mousemove", "--window", wid, round(cx + r * math.cos(a)), round(cy - r * math.sin(a)), timed=True)
        xdo("mouseup", "1")
        subprocess.run(["xdotool", "keydown", "--window", wid, "q"], check=True)
        out, err = proc.communicate(timeout=30)
        subprocess.run(["xdotool", "keyup", "q"])
        if proc.returncode != 0:
            raise SystemExit(f"window_frames: the recording session failed ({proc.returncode}): {err}")
    finally:
        if proc.poll() is None:
            proc.kill()
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--size", default="1280x720", help="the recorded window (default 1280x720)")
    p.add_argument("--screen", default="1920x1080x24", help="the Xvfb screen (default 1920x1080x24)")
    p.add_argument("--moves", type=int, default=240, help="pointer moves in the drag (default 240)")
    p.add_argument("--quatview", default=str(REPO / "build" / "quatview"))
    p.add_argument("--model", help="default: a fresh `assets/generate_models.py bench` model")
    p.add_argument("--keep", help="copy the recording here")
    p.add_argument("--no-floor", action="store_true", help="leave out the replay on the 36-triangle model")
    p.add_argument("--record", help=argparse.SUPPRESS)  # internal: record into this file, in this X server
    args = p.parse_args()
    args.quatview = str(Path(args.quatview).resolve())
    if args.record:
        return record(args)
    for tool in ("xvfb-run", "xdotool"):
        if not shutil.which(tool):
            raise SystemExit(f"window_frames: {tool} is missing (Debian: xvfb xauth xdotool)")
    xvfb = ["xvfb-run", "-a", "-s", f"-screen 0 {args.screen}"]
    with tempfile.TemporaryDirectory(prefix="quatview-window-bench-") as tmp:
        tmp = Path(tmp)
        if not args.model:
            args.model = str(tmp / "bench.glb")
            subprocess.run([sys.executable, str(REPO / "assets" / "generate_models.py"), "bench", args.model],
                           check=True, stdout=subprocess.DEVNULL)
        rec = tmp / "drag.json"
        subprocess.run([*xvfb, sys.executable, __file__, "--record", str(rec), "--quatview", args.quatview,
                        "--model", args.model, "--size", args.size, "--moves", str(args.moves)], check=True)
        if args.keep:
            Path(args.keep).mkdir(parents=True, exist_ok=True)
            shutil.copy(rec, Path(args.keep) / "drag.json")
        info = subprocess.run([args.quatview, "info", args.model], capture_output=True, text=True).stdout
        triangles = re.search(r"triangles: (\d+)", info)
        print(f"model: {args.model} ({triangles.group(1) if triangles else '?'} triangles), "
              f"window {args.size} on a {args.screen} Xvfb, llvmpipe, vsync off")
        replays = [("HUD on", args.model, []), ("--no-hud", args.model, ["--no-hud"])]
        if not args.no_floor:
            tiny = str(tmp / "letter_f.glb")
            subprocess.run([sys.executable, str(REPO / "assets" / "generate_models.py"), "glb", tiny], check=True,
                           stdout=subprocess.DEVNULL)
            replays += [("floor: 36 triangles, HUD on", tiny, []), ("floor: 36 triangles, --no-hud", tiny, ["--no-hud"])]
        results = {label: [] for label, _, _ in replays}
        for run in range(args.runs):  # the replays alternate, so the machine's load hits them alike
            for label, model, flags in replays:
                rows = results[label]
                out = subprocess.run([*xvfb, args.quatview, "view", model, "--replay", str(rec), "--benchmark",
                                      *flags], capture_output=True, text=True, timeout=600)
                m = SUMMARY.search(out.stdout)
                if out.returncode != 0 or not m:
                    raise SystemExit(f"window_frames: the replay failed ({out.returncode}):\n{out.stdout}{out.stderr}")
                d = DRAFTS.search(out.stdout)  # absent before drafts existed (a baseline binary)
                rows.append((int(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(4)),
                             int(d.group(1)) if d else 0, float(d.group(3)) if d else float("nan")))
                print(f"  {label:9} run {run + 1}: {m.group(0)}" + (f"; {d.group(0)}" if d else ""))
        print()
        print("| replay | frames | mean frame time (median of runs) | 99th percentile (median) | "
              "99th percentile (worst run) | drafts | mean draft frame (median) |")
        print("| --- | --- | --- | --- | --- | --- | --- |")
        for label, rows in results.items():
            print(f"| {label} | {rows[0][0]} | {statistics.median(r[1] for r in rows):.2f} ms "
                  f"(runs {min(r[1] for r in rows):.2f}-{max(r[1] for r in rows):.2f}) | "
                  f"{statistics.median(r[2] for r in rows):.2f} ms | {max(r[2] for r in rows):.2f} ms | "
                  f"{rows[0][4]} | {statistics.median(r[5] for r in rows):.2f} ms |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
