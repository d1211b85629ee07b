"""Picking and measuring from the command line (issue 23, items 2, 3 and 12), on the generated boxes of
picking_model.py (several nodes and materials, a mesh of two primitives, a morphed box, three instances,
a skinned box). The reference is numpy's: the same camera as quatview's framing camera (core/framing.cpp,
written here from its definition: the sphere about the drawn vertices' box, 45 degree field of view,
1.05 margin, the orientation about the sphere's centre), a ray through each pixel's centre, and
Moller-Trumbore against every drawn triangle.

  parts      for every part (node, primitive, instance) and three orientations, a pixel well inside one
             of its triangles: `render --pick` prints that node, mesh, primitive, material, instance and
             triangle, the point within 0.5% of the model's size of numpy's hit (in scene and mesh
             space), and its normal; twins: numpy's ray a pixel off, and the next triangle, must fail
  measure    --measure: each pair of picks prints the distance and delta of numpy's two hits
  background a pixel of the background prints {"pick":null,...}; the image is the same bytes with and
             without --pick
  refused    --pick outside the image, --measure with one pick, --pick with -o - exit 2 with one line
  animated   an animation moves the red box up (inside the scene's box, so the framing stays): `render
             --animation 0 --time 0.5 --pick` picks it where that pose draws it, as numpy casts the
             moved triangles; twin: numpy's rest pose disagrees at those pixels

    python3 picking_test.py QUATVIEW WORKDIR CASE
"""
import argparse
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import picking_model  # noqa: E402

WIDTH, HEIGHT = 160, 120
FOV_Y = math.radians(45)
MARGIN = 1.05
ORIENTATIONS = ["0,1,0,-35", "1,0,0,30", "0,1,0,160", "0,1,0,200"]  # --axis-angle X,Y,Z,DEG


class Failure(Exception):
    pass


def run(quatview, *args, expect=0):
    p = subprocess.run([quatview, *map(str, args)], capture_output=True, text=True, timeout=300)
    if p.returncode != expect:
        raise Failure(f"{' '.join(map(str, args))}: exit {p.returncode} (expected {expect}): {p.stderr.strip()}")
    return p


def axis_angle(text):
    x, y, z, degrees = map(float, text.split(","))
    axis = np.array([x, y, z]) / np.linalg.norm([x, y, z])
    return picking_model.quat_matrix(picking_model.about(axis, degrees))


class Camera:
    """quatview's framing camera for a WIDTH x HEIGHT image of the triangles at `rotation`."""

    def __init__(self, tris, rotation, width=WIDTH, height=HEIGHT):
        points = np.concatenate([t[0] for t in tris])
        low, high = points.min(axis=0), points.max(axis=0)
        self.center = (low + high) / 2
        self.radius = np.linalg.norm(points - self.center, axis=1).max()
        self.size = np.linalg.norm(high - low)  # the model's size: its box's diagonal
        self.width, self.height = width, height
        aspect = width / height
        half_fov = min(math.atan(math.tan(FOV_Y / 2) * aspect), FOV_Y / 2)
        self.distance = self.radius * MARGIN / math.sin(half_fov)
        self.rotation = rotation

    def ray(self, px, py):
        """The ray through the centre of pixel (px, py) (from the top-left), in scene space."""
        aspect = self.width / self.height
        ndc_x = (px + 0.5) / self.width * 2 - 1
        ndc_y = 1 - (py + 0.5) / self.height * 2
        tan = math.tan(FOV_Y / 2)
        direction = np.array([ndc_x * tan * aspect, ndc_y * tan, -1.0])
        origin = self.center + self.rotation.T @ np.array([0, 0, self.distance])
        return origin, self.rotation.T @ direction

    def depth(self, point):
        return -(self.rotation @ (point - self.center) - np.array([0, 0, self.distance]))[2]


def cast(tris, origin, direction):
    """The nearest triangle the ray hits (Moller-Trumbore): (index into tris, point, barycentrics)."""
    v = np.stack([t[0] for t in tris])
    e1, e2 = v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
    s = origin - v[:, 0]
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    w = (q @ direction) * inv
    t = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (u >= 0) & (w >= 0) & (u + w <= 1) & (t > 0)
    if not hit.any():
        return None
    k = int(np.argmin(np.where(hit, t, np.inf)))
    return k, origin + t[k] * direction, (1 - u[k] - w[k], u[k], w[k])


def part_of(tri):
    return tri[1], tri[3], tri[5]  # node, primitive, instance


