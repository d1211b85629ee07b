"""`render --grid` and `render --wireframe` (issue 12, item 6), checked by their pixels against the plain
render of the same model (tower_model.py) at the same flags:

  grid        the grid changes only pixels off the model (where it is fully covered, every pixel is the
              plain render's: the model hides the grid), all below the horizon (the image's middle row:
              the camera looks level at the sphere centre, above the ground), on both sides of the model
              and below its lowest row
  grid_up_z   the Z-up twin of the model with --up +Z gives the Y-up model's --grid picture (the grid
              follows --up), while the same turn made by --axis-angle 1,0,0,-90 does not (its grid lies
              across the scene's Y, in front of the model)
  wireframe   the lines change pixels inside the silhouette only (and the pixel around it, where the
              outline's lines reach half their width outside), only ever darker (black lines blended
              by coverage), with black pixels among them, over at least 2% of the model
  measuring   --shading coordinates with --grid --wireframe is byte for byte the plain coordinates
              image (the measuring modes never get overlays)

Each check is run once more on a picture it must reject (the grid seen from below, in front of the
model; the grid's pixels for the wireframe's checks and the wireframe's for the grid's), so each can fail.

    python3 overlays_test.py QUATVIEW WORKDIR CASE
"""
import argparse
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "pbr"))
from images import read_png  # noqa: E402
from tower_model import tower_gltf  # noqa: E402

SIZE = 256
BACKGROUND = (41, 43, 48)  # the default background, 0.16,0.17,0.19 in levels


class Failure(Exception):
    pass


class Session:
    def __init__(self, quatview, workdir):
        self.quatview = quatview
        self.workdir = Path(workdir)
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.models = {}

    def model(self, up):
        if up not in self.models:
            path = self.workdir / f"tower_{up.lower()}.gltf"
            path.write_text(tower_gltf(up))
            self.models[up] = path
        return self.models[up]

    def render(self, name, *flags, up="Y"):
        out = self.workdir / f"{name}.png"
        cmd = [self.quatview, "render", str(self.model(up)), "--size", f"{SIZE}x{SIZE}", *flags, "-o", str(out)]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        if p.returncode != 0:
            raise Failure(f"exit {p.returncode}: {' '.join(cmd)}\n{p.stderr}")
        return out

    def matches(self, a, b):
        p = subprocess.run([self.quatview, "compare", str(a), str(b)], capture_output=True, text=True, timeout=60)
        if p.returncode not in (0, 1):
            raise Failure(f"compare {a} {b}: exit {p.returncode}\n{p.stderr}")
        return p.returncode == 0


def levels(path):
    values, depth = read_png(path)
    return np.rint(values[..., :3] * (2 ** depth - 1)).astype(np.int64)


def model_masks(silhouette):
    """(touched, covered): pixels the model reaches at all, and those it covers fully (pure white)."""
    touched = np.any(silhouette != np.array(BACKGROUND), axis=2)
    covered = np.all(silhouette == 255, axis=2)
    return touched, covered


def changed(plain, other):
    return np.any(plain != other, axis=2)


