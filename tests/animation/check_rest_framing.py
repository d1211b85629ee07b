#!/usr/bin/env python3
"""The rest framing is the rest pose as drawn: skinned by the joints, morphed by the default weights.

  check_rest_framing.py QUATVIEW OUTDIR

For rest_skin.gltf (a strip drawn 6 units right of its vertices by its root joint) and rest_morph.gltf
(a quad whose default weights stretch it to 4 units high), `quatview info --json` must report the box
and bounding sphere of the vertices as appendix_c.py places them at rest (its own skinning and morphing),
within 1e-5. And `render` of rest_skin.gltf with `--background none` must cover pixels, centred: the
covered pixels' box has its centre within 3 pixels of the image's.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "cli"))
import appendix_c  # noqa: E402
import make_models  # noqa: E402
from gltf_file import Gltf  # noqa: E402
from png_samples import read_png  # noqa: E402

SIZE = 96
TOLERANCE = 1e-5


def run(command):
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit("%s failed (exit %d): %s" % (" ".join(command), result.returncode, result.stderr.strip()))
    return result.stdout


def expected_framing(path):
    """(box min, box max, centre, radius) of every drawn vertex at rest, from appendix_c.py."""
    gltf = Gltf(path)
    pose = appendix_c.Pose(gltf)
    points = []
    for n, node in enumerate(gltf.doc["nodes"]):
        if "mesh" in node:
            for p in range(len(gltf.doc["meshes"][node["mesh"]]["primitives"])):
                points.append(appendix_c.vertices_at(gltf, pose, n, p)[0])
    points = np.concatenate(points)
    low, high = points.min(axis=0), points.max(axis=0)
    centre = (low + high) / 2
    return low, high, centre, float(np.linalg.norm(points - centre, axis=1).max())


def check_info(quatview, path):
    info = json.loads(run([quatview, "info", path, "--json"]))
    low, high, centre, radius = expected_framing(path)
    got = {"min": np.array(info["bounds"]["min"]), "max": np.array(info["bounds"]["max"]),
           "center": np.array(info["boundingSphere"]["center"]), "radius": info["boundingSphere"]["radius"]}
    errors = {"min": np.abs(got["min"] - low).max(), "max": np.abs(got["max"] - high).max(),
              "center": np.abs(got["center"] - centre).max(), "radius": abs(got["radius"] - radius)}
    ok = all(e <= TOLERANCE for e in errors.values())
    print("%s %s: framing centre %s radius %.6g, expected %s radius %.6g (largest difference %.2g)"
          % ("ok" if ok else "FAILED", os.path.basename(path), np.round(got["center"], 6).tolist(), got["radius"],
             np.round(centre, 6).tolist(), radius, max(errors.values())))
    return ok


def check_render(quatview, path, out):
    png = os.path.join(out, os.path.basename(path).replace(".gltf", ".png"))
    run([quatview, "render", path, "--size", "%dx%d" % (SIZE, SIZE), "--background", "none", "-o", png])
    width, height, _depth, colour, rows = read_png(png)
    assert colour == 6, "an RGBA PNG"
    covered = [(x, y) for y in range(height) for x in range(width) if rows[y][x][3] > 0]
    if not covered:
        print("FAILED %s: the render is empty" % os.path.basename(png))
        return False
    xs, ys = [x for x, _ in covered], [y for _, y in covered]
    centre = ((min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2)
    offset = max(abs(centre[0] - (width - 1) / 2), abs(centre[1] - (height - 1) / 2))
    ok = offset <= 3
    print("%s %s: %d pixels covered, their box centred %.1f pixels from the image's"
          % ("ok" if ok else "FAILED", os.path.basename(png), len(covered), offset))
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("out", help="the folder to write into")
    args = parser.parse_args()
    quatview, out = args.quatview, args.out
    os.makedirs(out, exist_ok=True)
    results = []
    for name in ("rest_skin.gltf", "rest_morph.gltf"):
        path = os.path.join(out, name)
        make_models.write(name, path)
        results.append(check_info(quatview, path))
    results.append(check_render(quatview, os.path.join(out, "rest_skin.gltf"), out))
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
