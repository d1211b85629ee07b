"""The scene outline's test model (tests/outline): a known tree with nested nodes, a mesh shared by two
nodes, a camera, a light, a skinned mesh, an instanced node, an animated node and materials shared
between meshes. `degenerate` lists nodes whose primitives are written with every index 0 (zero-area
triangles over the same vertices): the same framing, nothing drawn, the reference for --hide.

    python3 outline_model.py OUT.gltf [--degenerate N,N,...] [--removed N,N,...]

The tree (index name: what it carries):
    0 body: mesh 0 "hull" (material 0 paint)
      1 wheels
        3 wheel_l: mesh 1 "wheel" (material 1 rubber)
        4 wheel_r: mesh 1 "wheel", animated (turns about x)
      2 rig: camera 0 "chase"
      5 lamp: light 0 "headlight", mesh 2 "bulb" (materials 0 paint and 2 glass: two primitives)
    6 arm_root (a joint of skin 0)
      7 arm_joint (a joint of skin 0)
    8 arm: mesh 3 "arm" skinned by skin 0 "rig" (material 2 glass)
    9 crowd: mesh 4 "peg", EXT_mesh_gpu_instancing, 3 instances (material 1 rubber)
    10 spare: in no scene
`removed` lists nodes written without their mesh (the reference for --frame-node with --isolate: what
is left is framed alone).
"""
import argparse
import base64
import json
import math
import os
import struct


NAMES = ["body", "wheels", "rig", "wheel_l", "wheel_r", "lamp", "arm_root", "arm_joint", "arm", "crowd", "spare"]
PARENTS = [-1, 0, 0, 1, 1, 0, -1, 6, -1, -1, -1]
MATERIALS = ["paint", "rubber", "glass"]


def box(size, centre=(0, 0, 0)):
    """A box of `size` about `centre`: 24 vertices with flat normals, 36 indices."""
    positions, normals, indices = [], [], []
    faces = [((1, 0, 0), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1)), ((0, 1, 0), (0, 0, 1)),
             ((0, -1, 0), (1, 0, 0)), ((0, 0, 1), (1, 0, 0)), ((0, 0, -1), (0, 1, 0))]
    for n, u in faces:
        v = (n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0])
        base = len(positions)
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            positions.append(tuple((n[k] + a * u[k] + b * v[k]) * size[k] / 2 + centre[k] for k in range(3)))
            normals.append(tuple(float(c) for c in n))
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, normals, indices


