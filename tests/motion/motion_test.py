"""Motion for reviewers: a render sequence as one animated WebP, and --elevation's turntable.

motion_test.py QUATVIEW WEBP_FRAMES OUTDIR CASE
  frames    -o spin.webp holds exactly the frames of the same sequence written as PNGs (each frame's
            pixels byte for byte), one frame line per frame (PATH#K W,X,Y,Z), the same bytes every run.
  timing    the frame durations follow the file's animation (--frames K over its 2 s: 2000/(K-1) ms;
            --fps F: 1000/F ms) and a turntable's are 40 ms each.
  still     a single render to .webp is the PNG's pixels.
  elevation --turntable N --elevation E keeps the model's up axis fixed on the screen, tipped E degrees
            towards the camera (the failing twin: a tilt given by --axis-angle wobbles, as the issue says),
            also with --up +Z; each frame equals a single render at its printed orientation.
  refused   what cannot be is exit 2 with one line naming the flag.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("quatview", help="the quatview binary")
parser.add_argument("webp_frames", help="the webp_frames tool (tests/tools)")
parser.add_argument("out", help="the folder to write into")
parser.add_argument("case", help="the case to run")
ARGS = parser.parse_args()
QUATVIEW, WEBP_FRAMES, OUT, CASE = ARGS.quatview, ARGS.webp_frames, ARGS.out, ARGS.case
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAMP = os.path.join(ROOT, "assets", "animated_lamp.gltf")
SIZE = ["--size", "64x48"]


def run(args, expect=0):
    done = subprocess.run([QUATVIEW] + args, capture_output=True, text=True)
    if done.returncode != expect:
        sys.exit(f"quatview {' '.join(args)}: exit {done.returncode}, expected {expect}\n{done.stderr}")
    return done


def folder(name):
    path = os.path.join(OUT, CASE, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def frames_of(webp, name):
    """The decoded frames' PNG paths and durations."""
    out = folder(name)
    done = subprocess.run([WEBP_FRAMES, webp, out], capture_output=True, text=True, check=True)
    rows = [line.split() for line in done.stdout.splitlines()]
    return [os.path.join(out, r[0]) for r in rows], [int(r[1]) for r in rows]


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def quaternions(stdout):
    return [tuple(float(v) for v in line.split()[1].split(",")) for line in stdout.splitlines()]


