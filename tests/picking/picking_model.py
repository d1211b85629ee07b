"""The picking tests' model (tests/picking, tests/window/cases_picking.py), with known geometry: boxes
with flat normals (24 vertices, 12 triangles each) on five nodes:

  0 "red"        one box, material 0 "red", at x -2
  1 "pair"       one mesh of two primitives: a box (material 1 "green") and a box above it (material 2
                 "blue", its vertices 1.1 higher), at x 0, scaled 0.8 about z
  2 "morphed"    a box with one morph target that pushes its +Y face up by 0.8, weight 1 on the node,
                 material 3 "yellow", at x 2
  3 "instanced"  EXT_mesh_gpu_instancing: three boxes of half size (material 4 "cyan"), at z -1.6 and
                 x -1.5, 0, 1.5, the middle one turned 30 degrees about Y
  4 "skinned"    a box skinned to two joints (nodes 5 and 6), the upper half weighted to the second,
                 whose rest pose is turned 20 degrees about Z: material 5 "magenta", at z 1.6

`scene()` returns the glTF text; `triangles()` every drawn triangle in scene space with its node, mesh,
primitive, material, instance and triangle index, computed here in numpy from the same numbers (the
morph applied, the instances' and the joints' matrices), for the tests' ray casts.
"""
import base64
import json
import math

import numpy as np

FACES = [  # normal axis, sign
    (0, 1), (0, -1), (1, 1), (1, -1), (2, 1), (2, -1)]


def box(half=(0.5, 0.5, 0.5), offset=(0, 0, 0)):
    """24 positions, 24 normals, 36 indices (counter-clockwise seen from outside)."""
    positions, normals, indices = [], [], []
    for axis, sign in FACES:
        u, v = (axis + 1) % 3, (axis + 2) % 3  # u x v is the axis: counter-clockwise from outside
        if sign < 0:
            u, v = v, u
        base = len(positions)
        for cu, cv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [0.0, 0.0, 0.0]
            p[axis] = sign * half[axis]
            p[u] = cu * half[u]
            p[v] = cv * half[v]
            positions.append([p[i] + offset[i] for i in range(3)])
            n = [0.0, 0.0, 0.0]
            n[axis] = float(sign)
            normals.append(n)
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return np.array(positions, np.float32), np.array(normals, np.float32), np.array(indices, np.uint16)