class Writer:
    """The buffer and its views and accessors; rows are tuples of numbers (or numbers, for SCALAR)."""
    TYPES = {"f": 5126, "H": 5123, "B": 5121}

    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, rows, kind, fmt="f", target=None, minmax=False):
        while len(self.data) % 4:
            self.data.append(0)
        rows = [r if isinstance(r, tuple) else (r,) for r in rows]
        raw = b"".join(struct.pack("<" + fmt * len(r), *r) for r in rows)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw)}
        if target:
            view["target"] = target
        self.views.append(view)
        self.data += raw
        accessor = {"bufferView": len(self.views) - 1, "componentType": self.TYPES[fmt], "count": len(rows),
                    "type": kind}
        if minmax:  # the float32 values, as the file holds them
            as32 = [struct.unpack("<" + "f" * len(r), struct.pack("<" + "f" * len(r), *r)) for r in rows]
            accessor["min"] = [min(r[k] for r in as32) for k in range(len(rows[0]))]
            accessor["max"] = [max(r[k] for r in as32) for k in range(len(rows[0]))]
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def model(degenerate=(), removed=()):
    w = Writer()
    meshes = []
    mesh_of = {}

    def primitive(geometry, material, skin=None):
        positions, normals, indices = geometry
        attributes = {"POSITION": w.add(positions, "VEC3", target=34962, minmax=True),
                      "NORMAL": w.add(normals, "VEC3", target=34962)}
        if skin is not None:
            joints, weights = skin
            attributes["JOINTS_0"] = w.add(joints, "VEC4", "B", target=34962)
            attributes["WEIGHTS_0"] = w.add(weights, "VEC4", target=34962)
        return {"attributes": attributes, "indices": w.add(indices, "SCALAR", "H", target=34963),
                "material": material}

    def arm_skin(positions):
        """Vertices above y = 0.5 follow arm_joint, the rest arm_root."""
        joints = [(1 if p[1] > 0.5 else 0, 0, 0, 0) for p in positions]
        weights = [(1.0, 0.0, 0.0, 0.0)] * len(positions)
        return joints, weights

    shapes = {
        "hull": [(box((2.0, 0.6, 1.0)), 0)],
        "wheel": [(box((0.5, 0.5, 0.2)), 1)],
        "bulb": [(box((0.2, 0.2, 0.2)), 0), (box((0.12, 0.12, 0.3), (0, 0, 0.1)), 2)],
        "arm": [(box((0.3, 1.2, 0.3), (0, 0.6, 0)), 2)],
        "peg": [(box((0.15, 0.4, 0.15)), 1)],
    }

    def mesh(name, node):
        """The mesh `name` for `node`: shared unless the node is degenerate (then its own zero-area copy)."""
        key = (name, node in degenerate)
        if key in mesh_of:
            return mesh_of[key]
        prims = []
        for (positions, normals, indices), material in shapes[name]:
            if node in degenerate:
                indices = [0] * len(indices)
            skin = arm_skin(positions) if name == "arm" else None
            prims.append(primitive((positions, normals, indices), material, skin))
        meshes.append({"name": name, "primitives": prims})
        mesh_of[key] = len(meshes) - 1
        return mesh_of[key]

    nodes = [{"name": n} for n in NAMES]
    for i, p in enumerate(PARENTS):
        if p >= 0:
            nodes[p].setdefault("children", []).append(i)
    nodes[0]["mesh"] = mesh("hull", 0)
    nodes[0]["translation"] = [0.0, 0.4, 0.0]
    nodes[1]["translation"] = [0.0, -0.3, 0.0]
    nodes[3]["mesh"] = mesh("wheel", 3)
    nodes[3]["translation"] = [-0.6, 0.0, 0.55]
    nodes[4]["mesh"] = mesh("wheel", 4)
    nodes[4]["translation"] = [0.6, 0.0, 0.55]
    nodes[2]["camera"] = 0
    nodes[2]["translation"] = [0.0, 1.0, 5.0]
    nodes[5]["mesh"] = mesh("bulb", 5)
    nodes[5]["translation"] = [1.05, 0.1, 0.0]
    nodes[5]["extensions"] = {"KHR_lights_punctual": {"light": 0}}
    nodes[6]["translation"] = [-1.5, 0.0, -0.5]
    nodes[7]["translation"] = [0.0, 0.6, 0.0]
    nodes[7]["rotation"] = [0.0, 0.0, math.sin(0.3), math.cos(0.3)]
    nodes[8]["mesh"] = mesh("arm", 8)
    nodes[8]["skin"] = 0
    nodes[9]["mesh"] = mesh("peg", 9)
    nodes[9]["translation"] = [0.0, -0.2, -1.2]
    t = [(-0.8, 0.0, 0.0), (0.0, 0.0, 0.0), (0.8, 0.0, 0.0)]
    s = [(1.0, 1.0, 1.0), (1.0, 1.5, 1.0), (1.0, 2.0, 1.0)]
    nodes[9]["extensions"] = {"EXT_mesh_gpu_instancing": {"attributes": {
        "TRANSLATION": w.add(t, "VEC3"), "SCALE": w.add(s, "VEC3")}}}
    for n in removed:
        nodes[n].pop("mesh", None)
        nodes[n].pop("skin", None)
        if n == 9:
            nodes[n].pop("extensions")
    # Skin 0: arm_root and arm_joint, their inverse binds the inverse of their rest world matrices.
    ibm = [(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -x, -y, -z, 1.0)  # column-major
           for x, y, z in ((-1.5, 0.0, -0.5), (-1.5, 0.6, -0.5))]
    skins = [{"name": "rig", "joints": [6, 7], "inverseBindMatrices": w.add(ibm, "MAT4"), "skeleton": 6}]
    # Animation 0: wheel_r turns a quarter about x over 1 s.
    times = [0.0, 1.0]
    rotations = [(0.0, 0.0, 0.0, 1.0), (math.sin(math.pi / 4), 0.0, 0.0, math.cos(math.pi / 4))]
    animation = {"name": "spin", "samplers": [{"input": w.add(times, "SCALAR", minmax=True),
                                               "output": w.add(rotations, "VEC4")}],
                 "channels": [{"sampler": 0, "target": {"node": 4, "path": "rotation"}}]}
    colours = [[0.8, 0.2, 0.1, 1], [0.1, 0.1, 0.1, 1], [0.3, 0.6, 0.9, 1]]
    gltf = {
        "asset": {"version": "2.0", "generator": "quatview tests/outline/outline_model.py"},
        "extensionsUsed": ["KHR_lights_punctual", "EXT_mesh_gpu_instancing"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "headlight", "type": "point", "color": [1, 0.9, 0.7], "intensity": 2}]}},
        "scene": 0,
        "scenes": [{"name": "garage", "nodes": [0, 6, 8, 9]}],
        "nodes": nodes,
        "meshes": meshes,
        "skins": skins,
        "cameras": [{"name": "chase", "type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
        "materials": [{"name": n, "pbrMetallicRoughness": {"baseColorFactor": c, "metallicFactor": 0.1,
                                                          "roughnessFactor": 0.6}}
                      for n, c in zip(MATERIALS, colours)],
        "animations": [animation],
        "accessors": w.accessors,
        "bufferViews": w.views,
        "buffers": [{"byteLength": len(w.data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(w.data)).decode()}],
    }
    return json.dumps(gltf, indent=1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--degenerate", default="")
    parser.add_argument("--removed", default="")
    args = parser.parse_args()
    nodes = lambda text: tuple(int(n) for n in text.split(",") if n)  # noqa: E731
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        f.write(model(nodes(args.degenerate), nodes(args.removed)))


if __name__ == "__main__":
    main()
