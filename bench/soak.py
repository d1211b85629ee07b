#!/usr/bin/env python3
"""A soak of the real window: minutes of random pointer, wheel, key and resize events on one model,
checking that the window stays alive and responsive and that its resident memory stops growing.

    python3 bench/soak.py [--minutes 10] [--seed 1] [--model FILE] [--quatview build/quatview]
                          [--size 1280x720] [--screen 1920x1080x24] [--probe-every 10] [--probe-bound 10]
                          [--quiet 1.5] [--csv RSS.csv] [--maps MAPS.csv] [--without-trim [LIB]]
                          [--kill-after SECONDS]

quatview runs in its own `xvfb-run -a` X server (llvmpipe renders, as in CI). The events come from a
random generator seeded by --seed, sent with xdotool: left, right and middle drags (some with Shift
held), wheel turns, the keys of the key table (the controls `quatview view --help` lists, which is
src/viewer/viewer_keys.cpp's table; never a key that quits, saves a screenshot or opens a browser) and
window resizes between 400x300 and 1600x1000, after a tour in the first minute that presses every key
once, picks the model twice and sets both extreme sizes (what a session fills once is filled before the
goal's baseline). Every --probe-every seconds the probe sets the window back to --size, presses Shift+R
(the view and display modes the window opened with), waits a second, presses S and
waits for quatview's `screenshot: PATH` line, at most --probe-bound seconds (the response time includes
the events still queued before it), then sends nothing for --quiet seconds and reads the checkpoint: the
memory of the idle window, after the frames and frees a burst of input set off. VmRSS (/proc/PID/status) is
sampled twice a second. With --maps each checkpoint is also split by mapping (/proc/PID/smaps, see
MAP_CLASSES), and the report shows where the two compared checkpoints' memory is. The window's CPU
time and minor page faults are read before it quits; --without-trim runs the same binary with
malloc_trim made a no-op (bench/without_trim.cpp), the A/B of window/heap_policy.h's idle trim.
Under a heap profiler (--quatview a wrapper script that execs quatview with heaptrack's preload
library and DUMP_HEAPTRACK_OUTPUT set, docs/PERFORMANCE.md), --kill-after ends the window at a
checkpoint, so the record's "leaks" are what the idle window holds then; two runs of one seed killed
early and late give what grew.

The goals (docs/PERFORMANCE.md, "Soak"): alive at the end and quitting cleanly on Q, every probe
answered within the bound, and the least resident memory of the last minute's probes within 5 MiB of
the second minute's least (each probe first sets the window's size and modes back, so the checkpoints
compare the same picture and framebuffers; what a checkpoint holds above its minute's least is what
the last frames had not yet given back; the per-minute medians and the raw curve are printed too).
Prints the RSS curve a minute at a time, the events sent and the probes' response times; exits 1 when
a goal is missed. The default model is `bench/make_models.py engine`.
Needs xvfb-run and xdotool; the Python standard library only.
"""
import argparse
import os
import queue
import random
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
# The key labels of `view --help` as xdotool keysyms.
KEYSYMS = {"Space": "space", "[": "bracketleft", "]": "bracketright", "Backspace": "BackSpace", "Right": "Right",
           "Left": "Left", "Up": "Up", "Down": "Down", "Page Up": "Prior", "Page Down": "Next", "Tab": "Tab",
           "Esc": "Escape", "Enter": "Return", "Delete": "Delete", "Home": "Home", "End": "End"}
MODIFIERS = {"Ctrl": "ctrl", "Shift": "shift", "Alt": "alt", "Super": "super"}
# Help texts of the keys a soak must not press: it quits, the probe's own key, a modal text field.
LEFT_OUT = re.compile(r"\bquit\b|screenshot|\bopen\b", re.I)


def keysym(label):
    """'Ctrl+Keypad 1' -> 'ctrl+KP_1'; None for what is not a key (drags, scroll, drop)."""
    *mods, key = label.split("+")
    if any(m not in MODIFIERS for m in mods):
        return None
    if re.fullmatch(r"[A-Z0-9]", key):
        sym = key.lower()
    elif re.fullmatch(r"Keypad [0-9]", key):
        sym = "KP_" + key[-1]
    elif re.fullmatch(r"F[0-9]{1,2}", key):
        sym = key
    elif key in KEYSYMS:
        sym = KEYSYMS[key]
    else:
        return None
    return "+".join([*(MODIFIERS[m] for m in mods), sym])