def quat_matrix(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def trs(t=(0, 0, 0), r=(0, 0, 0, 1), s=(1, 1, 1)):
    m = np.eye(4)
    m[:3, :3] = quat_matrix(r) @ np.diag(s)
    m[:3, 3] = t
    return m


def about(axis, degrees):
    h = math.radians(degrees) / 2
    a = np.array(axis, float) / np.linalg.norm(axis)
    return tuple(list(a * math.sin(h)) + [math.cos(h)])


MATERIALS = [("red", [0.9, 0.1, 0.1]), ("green", [0.1, 0.8, 0.1]), ("blue", [0.1, 0.2, 0.9]),
             ("yellow", [0.9, 0.8, 0.1]), ("cyan", [0.1, 0.8, 0.8]), ("magenta", [0.8, 0.1, 0.8])]
NODE_TRS = {0: dict(t=(-2, 0, 0)), 1: dict(t=(0, 0, 0), s=(1, 1, 0.8)), 2: dict(t=(2, 0, 0))}
INSTANCES = [dict(t=(-1.5, 0, -1.6)), dict(t=(0, 0, -1.6), r=about((0, 1, 0), 30)), dict(t=(1.5, 0, -1.6))]
SKIN_ROOT = dict(t=(0, 0, 1.6))       # node 5: the first joint, at the skinned box's place
SKIN_TIP = dict(t=(0, 0, 0), r=about((0, 0, 1), 20))  # node 6: the second joint, child of node 5
MORPH_LIFT = 0.8


def morph_delta(positions):
    d = np.zeros_like(positions)
    d[positions[:, 1] > 0, 1] = MORPH_LIFT
    return d


def skin_weights(positions):
    """Vertices above y 0 follow joint 1 (the tip), the others joint 0."""
    joints = np.zeros((len(positions), 4), np.uint8)
    weights = np.zeros((len(positions), 4), np.float32)
    upper = positions[:, 1] > 0
    joints[upper, 0] = 1
    weights[:, 0] = 1
    return joints, weights


def scene():
    buffer = bytearray()
    gltf = {"asset": {"version": "2.0"}, "scene": 0, "extensionsUsed": ["EXT_mesh_gpu_instancing"],
            "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "materials": [], "nodes": []}

    def add(array, gltf_type, component, minmax=False, target=None):
        while len(buffer) % 4:
            buffer.append(0)
        view = {"buffer": 0, "byteOffset": len(buffer), "byteLength": array.nbytes}
        if target:
            view["target"] = target
        gltf["bufferViews"].append(view)
        buffer.extend(array.tobytes())
        accessor = {"bufferView": len(gltf["bufferViews"]) - 1, "componentType": component,
                    "count": int(array.shape[0]), "type": gltf_type}
        if minmax:
            accessor["min"] = [float(v) for v in array.min(axis=0)]
            accessor["max"] = [float(v) for v in array.max(axis=0)]
        gltf["accessors"].append(accessor)
        return len(gltf["accessors"]) - 1

    def primitive(positions, normals, indices, material, extra=None):
        p = {"attributes": {"POSITION": add(positions, "VEC3", 5126, True, 34962),
                            "NORMAL": add(normals, "VEC3", 5126, target=34962)},
             "indices": add(indices, "SCALAR", 5123, target=34963), "material": material}
        p.update(extra or {})
        return p

    for name, color in MATERIALS:
        gltf["materials"].append({"name": name, "pbrMetallicRoughness": {
            "baseColorFactor": color + [1.0], "metallicFactor": 0.0, "roughnessFactor": 0.6}})
    p, n, i = box()
    gltf["meshes"].append({"name": "red_box", "primitives": [primitive(p, n, i, 0)]})
    p2, n2, i2 = box(offset=(0, 1.1, 0))
    gltf["meshes"].append({"name": "pair", "primitives": [primitive(p, n, i, 1), primitive(p2, n2, i2, 2)]})
    morphed = primitive(p, n, i, 3)
    morphed["targets"] = [{"POSITION": add(morph_delta(p).astype(np.float32), "VEC3", 5126, True)}]
    gltf["meshes"].append({"name": "morphed_box", "primitives": [morphed], "weights": [0.0]})
    ph, nh, ih = box(half=(0.25, 0.25, 0.25))
    gltf["meshes"].append({"name": "small_box", "primitives": [primitive(ph, nh, ih, 4)]})
    joints, weights = skin_weights(p)
    skinned = primitive(p, n, i, 5)
    skinned["attributes"]["JOINTS_0"] = add(joints, "VEC4", 5121, target=34962)
    skinned["attributes"]["WEIGHTS_0"] = add(weights, "VEC4", 5126, target=34962)
    gltf["meshes"].append({"name": "skinned_box", "primitives": [skinned]})

    def node(name, spec, **more):
        entry = {"name": name}
        t = spec.get("t", (0, 0, 0))
        if any(t):
            entry["translation"] = [float(v) for v in t]
        if "r" in spec:
            entry["rotation"] = [float(v) for v in spec["r"]]
        if "s" in spec:
            entry["scale"] = [float(v) for v in spec["s"]]
        entry.update(more)
        gltf["nodes"].append(entry)

    node("red", NODE_TRS[0], mesh=0)
    node("pair", NODE_TRS[1], mesh=1)
    node("morphed", NODE_TRS[2], mesh=2, weights=[1.0])
    translations = np.array([d.get("t", (0, 0, 0)) for d in INSTANCES], np.float32)
    rotations = np.array([d.get("r", (0, 0, 0, 1)) for d in INSTANCES], np.float32)
    node("instanced", {}, mesh=3, extensions={"EXT_mesh_gpu_instancing": {"attributes": {
        "TRANSLATION": add(translations, "VEC3", 5126), "ROTATION": add(rotations, "VEC4", 5126)}}})
    node("skinned", {}, mesh=4, skin=0)
    node("joint_root", SKIN_ROOT, children=[6])
    node("joint_tip", SKIN_TIP)
    inverse_bind = np.stack([np.linalg.inv(trs(**SKIN_ROOT)).T, np.linalg.inv(trs(**SKIN_ROOT)).T])
    gltf["skins"] = [{"joints": [5, 6], "inverseBindMatrices": add(inverse_bind.astype(np.float32).reshape(2, 16),
                                                                  "MAT4", 5126)}]
    # MAT4 accessors read 16 floats per element: column-major, as the transposes above are laid out.
    gltf["scenes"] = [{"nodes": [0, 1, 2, 3, 4, 5]}]
    gltf["buffers"] = [{"byteLength": len(buffer),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(buffer)).decode()}]
    return json.dumps(gltf, indent=1)


def triangles():
    """Every drawn triangle in scene space: (vertices (N, 3, 3), normals (N, 3) unit, and per triangle
    node, mesh, primitive, material, instance (-1 none), triangle index, and the model-space vertices)."""
    p, n, i = box()
    out = []

    def emit(node, mesh, primitive, material, positions, indices, world, instance=-1):
        model = positions[indices.reshape(-1, 3)].astype(np.float64)
        homogeneous = np.concatenate([model, np.ones(model.shape[:2] + (1,))], axis=2)
        placed = homogeneous @ world.T
        for k in range(len(model)):
            out.append((placed[k, :, :3], node, mesh, primitive, material, instance, k, model[k]))

    emit(0, 0, 0, 0, p, i, trs(**NODE_TRS[0]))
    emit(1, 1, 0, 1, p, i, trs(**NODE_TRS[1]))
    emit(1, 1, 1, 2, box(offset=(0, 1.1, 0))[0], i, trs(**NODE_TRS[1]))
    emit(2, 2, 0, 3, p + morph_delta(p), i, trs(**NODE_TRS[2]))
    ph, _, ih = box(half=(0.25, 0.25, 0.25))
    for k, spec in enumerate(INSTANCES):
        emit(3, 3, 0, 4, ph, ih, trs(**spec), instance=k)
    # Skinned: each vertex by its joint's world matrix times the inverse bind matrix (the node's own
    # transform ignored).
    root = trs(**SKIN_ROOT)
    tip = root @ trs(**SKIN_TIP)
    joints, _ = skin_weights(p)
    inverse_bind = np.linalg.inv(root)
    skinned = np.array([(tip if j == 1 else root) @ inverse_bind @ np.append(v, 1.0) for v, j in zip(p, joints[:, 0])])
    model = p[i.reshape(-1, 3)].astype(np.float64)
    placed = skinned[i.reshape(-1, 3)][:, :, :3]
    for k in range(len(model)):
        out.append((placed[k], 4, 4, 0, 5, -1, k, model[k]))
    return out


if __name__ == "__main__":
    print(scene())
