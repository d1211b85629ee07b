#!/usr/bin/env python3
"""The animation tests' models, generated in the spirit of the Khronos glTF Asset Generator.

  make_models.py OUTDIR   writes into OUTDIR:
    interpolation.gltf  InterpolationTest-like: a grid of cubes, one per path (translation, rotation,
                        scale, weights) and mode (STEP, LINEAR, CUBICSPLINE), each under a placed parent;
                        keys at uneven intervals (so tangent scaling shows), consecutive rotation keys
                        with a negative dot product; animations "InterpolationTest" (samplers with
                        different inputs), "Late" (its own range, 1.5-4 s) and "Constant" (one-key
                        samplers).
    skin2.gltf          a column skinned to two joints (no inverseBindMatrices: identity), blended
                        weights, the joints bent by LINEAR and CUBICSPLINE rotations under an animated
                        armature node; the skinned mesh's own node is moved (which must be ignored).
    skin3.gltf          the same with three joints and inverse bind matrices, a STEP rotation on the third.
    morph.gltf          a cube with two position targets under a turned node, mesh and node default
                        weights, animations "Morph" (CUBICSPLINE weights) and "MorphLinear" (LINEAR).
    rest_skin.gltf      a strip of quads skinned to a root joint and its child (in the manner of the
                        Khronos SimpleSkin, written here), no animation; the root joint's rest
                        translation is (6, 0, 0) while the inverse bind matrices hold the bind pose at the
                        origin, so the strip is drawn 6 units to the right of its vertices.
    rest_morph.gltf     a quad with one position target (the top edge up by 3) and default mesh weight
                        0.5 under a node with weights [1.0], no animation: drawn fully morphed.
Each animated model but interpolation.gltf has eight small static marker cubes at the corners of a box that
holds the whole motion, so its framing is the same at every pose and for a static copy.
The same command always writes the same bytes (numpy and the standard library only).
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gltf_file import FLOAT, TRIANGLES, UNSIGNED_BYTE, UNSIGNED_SHORT, Builder  # noqa: E402

GENERATOR = "quatview tests/animation/make_models.py"
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def rot(axis, degrees):
    """Unit quaternion (x, y, z, w) turning `degrees` about `axis`."""
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    half = math.radians(degrees) / 2
    return np.concatenate([axis * math.sin(half), [math.cos(half)]])


def qmul(a, b):
    """Hamilton product of (x, y, z, w) quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def box(half):
    """A box's 24 vertices (4 per face, face normals) and 36 indices."""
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
                positions.append((n + du * u + dv * v) * half)
                normals.append(n)
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return np.array(positions), np.array(normals), np.array(indices)


class Model(Builder):
    def __init__(self):
        super().__init__(GENERATOR)
        self.doc["scene"] = 0
        self.doc["scenes"] = [{"nodes": []}]

    def material(self, name, color, double_sided=False):
        m = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": list(color) + [1.0], "metallicFactor": 0.0,
                                                    "roughnessFactor": 0.6}}
        if double_sided:
            m["doubleSided"] = True
        return self.add("materials", m)

    def mesh(self, name, positions, normals, indices, material, extra=None, targets=None, weights=None):
        attributes = {"POSITION": self.accessor(positions, "VEC3", target=ARRAY_BUFFER, minmax=True),
                      "NORMAL": self.accessor(normals, "VEC3", target=ARRAY_BUFFER)}
        attributes.update(extra or {})
        primitive = {"attributes": attributes, "mode": TRIANGLES, "material": material,
                     "indices": self.accessor(indices, "SCALAR", UNSIGNED_SHORT, ELEMENT_ARRAY_BUFFER)}
        if targets:
            primitive["targets"] = [{"POSITION": self.accessor(t, "VEC3", minmax=True)} for t in targets]
        mesh = {"name": name, "primitives": [primitive]}
        if weights is not None:
            mesh["weights"] = list(weights)
        return self.add("meshes", mesh)

    def node(self, name, parent=None, **fields):
        node = {"name": name}
        for key, value in fields.items():
            node[key] = [float(x) for x in value] if isinstance(value, np.ndarray) else value
        index = self.add("nodes", node)
        if parent is None:
            self.doc["scenes"][0]["nodes"].append(index)
        else:
            self.doc["nodes"][parent].setdefault("children", []).append(index)
        return index

    def markers(self, corner):
        """Eight small static cubes at (+-x, +-y, +-z) = corner."""
        positions, normals, indices = box(0.12)
        mesh = self.mesh("marker", positions, normals, indices, self.material("marker", (0.9, 0.9, 0.9)))
        for i in range(8):
            sign = np.array([1.0 if i & (1 << a) else -1.0 for a in range(3)])
            self.node("marker%d" % i, mesh=mesh, translation=sign * np.asarray(corner))

    def sampler(self, times, values, interpolation, width):
        """An animation sampler (input and output accessors); values: key rows (x3 for CUBICSPLINE)."""
        values = np.asarray(values, dtype=np.float64).reshape(-1, width)
        type_ = {1: "SCALAR", 3: "VEC3", 4: "VEC4"}[width]
        return {"input": self.accessor(np.asarray(times), "SCALAR", minmax=True),
                "output": self.accessor(values, type_), "interpolation": interpolation}

    def animation(self, name, channels):
        """channels: (node, path, times, values, interpolation); weights values are rows of targets."""
        samplers, out = [], []
        for node, path, times, values, interpolation in channels:
            values = np.asarray(values, dtype=np.float64)
            s = self.sampler(times, values.reshape(-1), interpolation, 1 if path == "weights" else values.shape[-1])
            samplers.append(s)
            out.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})
        self.add("animations", {"name": name, "channels": out, "samplers": samplers})


