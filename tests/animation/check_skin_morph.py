#!/usr/bin/env python3
"""Proof 2: skinning and morph targets drawn by quatview equal the same pose baked on the CPU.

  check_skin_morph.py QUATVIEW OUTDIR

For each case (a model, an animation, a time) the test poses the model with appendix_c.py (its own
implementation of glTF animation, skinning and morphing), writes a static copy whose skinned or morphed
mesh holds the baked positions and normals as plain vertices (no skin, targets or animations), renders
`quatview render MODEL --animation A --time T` and the static copy, and requires `quatview compare` to
call them a match (its default tolerance: edges may differ by rasterisation). Each model has static
marker cubes at the corners of a box holding all its motion, so both renders have the same framing.

And the proof that this can fail: for each model one deliberately wrong bake (the pose 0.2 s later; the
inverse bind matrices left out; the morph weights of the node instead of the animation's) must be
reported as different. Images go to OUTDIR (NAME.png, NAME.baked.png, NAME.diff.png).
"""
import argparse
import base64
import copy
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import appendix_c  # noqa: E402
import make_models  # noqa: E402
from gltf_file import DATA_URI, Gltf  # noqa: E402

SIZE = "160x160"
# (model, animation name, time): times between keys, and one after skin3's STEP key.
CASES = [("skin2.gltf", "Bend", 0.55), ("skin2.gltf", "Bend", 1.4), ("skin3.gltf", "Bend", 0.55),
         ("skin3.gltf", "Bend", 1.4), ("morph.gltf", "Morph", 0.4), ("morph.gltf", "Morph", 1.7),
         ("morph.gltf", "MorphLinear", 0.9)]
# One deliberately wrong bake per model: (case index, what is wrong).
WRONG = [(1, "later"), (3, "no-inverse-bind"), (4, "node-weights")]


def bake(gltf, animation, time, wrong=None):
    """A static copy of the document with every skinned or morphed mesh baked at the pose."""
    doc = copy.deepcopy(gltf.doc)
    pose = appendix_c.Pose(gltf, animation, time + (0.2 if wrong == "later" else 0.0))
    if wrong == "node-weights":
        pose.weights = appendix_c.Pose(gltf).weights
    blob = bytearray()

    def accessor(values):
        data = np.asarray(values, dtype="<f4")
        view = len(doc["bufferViews"])
        doc["bufferViews"].append({"buffer": len(doc["buffers"]), "byteOffset": len(blob), "byteLength": data.nbytes})
        blob.extend(data.tobytes())
        a = {"bufferView": view, "componentType": 5126, "count": len(data), "type": "VEC3"}
        a["min"], a["max"] = [float(x) for x in data.min(axis=0)], [float(x) for x in data.max(axis=0)]
        doc["accessors"].append(a)
        return len(doc["accessors"]) - 1

    for n, node in enumerate(gltf.doc["nodes"]):
        mesh = gltf.doc["meshes"][node["mesh"]] if "mesh" in node else None
        if mesh is None or not ("skin" in node or any("targets" in p for p in mesh["primitives"])):
            continue
        skinned = "skin" in node
        baked = {"name": mesh.get("name", "") + " baked", "primitives": []}
        for p_index, primitive in enumerate(mesh["primitives"]):
            positions, normals = appendix_c.vertices_at(gltf, pose, n, p_index, ignore_inverse_bind=wrong == "no-inverse-bind",
                                                        local=not skinned)
            p = {key: value for key, value in primitive.items() if key != "targets"}
            p["attributes"] = {"POSITION": accessor(positions), "NORMAL": accessor(normals)}
            baked["primitives"].append(p)
        doc["meshes"].append(baked)
        target = doc["nodes"][n]
        target["mesh"] = len(doc["meshes"]) - 1
        for key in ("skin", "weights"):
            target.pop(key, None)
        if skinned:  # skinned positions are already in world space (a root node here)
            for key in ("translation", "rotation", "scale", "matrix"):
                target.pop(key, None)
    doc.pop("animations", None)
    doc.pop("skins", None)
    doc["buffers"].append({"byteLength": len(blob), "uri": DATA_URI + base64.b64encode(bytes(blob)).decode("ascii")})
    return doc


def run(command):
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    return result.returncode, result.stdout + result.stderr


def render(quatview, model, output, *args):
    code, text = run([quatview, "render", model, "--size", SIZE, "-o", output, *args])
    if code != 0:
        sys.exit("render %s failed (exit %d): %s" % (model, code, text.strip()))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("out", help="the folder to write into")
    args = parser.parse_args()
    quatview, out = args.quatview, args.out
    os.makedirs(out, exist_ok=True)
    failures = 0
    for name in sorted({case[0] for case in CASES}):
        make_models.write(name, os.path.join(out, name))
    checks = [(i, None) for i in range(len(CASES))] + WRONG
    for index, wrong in checks:
        model, animation_name, time = CASES[index]
        path = os.path.join(out, model)
        gltf = Gltf(path)
        animation = [a.get("name") for a in gltf.doc["animations"]].index(animation_name)
        label = "%s.%s.%g%s" % (model.split(".")[0], animation_name, time, "." + wrong if wrong else "")
        animated_png = os.path.join(out, "%s.%s.%g.png" % (model.split(".")[0], animation_name, time))
        if wrong is None:
            render(quatview, path, animated_png, "--animation", animation_name, "--time", repr(time))
        baked_path = os.path.join(out, label + ".baked.gltf")
        with open(baked_path, "w") as f:
            json.dump(bake(gltf, animation, time, wrong), f)
        baked_png = os.path.join(out, label + ".baked.png")
        render(quatview, baked_path, baked_png)
        code, text = run([quatview, "compare", animated_png, baked_png, "--diff", os.path.join(out, label + ".diff.png")])
        summary = " ".join(line for line in text.splitlines() if "pixels" in line or "result" in line)
        expected = 1 if wrong else 0
        verdict = "ok" if code == expected else "FAILED"
        failures += code != expected
        print("%s %s: expected %s, compare: %s" % (verdict, label, "differ" if wrong else "match", summary))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