def rotate(q, v):
    w, x, y, z = q
    u = (x, y, z)
    cross = lambda a, b: (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    t = tuple(2 * c for c in cross(u, v))
    c2 = cross(u, t)
    return tuple(v[i] + w * t[i] + c2[i] for i in range(3))


def check_frames():
    pngs = folder("png")
    seq = ["render", *SIZE, "--turntable", "6", "--axis-angle", "1,0,0,15"]
    written = run(seq + ["-o", os.path.join(pngs, "f_%02d.png")]).stdout.splitlines()
    webp = os.path.join(OUT, CASE, "spin.webp")
    lines = run(seq + ["-o", webp]).stdout.splitlines()
    if len(lines) != 6 or any(not l.startswith(f"{webp}#{k} ") for k, l in enumerate(lines)):
        sys.exit(f"expected 6 lines PATH#K W,X,Y,Z, got {lines}")
    if [l.split()[1] for l in lines] != [l.split()[1] for l in written]:
        sys.exit("the WebP's frame orientations are not the PNG sequence's")
    decoded, _ = frames_of(webp, "decoded")
    if len(decoded) != 6:
        sys.exit(f"the WebP holds {len(decoded)} frames, not 6")
    for k, frame in enumerate(decoded):
        if not same_bytes(frame, os.path.join(pngs, f"f_{k:02d}.png")):
            sys.exit(f"frame {k} of the WebP is not the PNG sequence's frame {k}")
    again = os.path.join(OUT, CASE, "again.webp")
    run(seq + ["-o", again])
    if not same_bytes(webp, again):
        sys.exit("the same sequence gave another WebP")
    # The twin: a different sequence must not decode to these frames.
    other = os.path.join(OUT, CASE, "other.webp")
    run(["render", *SIZE, "--turntable", "6", "--axis-angle", "1,0,0,16", "-o", other])
    if all(same_bytes(a, b) for a, b in zip(frames_of(other, "other")[0], decoded)):
        sys.exit("the frame check cannot fail: another tilt decoded to the same frames")


def check_timing():
    webp = os.path.join(OUT, CASE, "lamp.webp")
    run(["render", LAMP, *SIZE, "--animation", "Pulse", "--frames", "5", "-o", webp])
    _, durations = frames_of(webp, "frames")
    if durations != [500] * 5:
        sys.exit(f"--frames 5 over 2 s: expected 500 ms frames, got {durations}")
    run(["render", LAMP, *SIZE, "--animation", "Pulse", "--fps", "10", "-o", webp])
    _, durations = frames_of(webp, "fps")
    if durations != [100] * 21:
        sys.exit(f"--fps 10 over 2 s: expected 21 frames of 100 ms, got {durations}")
    run(["render", *SIZE, "--turntable", "3", "-o", webp])
    _, durations = frames_of(webp, "turntable")
    if durations != [40] * 3:
        sys.exit(f"a turntable's frames: expected 40 ms each, got {durations}")


def check_still():
    png = os.path.join(OUT, CASE, "still.png")
    webp = os.path.join(OUT, CASE, "still.webp")
    run(["render", *SIZE, "--axis-angle", "0,1,0,30", "-o", png])
    run(["render", *SIZE, "--axis-angle", "0,1,0,30", "-o", webp])
    decoded, _ = frames_of(webp, "decoded")
    if len(decoded) != 1 or not same_bytes(decoded[0], png):
        sys.exit("a still WebP is not the PNG's pixels")


def up_spread(args, up):
    """How far the model's up axis moves on the screen over the turntable (radians)."""
    pngs = folder("up" + str(abs(hash(tuple(args))) % 1000))
    lines = run(["render", *SIZE, *args, "-o", os.path.join(pngs, "f_%02d.png")]).stdout
    ups = [rotate(q, up) for q in quaternions(lines)]
    spread = max(math.acos(max(-1.0, min(1.0, sum(a * b for a, b in zip(u, ups[0]))))) for u in ups)
    return ups[0], spread, lines


def check_elevation():
    for up_flag, up in (([], (0.0, 1.0, 0.0)), (["--up", "+Z"], (0.0, 0.0, 1.0))):
        first, spread, lines = up_spread(["--turntable", "8", "--elevation", "30", *up_flag], up)
        expected = (0.0, math.cos(math.radians(30)), math.sin(math.radians(30)))
        if spread > 1e-5 or max(abs(a - b) for a, b in zip(first, expected)) > 1e-5:
            sys.exit(f"--elevation 30 {up_flag}: up {first} moves by {spread} rad; expected fixed at {expected}")
        for line in lines.splitlines()[:3]:  # each frame is the single render at its orientation
            path, q = line.split()[:2]
            run(["render", *SIZE, "--orientation", q, "-o", path + ".single.png"])
            if not same_bytes(path, path + ".single.png"):
                sys.exit(f"{path} is not the single render at {q}")
    # The twin (the wobble): the same tilt by --axis-angle spins the up axis round a cone.
    _, spread, _ = up_spread(["--turntable", "8", "--axis-angle", "1,0,0,30"], (0.0, 1.0, 0.0))
    if spread < 0.5:
        sys.exit(f"the twin should wobble: the up axis moved only {spread} rad")


def check_refused():
    out = os.path.join(OUT, CASE, "x.webp")
    for args, flag in ((["--elevation", "30"], "--elevation"),
                       (["--turntable", "4", "--elevation", "30", "--axis", "1,0,0"], "--elevation"),
                       (["--turntable", "4", "--elevation", "91"], "--elevation"),
                       (["--shading", "coordinates", "--bits", "16"], "--bits")):
        done = run(["render", *SIZE, *args, "-o", out], expect=2)
        lines = done.stderr.strip().splitlines()
        if len(lines) != 1 or flag not in lines[0]:
            sys.exit(f"{args}: expected one line naming {flag}, got {done.stderr!r}")
    if os.path.exists(out):
        sys.exit("a refused render wrote its output")


os.makedirs(os.path.join(OUT, CASE), exist_ok=True)
{"frames": check_frames, "timing": check_timing, "still": check_still, "elevation": check_elevation,
 "refused": check_refused}[CASE]()
print(f"motion.{CASE}: ok")