def cast_grid(tris, camera, step=1):
    """The index of the nearest triangle through every step-th pixel's centre (-1 none), rows x columns."""
    v = np.stack([t[0] for t in tris])
    e1, e2 = v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]
    ys, xs = np.mgrid[0:camera.height:step, 0:camera.width:step]
    rays = [camera.ray(px, py) for px, py in zip(xs.ravel(), ys.ravel())]
    origin = rays[0][0]
    d = np.stack([r[1] for r in rays])                    # R x 3
    p = np.cross(d[:, None, :], e2[None, :, :])           # R x T x 3
    det = np.einsum("tj,rtj->rt", e1, p)
    ok = np.abs(det) > 1e-12
    inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
    s = origin - v[:, 0]                                  # T x 3
    u = np.einsum("tj,rtj->rt", s, p) * inv
    q = np.cross(s, e1)                                   # T x 3
    w = np.einsum("rj,tj->rt", d, q) * inv
    t = np.einsum("tj,tj->t", e2, q)[None, :] * inv
    hit = ok & (u >= 0) & (w >= 0) & (u + w <= 1) & (t > 0)
    nearest = np.argmin(np.where(hit, t, np.inf), axis=1)
    return np.where(hit.any(axis=1), nearest, -1).reshape(xs.shape)


def inner_pixels(tris, camera):
    """Per part, a pixel whose 5x5 neighbourhood all hits one triangle of it (never an edge pixel)."""
    grid = cast_grid(tris, camera, step=2)  # pixel (2i, 2j) at grid[j, i]
    chosen = {}
    for j in range(1, grid.shape[0] - 1):
        for i in range(1, grid.shape[1] - 1):
            k = grid[j, i]
            if k < 0 or part_of(tris[k]) in chosen:
                continue
            if (grid[j - 1:j + 2, i - 1:i + 2] == k).all():
                chosen[part_of(tris[k])] = (2 * i, 2 * j)
    return chosen


def expected(tris, camera, px, py):
    h = cast(tris, *camera.ray(px, py))
    if h is None:
        return None
    k, point, bary = h
    tri = tris[k]
    normal = np.cross(tri[0][1] - tri[0][0], tri[0][2] - tri[0][0])
    normal /= np.linalg.norm(normal)
    if normal @ camera.ray(px, py)[1] > 0:
        normal = -normal
    model = bary[0] * tri[7][0] + bary[1] * tri[7][1] + bary[2] * tri[7][2]
    return {"node": tri[1], "mesh": tri[2], "primitive": tri[3], "material": tri[4],
            "instance": None if tri[5] < 0 else tri[5], "triangle": tri[6], "world": point, "model": model,
            "normal": normal, "depth": camera.depth(point)}


def mismatch(pick, want, camera):
    """What differs between a printed pick and numpy's (empty: they agree)."""
    problems = []
    for key in ("node", "mesh", "primitive", "material", "instance", "triangle"):
        if pick[key] != want[key]:
            problems.append(f"{key} {pick[key]} != {want[key]}")
    tolerance = 0.005 * camera.size
    for key in ("world", "model"):
        error = np.linalg.norm(np.array(pick[key]) - want[key])
        if error > tolerance:
            problems.append(f"{key} {pick[key]} is {error:.4g} from {want[key].round(4).tolist()} (> {tolerance:.4g})")
    if np.degrees(np.arccos(np.clip(np.array(pick["normal"]) @ want["normal"], -1, 1))) > 0.5:
        problems.append(f"normal {pick['normal']} != {want['normal'].round(4).tolist()}")
    if abs(pick["depth"] - want["depth"]) > tolerance:
        problems.append(f"depth {pick['depth']} != {want['depth']:.5g}")
    return problems


def picked(quatview, model, orientation, pixels, work, *more):
    out = work / "picked.png"
    args = ["render", model, "-o", out, "--size", f"{WIDTH}x{HEIGHT}", "--axis-angle", orientation, *more]
    for px, py in pixels:
        args += ["--pick", f"{px},{py}"]
    lines = run(quatview, *args).stdout.splitlines()
    return [json.loads(line) for line in lines]


def write_model(work):
    path = work / "boxes.gltf"
    path.write_text(picking_model.scene())
    return path, picking_model.triangles()