def key_table(quatview):
    """The keysyms of every control `quatview view --help` lists, but those LEFT_OUT."""
    text = subprocess.run([quatview, "view", "--help"], capture_output=True, text=True, check=True).stdout
    controls = text.split("Controls:", 1)[1]
    keys = []
    for line in controls.splitlines():
        m = re.match(r"(\S.*?)(?:\s{2,})(.*)$", line)
        if not m or LEFT_OUT.search(m.group(2)):
            continue
        for label in m.group(1).split(", "):
            sym = keysym(label.strip())
            if sym:
                keys.append(sym)
    if len(keys) < 10:
        raise SystemExit(f"soak: only {len(keys)} keys found in `view --help`")
    return keys


def rss_kib(pid):
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


# The classes of resident memory a checkpoint is split into (--maps): glibc's main arena (the brk heap),
# its thread arenas (llvmpipe's rasterizer threads allocate there: 64 MiB reservations), JIT code
# (anonymous executable mappings: llvmpipe's compiled shader variants), the other anonymous mappings
# (blocks above glibc's mmap threshold, Mesa's framebuffers, thread stacks) and file-backed pages.
MAP_CLASSES = ("heap", "arenas", "jit", "anon", "file")
ARENA_BYTES = 64 << 20


def rss_by_class(pid):
    """Resident KiB per MAP_CLASSES entry, from /proc/PID/smaps; and the thread count."""
    maps, current = [], None
    for line in Path(f"/proc/{pid}/smaps").read_text().splitlines():
        head = line.split()
        if head and "-" in head[0] and not head[0].endswith(":"):
            start, end = (int(x, 16) for x in head[0].split("-"))
            current = {"start": start, "end": end, "perms": head[1], "name": head[5] if len(head) > 5 else "",
                       "rss": 0}
            maps.append(current)
        elif head and head[0] == "Rss:" and current is not None:
            current["rss"] = int(head[1])
    totals, big = dict.fromkeys(MAP_CLASSES, 0), []  # big: the mappings of 256 KiB resident or more
    for i, m in enumerate(maps):
        following = maps[i + 1] if i + 1 < len(maps) else None
        if m["name"] == "[heap]":
            kind = "heap"
        elif m["name"] and not m["name"].startswith("["):
            kind = "file"
        elif "x" in m["perms"]:
            kind = "jit"
        elif (m["start"] % ARENA_BYTES == 0 and "rw" in m["perms"] and following and following["perms"] == "---p"
              and following["start"] == m["end"] and following["end"] - m["start"] == ARENA_BYTES):
            kind = "arenas"
        else:
            kind = "anon"
        totals[kind] += m["rss"]
        if m["rss"] >= 256:
            big.append(f"{kind}:{m['name'] or m['perms']}:{(m['end'] - m['start']) >> 10}:{m['rss']}")
    threads = len(list(Path(f"/proc/{pid}/task").iterdir()))
    return totals, threads, big


