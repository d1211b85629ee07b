#!/usr/bin/env python3
"""Write instanced_forest.glb: a field of low-poly trees drawn with EXT_mesh_gpu_instancing, for looking
at instancing and comparing with other viewers. Standard library only, deterministic (the same bytes
every run: the scatter is a fixed linear congruential sequence).

One tree mesh (a six-sided trunk and three stacked six-sided cones of foliage, 60 triangles, flat
normals, two materials), one instanced node holding 3,000 trees on a round clearing, each with its own
turn about +Y, a slight lean and a size between 0.7 and 1.3 (taller than wide for some), and a
`_SPECIES` custom attribute (kept, not drawn); a green-brown ground disc of 48 segments under them,
and a camera looking across the clearing (`render --camera 0`).
Usage: instanced_forest.py [OUT.glb] (default next to this script)."""
import argparse
import json
import math
import os
import struct

TREES = 3000
RADIUS = 55.0  # of the clearing, metres
SIDES = 6


class Random:
    """Numerical Recipes' LCG: the same numbers on every platform and Python version."""

    def __init__(self, seed):
        self.state = seed

    def uniform(self, low=0.0, high=1.0):
        self.state = (1664525 * self.state + 1013904223) % (1 << 32)
        return low + (high - low) * self.state / float(1 << 32)


def cone(base_y, top_y, radius, top_radius):
    """Flat-shaded side triangles of a frustum (a cone when top_radius is 0) about +Y, and its bottom."""
    triangles = []
    ring = [(math.cos(2 * math.pi * k / SIDES), math.sin(2 * math.pi * k / SIDES)) for k in range(SIDES)]
    for k in range(SIDES):
        (c0, s0), (c1, s1) = ring[k], ring[(k + 1) % SIDES]
        a, b = (radius * c0, base_y, radius * s0), (radius * c1, base_y, radius * s1)
        c, d = (top_radius * c1, top_y, top_radius * s1), (top_radius * c0, top_y, top_radius * s0)
        triangles.append((a, c, b))  # counter-clockwise seen from outside
        if top_radius > 0:
            triangles.append((a, d, c))
        triangles.append(((0.0, base_y, 0.0), a, b))  # the bottom, facing down
    return triangles


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def flat(triangles):
    """POSITION and NORMAL bytes of unindexed flat-shaded triangles, and the POSITION bounds."""
    positions, normals = [], []
    for t in triangles:
        n = normal(*t)
        for p in t:
            positions += p
            normals += n
    low = [min(positions[i::3]) for i in range(3)]
    high = [max(positions[i::3]) for i in range(3)]
    return struct.pack("<%df" % len(positions), *positions), struct.pack("<%df" % len(normals), *normals), low, high