def cubic(values, tangents_in, tangents_out):
    """CUBICSPLINE rows: in-tangent, value, out-tangent per key."""
    rows = []
    for a, v, b in zip(tangents_in, values, tangents_out):
        rows += [a, v, b]
    return np.array(rows, dtype=np.float64)


def interpolation_model(out_path):
    m = Model()
    positions, normals, indices = box(0.5)
    colors = {"STEP": (0.85, 0.3, 0.25), "LINEAR": (0.3, 0.75, 0.35), "CUBICSPLINE": (0.3, 0.45, 0.9)}
    cube = {mode: m.mesh("cube_" + mode, positions, normals, indices, m.material(mode, c)) for mode, c in colors.items()}
    up = np.zeros_like(positions)
    up[positions[:, 1] > 0, 1] = 0.6
    out = np.zeros_like(positions)
    out[positions[:, 0] > 0, 0] = 0.5
    morph = {mode: m.mesh("morph_" + mode, positions, normals, indices, m.material("morph " + mode, c), targets=[up, out],
                          weights=[0.1, 0.2]) for mode, c in colors.items()}
    nodes = {}
    for row, path in enumerate(("translation", "rotation", "scale", "weights")):
        for column, mode in enumerate(colors):
            slot = m.node("slot %s %s" % (path, mode), translation=np.array([3.0 * column - 3.0, 4.5 - 3.0 * row, 0.0]),
                          rotation=rot((0, 1, 0), 10.0 * column))
            mesh = morph[mode] if path == "weights" else cube[mode]
            nodes[path, mode] = m.node("%s %s" % (path, mode), slot, mesh=mesh)

    times = {"translation": [0.0, 0.8, 2.0, 2.5], "rotation": [0.2, 1.0, 1.7, 3.1], "scale": [0.0, 0.5, 1.75, 2.5],
             "weights": [0.1, 0.6, 1.9, 2.4]}
    q = [rot((0, 0, 1), 0), rot((1, 1, 0), 100), rot((0, 1, 0), -150), rot((0, 0, 1), 60)]
    if np.dot(q[1], q[2]) > 0:  # stored so that the shorter arc needs the second key negated
        q[2] = -q[2]
    keys = {"translation": [(0, 0, 0), (0.8, 0.4, 0), (-0.5, 0.9, 0.3), (0.2, -0.6, 0)],
            "rotation": q,
            "scale": [(1, 1, 1), (1.5, 0.5, 1), (0.6, 1.3, 0.8), (1, 1, 1)],
            "weights": [(0, 0), (1, 0), (0.3, 0.8), (0, 0.2)]}
    tangents = {"translation": [(0.5, -1.0, 0.2), (1.5, -0.5, 0.2), (-1.0, 2.0, 0.5), (0.3, 0.3, -0.3)],
                "rotation": [(0.1, -0.2, 0.05, 0.1), (0.3, 0.1, -0.2, 0.0), (-0.2, 0.25, 0.1, -0.1), (0.1, 0.0, 0.2, 0.1)],
                "scale": [(0.2, 0.2, 0.2), (-1.0, 0.8, 0.0), (0.5, -0.6, 0.4), (0.1, -0.1, 0.1)],
                "weights": [(0.5, 0.0), (-1.5, 1.0), (0.8, -0.6), (0.0, 0.4)]}
    # CUBICSPLINE rotations are interpolated component-wise: keep its keys in one hemisphere.
    cubic_q = [rot((0, 0, 1), 0), rot((1, 1, 0), 70), rot((0, 1, 0), -40), rot((0, 0, 1), 30)]
    channels = []
    for path in keys:
        for mode in colors:
            values = np.array(cubic_q if (path, mode) == ("rotation", "CUBICSPLINE") else keys[path], dtype=np.float64)
            if mode == "CUBICSPLINE":
                t = np.array(tangents[path])
                values = cubic(values, t, -0.7 * t)
            channels.append((nodes[path, mode], path, times[path], values, mode))
    m.animation("InterpolationTest", channels)

    late = [(nodes["rotation", "LINEAR"], "rotation", [1.5, 3.0], [rot((1, 0, 0), 20), -rot((1, 0, 0), 190)], "LINEAR"),
            (nodes["translation", "CUBICSPLINE"], "translation", [2.0, 2.5, 4.0],
             cubic(np.array([(0, 0, 0), (0.4, 0.8, -0.2), (-0.3, 0.1, 0.5)]),
                   np.array([(1, 1, 0), (2.0, -1.0, 0.5), (0.5, 0.5, 0.5)]),
                   np.array([(0.5, -2.0, 0.0), (-1.0, 0.5, 1.0), (0.2, 0.2, 0.2)])), "CUBICSPLINE"),
            (nodes["weights", "STEP"], "weights", [1.5, 2.2, 4.0], [(0.2, 0.4), (0.9, 0.1), (0.5, 0.5)], "STEP"),
            (nodes["scale", "LINEAR"], "scale", [1.6, 3.9], [(0.5, 0.5, 0.5), (1.4, 1.0, 0.7)], "LINEAR")]
    m.animation("Late", late)
    constant = [(nodes["translation", "LINEAR"], "translation", [1.0], [(0.3, 0.2, 0.1)], "LINEAR"),
                (nodes["scale", "STEP"], "scale", [0.5], [(1.2, 0.8, 1.0)], "STEP"),
                (nodes["rotation", "STEP"], "rotation", [0.75], [rot((0, 1, 1), 45)], "STEP"),
                (nodes["weights", "CUBICSPLINE"], "weights", [0.5, 0.75],
                 cubic(np.array([(0.0, 1.0), (1.0, 0.0)]), np.array([(1.0, 1.0), (-2.0, 2.0)]),
                       np.array([(3.0, -3.0), (1.0, 1.0)])), "CUBICSPLINE")]
    m.animation("Constant", constant)
    m.write(out_path)


