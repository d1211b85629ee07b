#!/usr/bin/env python3
"""Benchmark: what skinning and the file's animation cost a frame, in one run.

  bench/animation_cost.py --quatview build/quatview [--frames 120] [--runs 5]

From the generated ~100k-triangle benchmark model (assets/generate_models.py bench) the script makes
a skinned twin: two joints along the knot's x extent, every vertex weighted between them by its x, and
an animation turning the second joint 90 degrees about +Y and back over 4 s (LINEAR). Then, alternating:
  - `render static.glb --turntable N`              N frames of the static model, the turntable's rate;
  - `render skinned.glb --animation 0 --frames N`  N frames of the file's animation, skinned on the GPU;
  - `render skinned.glb --turntable N`             the skinned mesh at rest (skinning without animation);
and reports median wall time per run and per frame, and the ratios skinned/static (goal: a skinned
100k-triangle model within 20% of the static frame time; the animation at the turntable's rate).
Standard library only.
"""
import argparse
import json
import os
import statistics
import struct
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_vs_f3d import MIB, machine_lines, measure, prepare_model, run_main  # noqa: E402


def read_glb(path):
    with open(path, "rb") as f:
        data = f.read()
    json_length = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_length])
    bin_at = 20 + json_length
    bin_length = struct.unpack_from("<I", data, bin_at)[0]
    return doc, bytearray(data[bin_at + 8:bin_at + 8 + bin_length])


def write_glb(path, doc, blob):
    doc["buffers"] = [{"byteLength": len(blob)}]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob = bytes(blob) + b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(text) + 8 + len(blob)
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text
                + struct.pack("<II", len(blob), 0x004E4942) + blob)


def append(doc, blob, data, count, type_, component=5126, extra=None):
    while len(blob) % 4:
        blob.append(0)
    view = len(doc["bufferViews"])
    doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
    blob.extend(data)
    accessor = dict({"bufferView": view, "componentType": component, "count": count, "type": type_}, **(extra or {}))
    doc["accessors"].append(accessor)
    return len(doc["accessors"]) - 1


def make_skinned(static_path, path):
    doc, blob = read_glb(static_path)
    primitive = doc["meshes"][0]["primitives"][0]
    positions = doc["accessors"][primitive["attributes"]["POSITION"]]
    view = doc["bufferViews"][positions["bufferView"]]
    start = view.get("byteOffset", 0) + positions.get("byteOffset", 0)
    count = positions["count"]
    xs = [struct.unpack_from("<f", blob, start + 12 * i)[0] for i in range(count)]
    low, high = min(xs), max(xs)
    joints = bytearray()
    weights = bytearray()
    for x in xs:
        w = (x - low) / (high - low)
        joints += struct.pack("<4B", 0, 1, 0, 0)
        weights += struct.pack("<4f", 1 - w, w, 0, 0)
    primitive["attributes"]["JOINTS_0"] = append(doc, blob, joints, count, "VEC4", 5121)
    primitive["attributes"]["WEIGHTS_0"] = append(doc, blob, weights, count, "VEC4")
    # Joint 0 at the origin, joint 1 at the knot's right end; inverse bind matrices undo their rest places.
    ibm = struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
    ibm += struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -high, 0, 0, 1)
    inverse = append(doc, blob, ibm, 2, "MAT4")
    mesh_node = 0
    root = len(doc["nodes"])
    doc["nodes"] += [{"name": "root_joint", "children": [root + 1]},
                     {"name": "end_joint", "translation": [high, 0, 0]}]
    doc["nodes"][mesh_node]["skin"] = 0
    doc["skins"] = [{"joints": [root, root + 1], "inverseBindMatrices": inverse}]
    doc["scenes"][0]["nodes"] = [mesh_node, root]
    times = struct.pack("<3f", 0, 2, 4)
    h = 0.70710678
    turns = struct.pack("<12f", 0, 0, 0, 1, 0, h, 0, h, 0, 0, 0, 1)
    t_in = append(doc, blob, times, 3, "SCALAR", extra={"min": [0], "max": [4]})
    t_out = append(doc, blob, turns, 3, "VEC4")
    doc["animations"] = [{"name": "bend", "samplers": [{"input": t_in, "output": t_out}],
                          "channels": [{"sampler": 0, "target": {"node": root + 1, "path": "rotation"}}]}]
    write_glb(path, doc, blob)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quatview", required=True)
    parser.add_argument("--frames", type=int, default=120)
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args(argv)
    work = tempfile.mkdtemp(prefix="quatview-animation-")
    log = os.path.join(work, "log.txt")
    static = prepare_model(None, work)
    skinned = os.path.join(work, "skinned.glb")
    make_skinned(static, skinned)
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    n = str(args.frames)
    out = os.path.join(work, "frame_%04d.png")
    base = ["--size", "512x512", "-o", out]
    tools = [("static, --turntable %s" % n, [args.quatview, "render", static, "--turntable", n] + base),
             ("skinned, --animation 0 --frames %s" % n,
              [args.quatview, "render", skinned, "--animation", "0", "--frames", n] + base),
             ("skinned at rest, --turntable %s" % n, [args.quatview, "render", skinned, "--turntable", n] + base)]
    samples = {name: [] for name, _ in tools}
    for _, argv in tools:
        measure(argv, env, log)
    for _ in range(args.runs):
        for name, argv in tools:
            wall, rss, code = measure(argv, env, log)
            if code != 0:
                raise SystemExit("%s failed (exit %d); see %s" % (name, code, log))
            samples[name].append((wall, rss))
    print("\n".join(machine_lines()))
    print("\n| run | median wall s | per frame ms | median peak RSS MiB |\n|---|---:|---:|---:|")
    medians = {}
    for name, _ in tools:
        wall = statistics.median(s[0] for s in samples[name])
        medians[name] = wall
        print("| %s | %.3f | %.2f | %.1f |" % (name, wall, 1000 * wall / args.frames,
                                               statistics.median(s[1] for s in samples[name]) / MIB))
    names = [name for name, _ in tools]
    print("\nskinned animation / static turntable: %.2f" % (medians[names[1]] / medians[names[0]]))
    print("skinned at rest / static turntable: %.2f" % (medians[names[2]] / medians[names[0]]))
    return 0


if __name__ == "__main__":
    run_main("animation_cost", main)
