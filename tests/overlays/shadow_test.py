"""`render --shadow` (issue 23, item 13), checked by its pixels against the plain render of the same
model at the same flags. The model is a table top (longer along x than along z) on a needle standing on the ground, away from
the scene's origin (so a shadow placed about the origin, or under the top of the box, lands elsewhere),
seen orthographically and low enough that the top hides none of its shadow, so numpy places the ground
point under the model's centre exactly:

  centroid  the darkening's centroid is that point's pixel, at two orientations that put it in different
            places (a tilt, and a roll then the tilt: the shadow turns with the model); the twin: the
            point under the top of the box instead is rejected by the same check
  ground    the shadow darkens and never brightens; the pixels the model covers fully are the plain
            render's (it darkens the ground and nothing else); its spread along the image's x and y is the
            top's footprint blurred by the shadow's Gaussian (the variance of a box of side w is w^2/12,
            plus sigma^2), so it lies across the right axes at the right size
  below     seen from under the ground there is no shadow: byte for byte the plain render
  measuring --shading coordinates with --shadow is byte for byte the plain coordinates image

    python3 shadow_test.py QUATVIEW WORKDIR CASE
"""
import argparse
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "pbr"))
from images import read_png  # noqa: E402
from tower_model import boxes_gltf  # noqa: E402

SIZE = 160
FOOT = np.array([2.0, 0.0, -1.0])  # where the needle stands
TOP = np.array([1.2, 0.5])  # the top's sides along x and z
BOXES = [(tuple(FOOT + [-0.6, 0.5, -0.25]), tuple(FOOT + [0.6, 0.6, 0.25])),   # the top
         (tuple(FOOT + [-0.01, 0.0, -0.01]), tuple(FOOT + [0.01, 0.5, 0.01]))]  # the needle
CENTER = FOOT + [0.0, 0.3, 0.0]  # the framing box's centre
HALF = np.array([0.6, 0.3, 0.25])
RADIUS = float(np.linalg.norm(HALF))  # the bounding sphere: the top's corners are the farthest vertices
TILT = ["--axis-angle", "1,0,0,20"]
ROLLED = ["--axis-angle", "0,0,1,30", "--axis-angle", "1,0,0,20"]  # the roll first, then the tilt
TOLERANCE_PX = 1.5


def rotation(axis, degrees):
    x, y, z = np.asarray(axis, float) / np.linalg.norm(axis)
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


def pixel_of(point, turn):
    """Where a scene point lands (x right, y down, pixel centres at .5): the model turns about the sphere
    centre, the orthographic camera's half side covers 1.05 r (docs/CONVENTIONS.md)."""
    v = turn @ (np.asarray(point, float) - CENTER)
    half = 1.05 * RADIUS
    return np.array([SIZE / 2 * (1 + v[0] / half), SIZE / 2 * (1 - v[1] / half)])


class Session:
    def __init__(self, quatview, workdir):
        self.quatview = quatview
        self.workdir = Path(workdir)
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.model = self.workdir / "table.gltf"
        self.model.write_text(boxes_gltf(BOXES))

    def render(self, name, *flags):
        out = self.workdir / f"{name}.png"
        cmd = [self.quatview, "render", str(self.model), "--size", f"{SIZE}x{SIZE}", "--projection", "ortho", *flags,
               "-o", str(out)]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        if p.returncode != 0:
            sys.exit(f"exit {p.returncode}: {' '.join(cmd)}\n{p.stderr}")
        return out


def levels(path):
    values, depth = read_png(path)
    return np.rint(values[..., :3] * (2 ** depth - 1)).astype(np.int64)


def darkening(s, name, flags):
    plain = levels(s.render(f"{name}_plain", *flags))
    shadowed = levels(s.render(f"{name}_shadow", *flags, "--shadow"))
    covered = np.all(levels(s.render(f"{name}_silhouette", *flags, "--shading", "silhouette")) == 255, axis=2)
    return plain, shadowed, covered


def centroid_error(dark, expected):
    ys, xs = np.mgrid[0:SIZE, 0:SIZE]
    w = dark.astype(float)
    found = np.array([(w * (xs + 0.5)).sum() / w.sum(), (w * (ys + 0.5)).sum() / w.sum()])
    return float(np.linalg.norm(found - expected)), found