def skin_model(path, bones):
    """A column of `bones` units along +Y, skinned to a chain of `bones` joints (see the docstring)."""
    m = Model()
    half, step = 0.4, 0.25
    armature_rest_t = np.array([0.0, -bones / 2.0, 0.0])
    armature_rest_r = rot((0, 1, 0), 20)
    armature = m.node("Armature", translation=armature_rest_t, rotation=armature_rest_r)
    joints = []
    for j in range(bones):
        joints.append(m.node("joint%d" % j, joints[-1] if joints else armature,
                             translation=np.array([0.0, 1.0 if j else 0.0, 0.0])))
    # Side faces of a square column, rings every `step`, in the armature's space.
    positions, normals, joint_index, joint_weight, indices = [], [], [], [], []
    rings = int(round(bones / step)) + 1
    for side in range(4):
        angle = math.pi / 2 * side
        n = np.array([math.sin(angle), 0.0, math.cos(angle)])
        u = np.array([math.cos(angle), 0.0, -math.sin(angle)])
        base = len(positions)
        for r in range(rings):
            y = r * step
            for du in (-1.0, 1.0):
                positions.append(n * half + u * half * du + np.array([0.0, y, 0.0]))
                normals.append(n)
                j = min(int(y), bones - 1)
                w = np.zeros(4)
                ji = np.zeros(4, dtype=int)
                boundary = round(y)
                if 0 < boundary < bones and abs(y - boundary) < 0.5:  # blend the two joints around a boundary
                    upper = 0.5 + (y - boundary)
                    ji[:2] = (boundary, boundary - 1)
                    w[:2] = (upper, 1.0 - upper)
                else:
                    ji[0], w[0] = j, 1.0
                joint_index.append(ji)
                joint_weight.append(w)
        for r in range(rings - 1):
            a = base + 2 * r
            indices += [a, a + 1, a + 3, a, a + 3, a + 2]
    positions = np.array(positions)
    armature_matrix = np.eye(4)
    x, y, z, w = armature_rest_r
    rotation = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    armature_matrix[:3, :3] = rotation
    armature_matrix[:3, 3] = armature_rest_t
    skin = {"joints": joints, "skeleton": armature}
    if bones == 3:  # authored at the bind pose in world space, with inverse bind matrices
        positions = positions @ rotation.T + armature_rest_t
        normals = np.array(normals) @ rotation.T
        ibm = []
        for j in range(bones):
            bind = armature_matrix.copy()
            bind[:3, 3] += rotation @ np.array([0.0, float(j), 0.0])
            ibm.append(np.linalg.inv(bind).T.reshape(-1))  # column-major
        skin["inverseBindMatrices"] = m.accessor(np.array(ibm), "MAT4")
    extra = {"JOINTS_0": m.accessor(np.array(joint_index), "VEC4", UNSIGNED_BYTE, ARRAY_BUFFER),
             "WEIGHTS_0": m.accessor(np.array(joint_weight), "VEC4", FLOAT, ARRAY_BUFFER)}
    mesh = m.mesh("column", positions, np.array(normals), np.array(indices),
                  m.material("column", (0.8, 0.55, 0.3), double_sided=True), extra=extra)
    skin_index = m.add("skins", skin)
    m.node("Column", mesh=mesh, skin=skin_index, translation=np.array([0.3, 0.0, 0.0]))
    m.markers((3.5, 3.5, 2.0))

    channels = [
        (joints[0], "rotation", [0.0, 1.0, 2.0],
         [rot((0, 0, 1), 0), rot((0, 0, 1), 35), qmul(rot((0, 0, 1), -25), rot((1, 0, 0), 15))], "LINEAR"),
        (joints[1], "rotation", [0.0, 0.7, 2.0],
         cubic(np.array([rot((0, 0, 1), 0), rot((0, 0, 1), 40), rot((0, 0, 1), 10)]),
               np.array([(0, 0, 0, 0), (0.0, 0.0, 0.2, -0.05), (0, 0, 0, 0)]),
               np.array([(0.0, 0.0, 0.3, 0.0), (0.0, 0.0, -0.1, 0.02), (0, 0, 0, 0)])), "CUBICSPLINE"),
        (armature, "translation", [0.0, 1.0, 2.0],
         [armature_rest_t, armature_rest_t + (0.3, 0.0, 0.2), armature_rest_t], "LINEAR")]
    if bones == 3:
        channels.append((joints[2], "rotation", [0.0, 1.2], [rot((1, 0, 0), 0), rot((1, 0, 0), 30)], "STEP"))
    m.animation("Bend", channels)
    m.write(path)