def parts(quatview, work):
    model, tris = write_model(work)
    seen = set()
    for orientation in ORIENTATIONS:
        camera = Camera(tris, axis_angle(orientation))
        chosen = inner_pixels(tris, camera)
        pixels = list(chosen.values())
        lines = picked(quatview, model, orientation, pixels, work)
        if len(lines) != len(pixels):
            raise Failure(f"{len(pixels)} picks printed {len(lines)} lines")
        for (px, py), line in zip(pixels, lines):
            pick = line["pick"]
            if pick is None or (pick["x"], pick["y"]) != (px, py):
                raise Failure(f"{orientation}: the pick at {px},{py} printed {line}")
            want = expected(tris, camera, px, py)
            problems = mismatch(pick, want, camera)
            if problems:
                raise Failure(f"{orientation}: pick at {px},{py}: " + "; ".join(problems))
            # Twins: numpy's ray a pixel off, and a wrong triangle, must be told apart.
            off = expected(tris, camera, px + 1, py)
            if off and not mismatch(pick, off, camera):
                raise Failure(f"{orientation}: a ray a pixel off from {px},{py} was not told apart")
            wrong = dict(want, triangle=want["triangle"] ^ 1)
            if not mismatch(pick, wrong, camera):
                raise Failure("a wrong triangle was not told apart")
            seen.add((pick["node"], pick["primitive"], pick["instance"]))
    every = {part_of(t)[:2] + (None if t[5] < 0 else t[5],) for t in tris}
    if every - seen:
        raise Failure(f"parts never picked: {sorted(every - seen, key=str)}")
    print(f"parts: {len(seen)} parts picked as numpy casts them, over {len(ORIENTATIONS)} orientations")


def measure(quatview, work):
    model, tris = write_model(work)
    orientation = ORIENTATIONS[1]
    camera = Camera(tris, axis_angle(orientation))
    pixels = list(inner_pixels(tris, camera).values())[:4]
    lines = picked(quatview, model, orientation, pixels, work, "--measure")
    measures = [line["measure"] for line in lines if "measure" in line]
    if len(measures) != 2 or len(lines) != 6:
        raise Failure(f"4 picks with --measure printed {len(lines)} lines, {len(measures)} measurements")
    for m, (a, b) in zip(measures, [(0, 1), (2, 3)]):
        pa = expected(tris, camera, *pixels[a])["world"]
        pb = expected(tris, camera, *pixels[b])["world"]
        tolerance = 0.005 * camera.size
        if abs(m["distance"] - np.linalg.norm(pb - pa)) > tolerance:
            raise Failure(f"distance {m['distance']} != numpy's {np.linalg.norm(pb - pa)}")
        if np.abs(np.array(m["delta"]) - (pb - pa)).max() > tolerance:
            raise Failure(f"delta {m['delta']} != numpy's {(pb - pa).tolist()}")
        # Twin: the distance to a point a pixel off must be told apart... at this size, a pixel is more than
        # the tolerance across the model.
        pc = expected(tris, camera, pixels[b][0] + 1, pixels[b][1])["world"]
        if abs(np.linalg.norm(pc - pa) - m["distance"]) <= 1e-4 * camera.size:
            raise Failure("a measurement to a point a pixel off was not told apart")
    print(f"measure: {len(measures)} distances as numpy's ({measures[0]['distance']:.5g}, {measures[1]['distance']:.5g})")


def background(quatview, work):
    model, _ = write_model(work)
    lines = picked(quatview, model, ORIENTATIONS[0], [(0, 0), (WIDTH - 1, HEIGHT - 1)], work)
    if lines != [{"pick": None, "x": 0, "y": 0}, {"pick": None, "x": WIDTH - 1, "y": HEIGHT - 1}]:
        raise Failure(f"the background's picks printed {lines}")
    with_picks = (work / "picked.png").read_bytes()
    run(quatview, "render", model, "-o", work / "plain.png", "--size", f"{WIDTH}x{HEIGHT}", "--axis-angle",
        ORIENTATIONS[0])
    if (work / "plain.png").read_bytes() != with_picks:
        raise Failure("--pick changed the image's bytes")
    print("background: null picks, the same image bytes")


def refused(quatview, work):
    model, _ = write_model(work)
    size = ["--size", f"{WIDTH}x{HEIGHT}"]
    for args, says in ((["--pick", f"{WIDTH},0"], "outside"), (["--pick", "1,2", "--measure"], "two"),
                       (["--pick", "x,2"], "--pick"), (["--pick", "1"], "X,Y")):
        p = run(quatview, "render", model, "-o", work / "r.png", *size, *args, expect=2)
        if says not in p.stderr or len(p.stderr.strip().splitlines()) != 1:
            raise Failure(f"{args}: {p.stderr!r}")
    p = run(quatview, "render", model, "-o", "-", *size, "--pick", "1,1", expect=2)
    if "standard output" not in p.stderr:
        raise Failure(f"--pick with -o -: {p.stderr!r}")
    print("refused: 5 bad uses exit 2 with one line")