def cpu_and_faults(pid):
    """The process's CPU seconds (user + system) and minor page faults so far, from /proc/PID/stat."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK"), int(fields[7])


def median_between(samples, t0, t1):
    values = [kib for t, kib in samples if t0 <= t < t1]
    return statistics.median(values) if values else float("nan")


def soak(args):
    """Runs inside xvfb-run."""
    keys = key_table(args.quatview)
    rng = random.Random(args.seed)
    work = Path(tempfile.mkdtemp(prefix="quatview-soak-"))
    env = dict(os.environ)
    if args.without_trim:
        env["LD_PRELOAD"] = args.without_trim
    proc = subprocess.Popen([args.quatview, "view", args.model, "--size", args.size], cwd=work, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(line) for line in proc.stdout], daemon=True).start()
    errors = []
    threading.Thread(target=lambda: [errors.append(line) for line in proc.stderr], daemon=True).start()
    failures = []
    samples, probes, checkpoints, maps, counts = [], [], [], [], {"pointer": 0, "wheel": 0, "key": 0, "resize": 0, "probe": 0}
    try:
        found, deadline = [], time.monotonic() + 120
        while not found and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.5)
            found = subprocess.run(["xdotool", "search", "--onlyvisible", "--pid", str(proc.pid), "--name",
                                    "^quatview - "], capture_output=True, text=True).stdout.split()
        if not found:
            proc.kill()
            raise SystemExit("soak: no quatview window: " + "".join(errors))
        wid = found[0]
        print(f"soak: quatview is process {proc.pid}", file=sys.stderr, flush=True)  # for a debugger
        time.sleep(1)
        start = time.monotonic()
        end = start + 60 * args.minutes
        next_sample, next_probe = start, start + args.probe_every
        w0, h0 = map(int, args.size.split("x"))
        w, h = w0, h0

        def killed():  # --kill-after's checkpoint has come (the probe then killed the window)
            return args.kill_after is not None and bool(checkpoints) and checkpoints[-1][0] >= args.kill_after

        def xdo(*a):
            subprocess.run(["xdotool", *map(str, a)], check=True, stdout=subprocess.DEVNULL)

        def probe():
            # Back to the starting size and to the view and modes the window opened with (Shift+R), and a
            # second for those frames: every checkpoint is the same picture with the same framebuffers.
            xdo("windowsize", wid, w0, h0)
            xdo("key", "--window", wid, "shift+r")
            time.sleep(1)
            while not lines.empty():
                lines.get()
            sent = time.monotonic()
            xdo("key", "--window", wid, "s")
            counts["probe"] += 1
            while True:
                left = args.probe_bound - (time.monotonic() - sent)
                try:
                    line = lines.get(timeout=max(left, 0.01))
                except queue.Empty:
                    failures.append(f"probe at {sent - start:.0f} s: no answer within {args.probe_bound} s")
                    return
                if line.startswith("screenshot: "):
                    probes.append(time.monotonic() - sent)
                    time.sleep(args.quiet)  # the window idle, the last burst done
                    checkpoints.append((time.monotonic() - start, rss_kib(proc.pid)))
                    if args.maps:
                        maps.append(rss_by_class(proc.pid))
                    Path(work, line.split(": ", 1)[1].strip()).unlink(missing_ok=True)
                    if killed():
                        proc.kill()  # idle at a checkpoint: a heap profiler's record ends with what is live
                        proc.wait()
                    return

        # The first minute fills what a session fills once: every key of the table pressed once (each
        # shading, tone mapper, light, panel and the programs they compile) and the window at both extreme
        # sizes. The goal compares the minutes after it.
        # Two clicks on the model's middle pick it (the outline's mask and program are made on the first
        # selection) and, with the measure mode the keys left on or off, measure.
        tour = ([("key", k) for k in keys] + [("click", (w0 // 2, h0 // 2)), ("click", (w0 // 2 + 12, h0 // 2))] +
                [("resize", (400, 300)), ("resize", (1600, 1000)), ("resize", (w0, h0))])
        while time.monotonic() < end:
            now = time.monotonic()
            if proc.poll() is not None:
                if not killed():
                    failures.append(f"quatview exited ({proc.returncode}) at {now - start:.0f} s")
                break
            if now >= next_sample:
                samples.append((now - start, rss_kib(proc.pid)))
                next_sample += 0.5
            if now >= next_probe:
                probe()
                w, h = w0, h0
                next_probe += args.probe_every
                continue
            if tour:
                kind, value = tour.pop(0)
                if kind == "key":
                    xdo("key", "--window", wid, value)
                elif kind == "click":
                    xdo("mousemove", "--window", wid, *value)
                    xdo("click", "--window", wid, 1)
                    kind = "pointer"
                else:
                    w, h = value
                    xdo("windowsize", wid, w, h)
                counts[kind] += 1
                time.sleep(0.3)
                continue
            kind = rng.choices(["pointer", "wheel", "key", "resize"], weights=[45, 20, 30, 5])[0]
            if kind == "pointer":
                button = rng.choices([1, 3, 2], weights=[6, 2, 1])[0]
                shift = button == 1 and rng.random() < 0.2
                xdo("mousemove", "--window", wid, rng.randrange(w), rng.randrange(h))
                if shift:
                    xdo("keydown", "shift")
                xdo("mousedown", button)
                for _ in range(rng.randint(1, 12)):
                    xdo("mousemove", "--window", wid, rng.randrange(w), rng.randrange(h))
                    counts["pointer"] += 1
                    time.sleep(rng.uniform(0, 0.03))
                xdo("mouseup", button)
                if shift:
                    xdo("keyup", "shift")
                counts["pointer"] += 3
            elif kind == "wheel":
                for _ in range(rng.randint(1, 4)):
                    xdo("click", "--window", wid, rng.choice([4, 5]))
                    counts["wheel"] += 1
            elif kind == "key":
                xdo("key", "--window", wid, rng.choice(keys))
                counts["key"] += 1
            else:
                w, h = rng.randint(400, 1600), rng.randint(300, 1000)
                xdo("windowsize", wid, w, h)
                counts["resize"] += 1
            time.sleep(rng.uniform(0, 0.08))
        if proc.poll() is None:
            probe()
            samples.append((time.monotonic() - start, rss_kib(proc.pid)))
            counts["cpu"] = cpu_and_faults(proc.pid)
            xdo("key", "--window", wid, "q")
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                stacks = ""
                if shutil.which("gdb"):  # where it is, for the report
                    stacks = subprocess.run(["gdb", "-p", str(proc.pid), "-batch", "-ex", "thread apply all bt 12"],
                                            capture_output=True, text=True).stdout
                failures.append("quatview did not quit on Q within 30 s" +
                                "".join("\n  gdb: " + line for line in stacks.splitlines() if line.startswith("#")))
            if proc.returncode not in (0, None):
                failures.append(f"quatview quit with {proc.returncode}")
    finally:
        if proc.poll() is None:
            proc.kill()
        shutil.rmtree(work, ignore_errors=True)
    return report(args, samples, checkpoints, maps, probes, counts, failures, errors)


def report(args, samples, checkpoints, maps, probes, counts, failures, errors):
    duration = samples[-1][0] if samples else 0
    print(f"soak: {args.model}, seed {args.seed}, {duration / 60:.1f} min, window {args.size} on a {args.screen} Xvfb")
    cpu = counts.pop("cpu", None)
    print("events: " + ", ".join(f"{n} {k}" for k, n in counts.items()) + f" ({sum(counts.values())} in all)")
    if cpu:
        print(f"window: {cpu[0]:.1f} s of CPU (user + system), {cpu[1]} minor page faults" +
              (" (without the idle trim)" if args.without_trim else ""))
    if probes:
        print(f"probes: {len(probes)} answered, median {statistics.median(probes):.2f} s, "
              f"max {max(probes):.2f} s (bound {args.probe_bound} s)")
    print("RSS (MiB, median of each minute's samples):")
    minute = 0
    while minute * 60 < duration:
        print(f"  {minute}-{minute + 1} min: {median_between(samples, minute * 60, minute * 60 + 60) / 1024:.1f}")
        minute += 1
    if samples:
        peak = max(kib for _, kib in samples)
        after = median_between(samples, 60, 70)
        last = median_between(samples, duration - 10, duration + 1)
        print(f"RSS: {samples[0][1] / 1024:.1f} MiB at start, {after / 1024:.1f} at 60-70 s, "
              f"{last / 1024:.1f} in the last 10 s ({(last - after) / 1024:+.2f} MiB; the window's size and "
              f"modes vary), peak {peak / 1024:.1f}")
    if checkpoints:
        # The probes' checkpoints: each the idle window at the starting size and modes. What the window
        # cannot give back is each minute's least: the goal compares the second minute's least with the
        # last minute's. The medians are printed beside it.
        print("RSS at the checkpoints (MiB, the idle window at " + args.size + " after the probe's full frame):")
        print("  " + " ".join(f"{kib / 1024:.0f}" for _, kib in checkpoints))
        end = checkpoints[-1][0]
        minutes = range(int(end // 60) + 1)
        per_minute = [[kib for t, kib in checkpoints if m * 60 <= t < m * 60 + 60] for m in minutes]
        per_minute = [values for values in per_minute if values]
        print("  least per minute: " + " ".join(f"{min(v) / 1024:.0f}" for v in per_minute))
        print("  median per minute: " + " ".join(f"{statistics.median(v) / 1024:.0f}" for v in per_minute))
        second = [kib for t, kib in checkpoints if 60 <= t < 120]
        last = [kib for t, kib in checkpoints if t >= end - 60]
        if second and last:
            growth = (min(last) - min(second)) / 1024
            print(f"checkpoints: least {min(second) / 1024:.1f} MiB in the second minute, {min(last) / 1024:.1f} in the "
                  f"last (growth after the first minute {growth:+.2f} MiB; medians {statistics.median(second) / 1024:.1f}"
                  f" and {statistics.median(last) / 1024:.1f})")
            if maps:
                # Where the two least checkpoints' memory is, class by class.
                at = {t: i for i, (t, _) in enumerate(checkpoints)}
                a = at[next(t for t, kib in checkpoints if 60 <= t < 120 and kib == min(second))]
                b = at[next(t for t, kib in checkpoints if t >= end - 60 and kib == min(last))]
                print("  by mapping (MiB, second minute's least -> last minute's least): " + ", ".join(
                    f"{c} {maps[a][0][c] / 1024:.1f} -> {maps[b][0][c] / 1024:.1f}" for c in MAP_CLASSES) +
                      f"; threads {maps[a][1]} -> {maps[b][1]}")
            if not growth < 5:
                failures.append(f"RSS grew by {growth:.2f} MiB after the first minute (goal < 5)")
    if args.maps:
        Path(args.maps).write_text("seconds,vmrss_kib," + ",".join(f"{c}_kib" for c in MAP_CLASSES) + ",threads\n" +
                                   "".join(f"{t:.1f},{kib}," + ",".join(str(m[c]) for c in MAP_CLASSES) + f",{n}\n"
                                           for (t, kib), (m, n, _) in zip(checkpoints, maps)))
        # Beside it, each checkpoint's big mappings (class:name or permissions:size KiB:resident KiB).
        Path(args.maps + ".big").write_text("".join(f"{t:.1f} " + " ".join(b) + "\n"
                                                    for (t, _), (_, _, b) in zip(checkpoints, maps)))
    if args.csv:
        Path(args.csv).write_text("seconds,vmrss_kib\n" + "".join(f"{t:.1f},{kib}\n" for t, kib in samples))
    for line in errors[-5:]:
        print("stderr: " + line.rstrip())
    for f in failures:
        print("FAILED: " + f)
    print("result: " + ("goals missed" if failures else "alive, responsive, memory flat"))
    return 1 if failures else 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--minutes", type=float, default=10)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--model", help="default: a fresh `bench/make_models.py engine` model")
    p.add_argument("--quatview", default=str(REPO / "build" / "quatview"))
    p.add_argument("--size", default="1280x720", help="the window at start (default 1280x720)")
    p.add_argument("--screen", default="1920x1080x24", help="the Xvfb screen (default 1920x1080x24)")
    p.add_argument("--probe-every", type=float, default=10, help="seconds between probes (default 10)")
    p.add_argument("--probe-bound", type=float, default=10, help="seconds a probe may take (default 10)")
    p.add_argument("--quiet", type=float, default=1.5,
                   help="seconds without input before a checkpoint's memory is read (default 1.5)")
    p.add_argument("--csv", help="write the RSS samples here (seconds,vmrss_kib)")
    p.add_argument("--maps", help="write each checkpoint's resident memory by mapping class here (CSV; "
                                  "see MAP_CLASSES) and print the two least checkpoints' split")
    p.add_argument("--without-trim", nargs="?", const=str(REPO / "build" / "bench" / "libwithout_trim.so"),
                   help="preload this library (default: build/bench/libwithout_trim.so, the target without_trim), "
                        "whose malloc_trim does nothing: the same binary without the idle trim")
    p.add_argument("--kill-after", type=float, metavar="SECONDS",
                   help="kill the window (SIGKILL) at the first checkpoint this late: under a heap profiler "
                        "(--quatview a wrapper that preloads heaptrack) its record then ends with what the "
                        "idle window holds")
    p.add_argument("--inside", action="store_true", help=argparse.SUPPRESS)  # internal: in the X server
    args = p.parse_args()
    args.quatview = str(Path(args.quatview).resolve())
    if args.without_trim:
        args.without_trim = str(Path(args.without_trim).resolve())
        if not Path(args.without_trim).is_file():
            raise SystemExit(f"soak: {args.without_trim} is missing (cmake --build build --target without_trim)")
    if args.inside:
        return soak(args)
    for tool in ("xvfb-run", "xdotool"):
        if not shutil.which(tool):
            raise SystemExit(f"soak: {tool} is missing (Debian: xvfb xauth xdotool)")
    with tempfile.TemporaryDirectory(prefix="quatview-soak-model-") as tmp:
        # The model alone in its folder: Page Up/Down reload it rather than open its neighbours.
        if args.model:
            args.model = shutil.copy(args.model, tmp)
        else:
            args.model = str(Path(tmp) / "engine.glb")
            subprocess.run([sys.executable, str(REPO / "bench" / "make_models.py"), "engine", args.model], check=True,
                           stdout=subprocess.DEVNULL)
        forward = [a for a in sys.argv[1:] if a != "--inside"]
        return subprocess.run(["xvfb-run", "-a", "-s", f"-screen 0 {args.screen}", sys.executable, __file__,
                               "--inside", *forward, "--model", args.model]).returncode


if __name__ == "__main__":
    sys.exit(main())