def morph_model(path):
    m = Model()
    positions, normals, indices = box(0.75)
    up = np.zeros_like(positions)
    up[positions[:, 1] > 0, 1] = 1.0
    out = np.zeros_like(positions)
    out[positions[:, 0] > 0, 0] = 0.8
    out[positions[:, 0] < 0, 0] = 0.3
    mesh = m.mesh("blob", positions, normals, indices, m.material("blob", (0.35, 0.6, 0.85)), targets=[up, out],
                  weights=[0.1, 0.9])
    blob = m.node("Blob", mesh=mesh, translation=np.array([0.2, -0.3, 0.0]), rotation=rot((0, 1, 0), 25),
                  weights=[0.25, 0.5])
    m.markers((2.5, 2.5, 2.5))
    m.animation("Morph", [(blob, "weights", [0.0, 1.0, 2.5],
                           cubic(np.array([(0.0, 0.0), (1.0, 0.3), (0.2, 1.0)]), np.array([(0.0, 0.0), (0.5, -1.0), (1.0, 0.5)]),
                                 np.array([(2.0, 0.5), (-0.5, 1.0), (0.0, 0.0)])), "CUBICSPLINE")])
    m.animation("MorphLinear", [(blob, "weights", [0.0, 2.0], [(1.0, 0.0), (0.0, 1.0)], "LINEAR")])
    m.write(path)