def main(out):
    trunk = cone(0.0, 1.2, 0.18, 0.12)
    foliage = cone(0.8, 2.6, 1.1, 0.0) + cone(1.7, 3.4, 0.85, 0.0) + cone(2.6, 4.2, 0.6, 0.0)
    ground = []
    for k in range(48):
        a0, a1 = 2 * math.pi * k / 48, 2 * math.pi * (k + 1) / 48
        r = RADIUS * 1.15
        ground.append(((0.0, 0.0, 0.0), (r * math.cos(a1), 0.0, r * math.sin(a1)),
                       (r * math.cos(a0), 0.0, r * math.sin(a0))))
    random = Random(20261224)
    translations, rotations, scales, species = [], [], [], []
    while len(species) < TREES:
        x, z = random.uniform(-RADIUS, RADIUS), random.uniform(-RADIUS, RADIUS)
        if x * x + z * z > RADIUS * RADIUS:
            continue
        turn, lean = random.uniform(0, 2 * math.pi), random.uniform(-0.08, 0.08)
        # A turn about +Y, then a small lean about +X: q = q_lean * q_turn, stored x, y, z, w.
        cy, sy, cx, sx = math.cos(turn / 2), math.sin(turn / 2), math.cos(lean / 2), math.sin(lean / 2)
        rotations += [sx * cy, cx * sy, -sx * sy, cx * cy]
        size = random.uniform(0.7, 1.3)
        stretch = random.uniform(0.9, 1.25)
        translations += [x, 0.0, z]
        scales += [size, size * stretch, size]
        species.append(float(int(random.uniform(0, 3))))

    blob = bytearray()
    views, accessors = [], []

    def add(data, count, type_, low=None, high=None, target=None):
        while len(blob) % 4:
            blob.append(0)
        view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)}
        if target:
            view["target"] = target
        blob.extend(data)
        views.append(view)
        accessor = {"bufferView": len(views) - 1, "componentType": 5126, "count": count, "type": type_}
        if low is not None:
            accessor.update(min=low, max=high)
        accessors.append(accessor)
        return len(accessors) - 1

    primitives = []
    for triangles, material in ((trunk, 0), (foliage, 1)):
        p, n, low, high = flat(triangles)
        primitives.append({"attributes": {"POSITION": add(p, 3 * len(triangles), "VEC3", low, high, 34962),
                                          "NORMAL": add(n, 3 * len(triangles), "VEC3", target=34962)},
                           "material": material})
    p, n, low, high = flat(ground)
    ground_primitive = {"attributes": {"POSITION": add(p, 3 * len(ground), "VEC3", low, high, 34962),
                                       "NORMAL": add(n, 3 * len(ground), "VEC3", target=34962)}, "material": 2}
    f = lambda values: struct.pack("<%df" % len(values), *values)  # noqa: E731
    attributes = {"TRANSLATION": add(f(translations), TREES, "VEC3"), "ROTATION": add(f(rotations), TREES, "VEC4"),
                  "SCALE": add(f(scales), TREES, "VEC3"), "_SPECIES": add(f(species), TREES, "SCALAR")}
    material = lambda name, rgb, rough: {"name": name, "pbrMetallicRoughness": {  # noqa: E731
        "baseColorFactor": rgb + [1.0], "metallicFactor": 0.0, "roughnessFactor": rough}}
    doc = {
        "asset": {"version": "2.0", "generator": "quatview assets/instanced_forest.py"},
        "extensionsUsed": ["EXT_mesh_gpu_instancing"],
        "scene": 0,
        "scenes": [{"name": "forest", "nodes": [0, 1, 2]}],
        "nodes": [{"name": "ground", "mesh": 1},
                  {"name": "trees", "mesh": 0, "extensions": {"EXT_mesh_gpu_instancing": {"attributes": attributes}}},
                  # Standing off the clearing's edge, looking across it 14 degrees down.
                  {"name": "walker", "camera": 0, "translation": [0.0, 22.0, 95.0],
                   "rotation": [-0.1218693, 0.0, 0.0, 0.9925462]}],
        "cameras": [{"name": "walker", "type": "perspective",
                     "perspective": {"yfov": 0.75, "znear": 0.5, "zfar": 400.0}}],
        "meshes": [{"name": "tree", "primitives": primitives}, {"name": "ground", "primitives": [ground_primitive]}],
        "materials": [material("bark", [0.23, 0.12, 0.05], 0.9), material("needles", [0.05, 0.22, 0.07], 0.8),
                      material("meadow", [0.16, 0.22, 0.07], 1.0)],
        "buffers": [{"byteLength": 0}],
        "bufferViews": views,
        "accessors": accessors,
    }
    while len(blob) % 4:
        blob.append(0)
    doc["buffers"][0]["byteLength"] = len(blob)
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    with open(out, "wb") as file:
        file.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(blob)))
        file.write(struct.pack("<II", len(text), 0x4E4F534A) + text)
        file.write(struct.pack("<II", len(blob), 0x004E4942) + bytes(blob))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", help="the model to write (default: %(default)s)",
                        default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "instanced_forest.glb"))
    main(parser.parse_args().out)