RISE = 0.6  # how far the animation lifts the red box over its second (it stays inside the scene's box)


def animated(quatview, work):
    doc = json.loads(picking_model.scene())
    data = np.array([0.0, 1.0], np.float32).tobytes() + np.array([[-2, 0, 0], [-2, RISE, 0]], np.float32).tobytes()
    buffer = len(doc["buffers"])
    doc["buffers"].append({"byteLength": len(data), "uri": "data:application/octet-stream;base64,"
                           + __import__("base64").b64encode(data).decode()})
    doc["bufferViews"] += [{"buffer": buffer, "byteOffset": 0, "byteLength": 8},
                           {"buffer": buffer, "byteOffset": 8, "byteLength": 24}]
    views = len(doc["bufferViews"])
    doc["accessors"] += [{"bufferView": views - 2, "componentType": 5126, "count": 2, "type": "SCALAR",
                          "min": [0.0], "max": [1.0]},
                         {"bufferView": views - 1, "componentType": 5126, "count": 2, "type": "VEC3"}]
    accessors = len(doc["accessors"])
    doc["animations"] = [{"name": "rise", "samplers": [{"input": accessors - 2, "output": accessors - 1}],
                          "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]
    if doc["nodes"][0].get("translation") != [-2.0, 0.0, 0.0]:
        raise Failure(f"the red box's node moved in picking_model.py: {doc['nodes'][0]}")
    model = work / "rising.gltf"
    model.write_text(json.dumps(doc))
    rest = picking_model.triangles()
    lift = np.array([0, RISE * 0.5, 0])  # at t = 0.5
    posed = [(t[0] + lift,) + t[1:] if t[1] == 0 else t for t in rest]
    orientation = ORIENTATIONS[0]
    camera = Camera(rest, axis_angle(orientation))  # the posed box stays inside the rest box
    red = [p for part, p in inner_pixels(posed, camera).items() if part[0] == 0]
    grid = cast_grid(posed, camera)
    # Also pixels of the moved box that the rest pose leaves to the background or another part.
    moved = [(x, y) for y in range(2, camera.height - 2, 3) for x in range(2, camera.width - 2, 3)
             if (grid[y - 1:y + 2, x - 1:x + 2] >= 0).all() and len({posed[k][1] for k in grid[y - 1:y + 2, x - 1:x + 2].ravel()}) == 1
             and posed[grid[y, x]][1] == 0 and (expected(rest, camera, x, y) or {}).get("node") != 0]
    pixels = red + moved[:3]
    if not red or not moved:
        raise Failure(f"no pixels to pick the moved box at: {red}, {moved}")
    lines = picked(quatview, model, orientation, pixels, work, "--animation", "0", "--time", "0.5")
    disagreeing = 0
    for (px, py), line in zip(pixels, lines):
        pick = line["pick"]
        want = expected(posed, camera, px, py)
        if pick is None:
            raise Failure(f"the pick at {px},{py} of the posed box printed {line}")
        problems = mismatch(pick, want, camera)
        if problems:
            raise Failure(f"posed pick at {px},{py}: " + "; ".join(problems))
        at_rest = expected(rest, camera, px, py)
        disagreeing += at_rest is None or bool(mismatch(pick, at_rest, camera))
    if disagreeing != len(pixels):
        raise Failure(f"the rest pose agrees with {len(pixels) - disagreeing} of the posed picks (the twin)")
    print(f"animated: {len(pixels)} picks of the box where t = 0.5 draws it, none where the rest pose does")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("work", type=Path, help="the folder to write into")
    parser.add_argument("case", choices=["parts", "measure", "background", "refused", "animated"])
    args = parser.parse_args()
    quatview, work, case = args.quatview, args.work, args.case
    work.mkdir(parents=True, exist_ok=True)
    {"parts": parts, "measure": measure, "background": background, "refused": refused,
     "animated": animated}[case](quatview, work)


if __name__ == "__main__":
    try:
        main()
    except Failure as e:
        print(f"FAIL: {e}")
        sys.exit(1)