def strip(columns_y):
    """A vertical strip of quads, x in [-0.5, 0.5], its vertex rows at heights columns_y (pairs left, right)."""
    positions, indices = [], []
    for r, y in enumerate(columns_y):
        positions += [(-0.5, y, 0.0), (0.5, y, 0.0)]
        if r:
            a = 2 * (r - 1)
            indices += [a, a + 1, a + 3, a, a + 3, a + 2]
    return np.array(positions), np.array([(0.0, 0.0, 1.0)] * len(positions)), np.array(indices)


def rest_skin_model(path):
    m = Model()
    heights = [0.0, 0.5, 1.0, 1.5, 2.0]
    positions, normals, indices = strip(heights)
    joint_index, joint_weight = [], []
    for y in heights:
        for _side in range(2):
            upper = min(max(y - 0.5, 0.0), 1.0)  # the lower half follows the root, the upper the child
            joint_index.append((0, 1, 0, 0))
            joint_weight.append((1.0 - upper, upper, 0.0, 0.0))
    extra = {"JOINTS_0": m.accessor(np.array(joint_index), "VEC4", UNSIGNED_SHORT, ARRAY_BUFFER),
             "WEIGHTS_0": m.accessor(np.array(joint_weight), "VEC4", FLOAT, ARRAY_BUFFER)}
    mesh = m.mesh("strip", positions, normals, indices, m.material("strip", (0.8, 0.5, 0.3), double_sided=True),
                  extra=extra)
    skinned = m.node("Strip", mesh=mesh)
    root = m.node("Root", translation=np.array([6.0, 0.0, 0.0]))
    child = m.node("Child", root, translation=np.array([0.0, 1.0, 0.0]), rotation=rot((0, 0, 1), 30))
    bind = [np.eye(4), np.eye(4)]
    bind[1][1, 3] = -1.0  # the child joint's bind pose is (0, 1, 0): its inverse moves down by 1
    inverse_bind = m.accessor(np.array([b.T.reshape(-1) for b in bind]), "MAT4")  # column-major
    m.doc["nodes"][skinned]["skin"] = m.add("skins", {"joints": [root, child], "inverseBindMatrices": inverse_bind})
    m.write(path)


def rest_morph_model(path):
    m = Model()
    positions, normals, indices = strip([0.0, 1.0])
    up = np.zeros_like(positions)
    up[positions[:, 1] > 0, 1] = 3.0
    mesh = m.mesh("quad", positions, normals, indices, m.material("quad", (0.4, 0.6, 0.8), double_sided=True),
                  targets=[up], weights=[0.5])
    m.node("Quad", mesh=mesh, translation=np.array([1.0, 0.0, 0.0]), weights=[1.0])
    m.write(path)


GENERATORS = {"interpolation.gltf": interpolation_model, "skin2.gltf": lambda path: skin_model(path, 2),
              "skin3.gltf": lambda path: skin_model(path, 3), "morph.gltf": morph_model,
              "rest_skin.gltf": rest_skin_model, "rest_morph.gltf": rest_morph_model}


def write(name, path):
    """Writes the model `name` (a key of GENERATORS) to `path`."""
    GENERATORS[name](path)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out", help="the folder the models are written to")
    out = parser.parse_args().out
    os.makedirs(out, exist_ok=True)
    for name in GENERATORS:
        write(name, os.path.join(out, name))


if __name__ == "__main__":
    main()
