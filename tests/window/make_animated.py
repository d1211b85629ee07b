#!/usr/bin/env python3
"""The window tests' animated model, in the spirit of the Khronos glTF Asset Generator.

  make_animated.py OUT.gltf

A slab (1.6 x 0.6 x 1.0, red) with a blue cube on its +X end (so every quarter turn looks different),
two animations and two cameras, two scenes:
  animations  0 "turn": the slab turns 360 degrees about +Y in 2 s (LINEAR rotation keys every
                90 degrees, so each step is a shortest-arc slerp of exactly 90 degrees)
              1 "bob":  the slab rises 0.5 and comes back in 2 s (LINEAR translation)
  cameras     0 "front" (perspective, on +Z), 1 "above" (perspective, looking down -Y)
  scenes      0 "slab" (the default: the slab and the cameras), 1 "cube" (one big green cube)
The same command always writes the same bytes (numpy and the standard library only; the writer is
tests/animation/gltf_file.py).
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "animation"))
from gltf_file import TRIANGLES, UNSIGNED_SHORT, Builder  # noqa: E402

GENERATOR = "quatview tests/window/make_animated.py"
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def box(half):
    """A box's 24 vertices (4 per face, face normals) and 36 indices; `half` its half extents."""
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = np.zeros(3)
            n[axis] = sign
            u = np.zeros(3)
            u[(axis + 1) % 3] = 1.0
            v = np.cross(n, u)
            base = len(positions)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append((n + du * u + dv * v) * np.asarray(half, dtype=np.float64))
                normals.append(n)
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return np.array(positions), np.array(normals), np.array(indices)


def y_rotation(degrees):
    """The unit quaternion (x, y, z, w) of a turn about +Y."""
    half = math.radians(degrees) / 2
    return [0.0, math.sin(half), 0.0, math.cos(half)]


def x_rotation(degrees):
    half = math.radians(degrees) / 2
    return [math.sin(half), 0.0, 0.0, math.cos(half)]


def build():
    b = Builder(GENERATOR)

    def mesh(name, half, color):
        positions, normals, indices = box(half)
        material = b.add("materials", {"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": list(color) + [1.0], "metallicFactor": 0.0, "roughnessFactor": 0.6}})
        primitive = {"attributes": {"POSITION": b.accessor(positions, "VEC3", target=ARRAY_BUFFER, minmax=True),
                                    "NORMAL": b.accessor(normals, "VEC3", target=ARRAY_BUFFER)},
                     "indices": b.accessor(indices, "SCALAR", UNSIGNED_SHORT, target=ELEMENT_ARRAY_BUFFER),
                     "material": material, "mode": TRIANGLES}
        return b.add("meshes", {"name": name, "primitives": [primitive]})

    slab = mesh("slab", (0.8, 0.3, 0.5), (0.8, 0.15, 0.1))
    marker = mesh("marker", (0.25, 0.25, 0.25), (0.1, 0.3, 0.9))
    big = mesh("big cube", (0.7, 0.7, 0.7), (0.2, 0.7, 0.2))
    b.add("cameras", {"name": "front", "type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}})
    b.add("cameras", {"name": "above", "type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}})
    turntable = b.add("nodes", {"name": "turntable", "mesh": slab, "children": [1]})
    b.add("nodes", {"name": "marker", "mesh": marker, "translation": [0.9, 0.2, 0.0]})
    front = b.add("nodes", {"name": "front camera", "camera": 0, "translation": [0.0, 0.6, 4.5],
                            "rotation": x_rotation(-8.0)})
    above = b.add("nodes", {"name": "above camera", "camera": 1, "translation": [0.0, 4.5, 0.0],
                            "rotation": x_rotation(-90.0)})
    cube = b.add("nodes", {"name": "big cube", "mesh": big})
    b.doc["scenes"] = [{"name": "slab", "nodes": [turntable, front, above]}, {"name": "cube", "nodes": [cube]}]
    b.doc["scene"] = 0

    def sampler(times, values, type_):
        return {"input": b.accessor(times, "SCALAR", minmax=True), "output": b.accessor(values, type_),
                "interpolation": "LINEAR"}

    turn_times = [0.0, 0.5, 1.0, 1.5, 2.0]
    turn = sampler(turn_times, [y_rotation(90.0 * i) for i in range(5)], "VEC4")
    b.add("animations", {"name": "turn", "samplers": [turn],
                         "channels": [{"sampler": 0, "target": {"node": turntable, "path": "rotation"}}]})
    bob = sampler([0.0, 1.0, 2.0], [[0, 0, 0], [0, 0.5, 0], [0, 0, 0]], "VEC3")
    b.add("animations", {"name": "bob", "samplers": [bob],
                         "channels": [{"sampler": 0, "target": {"node": turntable, "path": "translation"}}]})
    return b


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out", help="the .gltf to write")
    build().write(parser.parse_args().out)


if __name__ == "__main__":
    main()