def check_centroid(s):
    turns = {"tilt": rotation((1, 0, 0), 20), "rolled": rotation((1, 0, 0), 20) @ rotation((0, 0, 1), 30)}
    ground = CENTER - np.array([0.0, HALF[1], 0.0])  # the ground point under the model's centre
    top = CENTER + np.array([0.0, HALF[1], 0.0])     # the twin: the box's top instead
    places = []
    for name, flags in (("tilt", TILT), ("rolled", ROLLED)):
        plain, shadowed, _ = darkening(s, name, flags)
        dark = np.clip(plain - shadowed, 0, None).sum(axis=2)
        if dark.sum() == 0:
            sys.exit(f"{name}: --shadow changed nothing")
        error, found = centroid_error(dark, pixel_of(ground, turns[name]))
        wrong, _ = centroid_error(dark, pixel_of(top, turns[name]))
        print(f"{name}: centroid {found.round(2)} px, {error:.2f} px from the ground point under the centre; "
              f"the twin (the top) {wrong:.2f} px")
        if error > TOLERANCE_PX:
            sys.exit(f"{name}: the shadow's centroid is {error:.2f} px from the point under the model's centre")
        if wrong <= TOLERANCE_PX:
            sys.exit(f"{name}: the twin passed: the check cannot tell the ground from the top")
        places.append(found)
    if np.linalg.norm(places[0] - places[1]) < 5:
        sys.exit("the shadow did not move when the model turned")


def check_ground(s):
    plain, shadowed, covered = darkening(s, "ground", TILT)
    plain, shadowed = plain.astype(np.int64), shadowed.astype(np.int64)
    if np.any(shadowed > plain):
        sys.exit(f"{np.sum(np.any(shadowed > plain, axis=2))} pixels got brighter")
    if np.any((plain != shadowed).any(axis=2) & covered):
        sys.exit(f"{np.sum((plain != shadowed).any(axis=2) & covered)} pixels the model covers fully changed")
    darkened = np.sum((plain - shadowed).max(axis=2) > 2)
    if darkened < 500:
        sys.exit(f"only {darkened} pixels darkened by more than 2 levels: no shadow")
    dark = np.clip(plain - shadowed, 0, None).sum(axis=2).astype(float)
    ys, xs = np.mgrid[0:SIZE, 0:SIZE]
    spread = [math.sqrt((dark * (c - (dark * c).sum() / dark.sum()) ** 2).sum() / dark.sum()) for c in (xs, ys)]
    scale = SIZE / (2 * 1.05 * RADIUS)  # pixels per scene unit
    sigma = 4 * 2 * 1.5 * RADIUS / 256  # shadow_blur.frag's 4 texels over the square of 1.5 radii a side
    expected = [scale * math.sqrt(TOP[0] ** 2 / 12 + sigma ** 2),
                scale * math.sin(math.radians(20)) * math.sqrt(TOP[1] ** 2 / 12 + sigma ** 2)]
    print(f"ground: {darkened} pixels darkened, none brighter, the model's {covered.sum()} pixels unchanged; "
          f"spread {np.round(spread, 2)} px, the footprint's {np.round(expected, 2)} px")
    for axis, got, want in zip("xy", spread, expected):
        if abs(got - want) > 0.1 * want:
            sys.exit(f"the shadow's spread along the image's {axis} is {got:.2f} px, the footprint's {want:.2f} px")


def check_below(s):
    plain, shadowed, _ = darkening(s, "below", ["--axis-angle", "1,0,0,-20"])
    if np.any(plain != shadowed):
        sys.exit(f"seen from below, {np.sum((plain != shadowed).any(axis=2))} pixels changed")
    above_plain, above_shadowed, _ = darkening(s, "above", TILT)  # the twin: from above it does change
    if np.all(above_plain == above_shadowed):
        sys.exit("the twin: from above nothing changed either")


def check_measuring(s):
    a = s.render("coordinates_plain", *TILT, "--shading", "coordinates")
    b = s.render("coordinates_shadow", *TILT, "--shading", "coordinates", "--shadow")
    if a.read_bytes() != b.read_bytes():
        sys.exit("--shadow changed the coordinates image")


CHECKS = {"centroid": check_centroid, "ground": check_ground, "below": check_below, "measuring": check_measuring}
parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("quatview", help="the quatview binary")
parser.add_argument("work", type=Path, help="the folder to write into (the case's folder below it)")
parser.add_argument("case", choices=CHECKS)
args = parser.parse_args()
CHECKS[args.case](Session(args.quatview, args.work / args.case))
print(f"shadow.{args.case}: ok")