def grid_problems(plain, gridded, silhouette):
    """What is wrong with `gridded` as the plain picture plus a ground grid behind the model."""
    problems = []
    diff = changed(plain, gridded)
    touched, covered = model_masks(silhouette)
    if diff.sum() < 0.01 * diff.size:
        problems.append(f"only {diff.sum()} pixels changed (under 1% of the image): no grid")
    if np.any(diff & covered):
        problems.append(f"{np.sum(diff & covered)} pixels the model covers fully changed: the grid is not behind it")
    rows = np.nonzero(diff.any(axis=1))[0]
    if rows.size and rows.min() < SIZE // 2:
        problems.append(f"changed pixels from row {rows.min()}, above the horizon (row {SIZE // 2})")
    model_rows, model_cols = np.nonzero(touched)
    bottom, left, right = model_rows.max(), model_cols.min(), model_cols.max()
    if not diff[bottom + 1:].any():
        problems.append(f"nothing changed below the model's lowest row {bottom}")
    for side, cols in (("left", slice(0, left)), ("right", slice(right + 1, SIZE))):
        if not diff[SIZE // 2:, cols].any():
            problems.append(f"nothing changed {side} of the model")
    return problems


def wireframe_problems(plain, lined, silhouette):
    """What is wrong with `lined` as the plain picture plus black edges on the model."""
    problems = []
    diff = changed(plain, lined)
    touched, covered = model_masks(silhouette)
    if diff.sum() < 0.02 * touched.sum():
        problems.append(f"only {diff.sum()} pixels changed, under 2% of the model's {touched.sum()}")
    # A line along the outline is centred on it: half a pixel of it falls outside, so one pixel around
    # the silhouette is the lines' too.
    near = touched.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            near |= np.roll(np.roll(touched, dy, axis=0), dx, axis=1)
    if np.any(diff & ~near):
        problems.append(f"{np.sum(diff & ~near)} pixels off the model (and the pixel around it) changed")
    if np.any(lined > plain):
        problems.append(f"{np.sum(np.any(lined > plain, axis=2))} pixels got lighter: the lines are not black")
    black = diff & np.all(lined <= 8, axis=2)
    if black.sum() < 20:
        problems.append(f"{black.sum()} black line pixels (at most level 8), expected at least 20")
    return problems


def require(problems, what):
    if problems:
        raise Failure(f"{what}:\n  " + "\n  ".join(problems))
    print(f"ok: {what}")


def require_rejected(problems, what):
    if not problems:
        raise Failure(f"{what}: the check accepted a picture it must reject")
    print(f"ok: {what} is rejected: {problems[0]}")


def case_grid(s):
    plain = levels(s.render("plain"))
    silhouette = levels(s.render("silhouette", "--shading", "silhouette"))
    gridded = levels(s.render("grid", "--grid"))
    require(grid_problems(plain, gridded, silhouette), "--grid: behind the model, below the horizon, around it")
    # From below (the camera under the ground) the grid lies between the camera and the model: the same
    # check must report covered pixels that changed.
    below = ("--axis-angle", "1,0,0,-35")
    require_rejected(grid_problems(levels(s.render("plain_below", *below)), levels(s.render("grid_below", "--grid", *below)),
                                   levels(s.render("silhouette_below", "--shading", "silhouette", *below))),
                     "the grid seen from below, in front of the model")
    require_rejected(grid_problems(plain, levels(s.render("wireframe", "--wireframe")), silhouette),
                     "the wireframe's pixels as a grid")


def case_grid_up_z(s):
    y_up = s.render("grid_y_up", "--grid")
    z_up = s.render("grid_z_up", "--grid", "--up", "+Z", up="Z")
    if not s.matches(z_up, y_up):
        raise Failure(f"the Z-up model with --up +Z --grid ({z_up}) is not the Y-up model's --grid ({y_up})")
    print("ok: --up +Z puts the grid under the Z-up model as under the Y-up one")
    require(grid_problems(levels(s.render("plain_z_up", "--up", "+Z", up="Z")), levels(z_up),
                          levels(s.render("silhouette_z_up", "--up", "+Z", "--shading", "silhouette", up="Z"))),
            "--up +Z --grid: behind the model, below the horizon, around it")
    turned = s.render("grid_z_turned", "--grid", "--axis-angle", "1,0,0,-90", up="Z")
    if s.matches(turned, y_up):
        raise Failure(f"the grid of --axis-angle 1,0,0,-90 ({turned}) lies under the model: it must follow --up only")
    print("ok: the same turn by --axis-angle keeps the grid across the scene's Y (it differs)")


def case_wireframe(s):
    plain = levels(s.render("plain", "--axis-angle", "1,1,0,30"))
    silhouette = levels(s.render("silhouette", "--shading", "silhouette", "--axis-angle", "1,1,0,30"))
    lined = levels(s.render("wireframe", "--wireframe", "--axis-angle", "1,1,0,30"))
    require(wireframe_problems(plain, lined, silhouette), "--wireframe: black edges inside the silhouette")
    require_rejected(wireframe_problems(plain, levels(s.render("grid", "--grid", "--axis-angle", "1,1,0,30")), silhouette),
                     "the grid's pixels as a wireframe")


def case_measuring(s):
    plain = s.render("coordinates", "--shading", "coordinates")
    overlaid = s.render("coordinates_overlaid", "--shading", "coordinates", "--grid", "--wireframe")
    if plain.read_bytes() != overlaid.read_bytes():
        raise Failure(f"--shading coordinates with overlays ({overlaid}) differs from without ({plain})")
    lit_plain, lit = s.render("lit"), s.render("lit_overlaid", "--grid", "--wireframe")
    if lit_plain.read_bytes() == lit.read_bytes():
        raise Failure("the lit picture with --grid --wireframe is the plain one's bytes: the check cannot fail")
    print("ok: the measuring modes never get overlays (and the lit picture does)")


CASES = {"grid": case_grid, "grid_up_z": case_grid_up_z, "wireframe": case_wireframe, "measuring": case_measuring}

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("workdir", help="the folder to write into (the case's folder below it)")
    parser.add_argument("case", choices=CASES)
    args = parser.parse_args()
    quatview, workdir, case = args.quatview, args.workdir, args.case
    try:
        CASES[case](Session(quatview, Path(workdir) / case))
    except Failure as e:
        print(f"FAIL: {e}")
        sys.exit(1)
