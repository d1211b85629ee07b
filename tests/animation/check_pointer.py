#!/usr/bin/env python3
"""KHR_animation_pointer: an animated property at time t draws as a static file holding the value Appendix C
gives at t, `animate --json`'s pointer values agree with appendix_c.py, and bad pointers are refused at
their channel.

  check_pointer.py QUATVIEW OUTDIR [--reference-error nlerp|unscaled-tangents]

The model (written here) has a textured quad, a small red quad, a point light and a camera; its one
animation moves, through pointers, the red quad's base colour (LINEAR) and roughness (STEP), the
texture's KHR_texture_transform offset (LINEAR), the light's intensity (CUBICSPLINE), the camera's yfov
(CUBICSPLINE), the textured quad's node rotation (LINEAR: slerp, as a rotation channel) and the red
quad's node translation (CUBICSPLINE). At each time:
  1. every pointer value of `animate --json` is appendix_c.sample's within 1e-6;
  2. `render --animation 0 --time t --camera 0` has the same bytes as the static file that holds those
     values (the floats quatview printed, read back exactly).
It can fail: for each property alone, the static file with that property's value 0.1 s later differs; a
reference with nlerp rotations or unscaled spline tangents disagrees with animate (--reference-error
makes the check use it, and then the check must fail). The hostile files give their issue code at
/animations/0/channels/0 (render exit 2 naming animations[0].channels[0]); a pointer to a property
quatview does not draw is a warning and the file renders. The interpolation model of make_models.py with
every node channel (T, R, S, weights; STEP, LINEAR, CUBICSPLINE) written as a pointer samples and draws
as the original; translations one node further on draw differently.
"""
import argparse
import base64
import copy
import filecmp
import json
import os
import struct
import subprocess
import sys
import zlib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import appendix_c  # noqa: E402
import make_models  # noqa: E402
from gltf_file import FLOAT, UNSIGNED_SHORT, Builder, Gltf  # noqa: E402

SIZE = "96x96"
TIMES = [0.0, 0.37, 1.0, 1.61, 2.0, 2.5]
TWIN_TIME = 0.95  # every property changes between it and 0.1 s later (the STEP key is at 1)
TOLERANCE = 1e-6


def png_data_uri(rgb_rows):
    """An 8-bit RGB PNG of `rgb_rows` (lists of (r, g, b)) as a data URI."""
    height, width = len(rgb_rows), len(rgb_rows[0])
    raw = b"".join(b"\0" + bytes(c for pixel in row for c in pixel) for row in rgb_rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def pointer_channel(b, pointer, times, values, type_, interpolation):
    sampler = {"input": b.accessor(np.array(times, dtype=np.float32), "SCALAR", minmax=True),
               "output": b.accessor(np.array(values, dtype=np.float32), type_), "interpolation": interpolation}
    return sampler, {"target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": pointer}}}}


# Pointer, key times, values (CUBICSPLINE: in-tangent, value, out-tangent per key), type, interpolation.
CHANNELS = [
    ("/materials/1/pbrMetallicRoughness/baseColorFactor", [0, 1, 2],
     [[1, 0.2, 0.2, 1], [0.2, 0.9, 0.3, 1], [0.3, 0.3, 1, 1]], "VEC4", "LINEAR"),
    ("/materials/1/pbrMetallicRoughness/roughnessFactor", [0, 1, 2], [[0.9], [0.2], [0.6]], "SCALAR", "STEP"),
    ("/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/offset", [0, 2],
     [[0, 0], [0.5, 0.25]], "VEC2", "LINEAR"),
    ("/extensions/KHR_lights_punctual/lights/0/intensity", [0, 1, 2],
     [[0], [2], [3], [-4], [8], [2], [1], [3], [0]], "SCALAR", "CUBICSPLINE"),
    ("/cameras/0/perspective/yfov", [0, 2], [[0], [0.6], [0.5], [-0.2], [0.9], [0]], "SCALAR", "CUBICSPLINE"),
    ("/nodes/1/rotation", [0, 2], [[0, 0, 0, 1], [0, 0, 0.34202014, 0.93969262]], "VEC4", "LINEAR"),
    ("/nodes/2/translation", [0, 1, 2],
     [[0, 0, 0], [0.3, 0.3, 0.1], [1, 0, 0], [0.5, -1, 0], [-0.2, 0.4, 0.1], [0.5, 0.5, 0], [0, 0, 0],
      [0.3, -0.3, 0.1], [0, 0, 0]], "VEC3", "CUBICSPLINE"),
]


def model(animated=True):
    """The document: a camera at z 3, a textured quad, a small quad, a point light at z 1."""
    b = Builder("quatview tests/animation/check_pointer.py")
    quad = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32)
    attributes = {"POSITION": b.accessor(quad, "VEC3", minmax=True),
                  "NORMAL": b.accessor(np.tile([0, 0, 1], (4, 1)).astype(np.float32), "VEC3"),
                  "TEXCOORD_0": b.accessor(np.array([[0, 1], [1, 1], [1, 0], [0, 0]], dtype=np.float32), "VEC2")}
    indices = b.accessor(np.array([0, 1, 2, 0, 2, 3], dtype=np.uint16), "SCALAR", UNSIGNED_SHORT)
    for material in (0, 1):
        b.add("meshes", {"primitives": [{"attributes": attributes, "indices": indices, "material": material}]})
    checker = [[(230, 200, 40) if (x + y) % 2 else (30, 60, 160) for x in range(4)] for y in range(4)]
    b.add("images", {"uri": png_data_uri(checker)})
    b.add("samplers", {"magFilter": 9728, "minFilter": 9728})
    b.add("textures", {"source": 0, "sampler": 0})
    b.add("materials", {"pbrMetallicRoughness": {
        "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"offset": [0, 0]}}},
        "metallicFactor": 0, "roughnessFactor": 0.7}})
    b.add("materials", {"pbrMetallicRoughness": {"baseColorFactor": [1, 0.2, 0.2, 1], "metallicFactor": 0,
                                                 "roughnessFactor": 0.9}})
    b.add("cameras", {"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.1, "zfar": 100}})
    b.add("nodes", {"camera": 0, "translation": [0, 0, 3]})
    b.add("nodes", {"mesh": 0})
    b.add("nodes", {"mesh": 1, "translation": [0.3, 0.3, 0.1], "scale": [0.3, 0.3, 1]})
    b.add("nodes", {"translation": [0, 0, 1], "extensions": {"KHR_lights_punctual": {"light": 0}}})
    b.doc["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 2}]}}
    b.doc["scenes"] = [{"nodes": [0, 1, 2, 3]}]
    b.doc["scene"] = 0
    b.doc["extensionsUsed"] = ["KHR_lights_punctual", "KHR_texture_transform"]
    if animated:
        samplers, channels = [], []
        for k, (pointer, times, values, type_, interpolation) in enumerate(CHANNELS):
            sampler, channel = pointer_channel(b, pointer, times, values, type_, interpolation)
            channel["sampler"] = k
            samplers.append(sampler)
            channels.append(channel)
        b.doc["animations"] = [{"name": "Pointers", "channels": channels, "samplers": samplers}]
        b.doc["extensionsUsed"].append("KHR_animation_pointer")
    return b


def set_pointer(doc, pointer, value):
    """Writes `value` (a list; one float for a scalar) at the JSON pointer of `doc`."""
    tokens = [t.replace("~1", "/").replace("~0", "~") for t in pointer.split("/")[1:]]
    where = doc
    for token in tokens[:-1]:
        where = where[int(token)] if isinstance(where, list) else where[token]
    where[tokens[-1]] = value[0] if len(value) == 1 else list(value)


def run(command, expect=0):
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != expect:
        sys.exit("%s: exit %d, not %d: %s" % (" ".join(command), result.returncode, expect, result.stderr.strip()))
    return result


def pointer_values(quatview, path, t):
    out = run([quatview, "animate", path, "--times", repr(t), "--json"]).stdout
    return {p["pointer"]: p["value"] for p in json.loads(out)["samples"][0]["pointers"]}


def reference_values(gltf, t, error=None):
    """appendix_c.sample of every pointer channel at t."""
    clip = gltf.doc["animations"][0]
    values = {}
    for channel in clip["channels"]:
        sampler = clip["samplers"][channel["sampler"]]
        pointer = channel["target"]["extensions"]["KHR_animation_pointer"]["pointer"]
        # A node's rotation is slerped; every other property is linear.
        path = "rotation" if pointer.startswith("/nodes/") and pointer.endswith("/rotation") else "pointer"
        times = gltf.accessor(sampler["input"])[:, 0]
        values[pointer] = appendix_c.sample(times, gltf.accessor(sampler["output"]),
                                            sampler.get("interpolation", "LINEAR"), path, t, error)
    return values


def static_file(out, name, values):
    b = model(animated=False)
    for pointer, value in values.items():
        set_pointer(b.doc, pointer, value)
    path = os.path.join(out, name)
    b.write(path)
    return path


def render(quatview, path, png, *args, camera=True):
    run([quatview, "render", path, *(["--camera", "0"] if camera else []), "--size", SIZE, "-o", png, *args])
    return png


HOSTILE = [
    # name, pointer, output type or None, expected code, expected severity
    ("pattern", "materials/1/pbrMetallicRoughness/baseColorFactor", None, "PATTERN_MISMATCH", "error",
     "/animations/0/channels/0/target/extensions/KHR_animation_pointer/pointer"),
    ("unresolved_index", "/materials/7/pbrMetallicRoughness/baseColorFactor", None,
     "QUATVIEW_ANIMATION_POINTER_UNRESOLVED", "error", "/animations/0/channels/0"),
    ("no_default", "/cameras/0/perspective/aspectRatio", "SCALAR", "QUATVIEW_ANIMATION_POINTER_UNRESOLVED", "error",
     "/animations/0/channels/0"),
    ("type", "/materials/1/pbrMetallicRoughness/baseColorFactor", "VEC3", "QUATVIEW_ANIMATION_POINTER_TYPE", "error",
     "/animations/0/channels/0"),
    ("not_drawn", "/materials/1/doubleSided", "SCALAR", "QUATVIEW_ANIMATION_POINTER_NOT_DRAWN", "warning",
     "/animations/0/channels/0"),
]


def check_hostile(quatview, out):
    failures = 0
    for name, pointer, type_, code, severity, where in HOSTILE:
        b = model()
        clip = b.doc["animations"][0]
        clip["channels"][0]["target"]["extensions"]["KHR_animation_pointer"]["pointer"] = pointer
        if name == "not_drawn":
            b.doc["materials"][1]["doubleSided"] = False
        if type_:
            b.doc["accessors"][clip["samplers"][0]["output"]]["type"] = type_
            b.doc["accessors"][clip["samplers"][0]["output"]]["count"] = 3 * 4 // {"SCALAR": 1, "VEC3": 3}[type_]
        path = os.path.join(out, "hostile_%s.gltf" % name)
        b.write(path)
        report = json.loads(run([quatview, "validate", path, "--json"], expect=1 if severity == "error" else 0).stdout)
        found = [(i["code"], i["pointer"], i["severity"]) for i in report["issues"]]
        ok = (code, where, severity) in found
        rendered = subprocess.run([quatview, "render", path, "--size", "16x16", "-o", path + ".png"],
                                  capture_output=True, text=True, check=False)
        if severity == "error":
            lines = rendered.stderr.strip().splitlines()
            ok = ok and rendered.returncode == 2 and len(lines) == 1 and "animations[0].channels[0]" in lines[0]
        else:
            ok = ok and rendered.returncode == 0 and "animations[0].channels[0]" in rendered.stderr
        failures += not ok
        print("%s hostile %s (%s): %s" % ("ok" if ok else "FAILED", name, pointer, found))
    # The twin: the sound model has no issue at all.
    report = json.loads(run([quatview, "validate", os.path.join(out, "pointer.gltf"), "--json"]).stdout)
    clean = not report["issues"]
    failures += not clean
    print("%s the sound model has no issue: %s" % ("ok" if clean else "FAILED", report["issues"]))
    return failures


def as_pointers(doc, shift=0):
    """Every node channel of `doc` as a KHR_animation_pointer channel to the same node and property (for
    the twin, translations to the node `shift` further on)."""
    doc = copy.deepcopy(doc)
    for clip in doc["animations"]:
        for channel in clip["channels"]:
            target = channel["target"]
            node = target.pop("node") + (shift if target["path"] == "translation" else 0)
            pointer = "/nodes/%d/%s" % (node, target["path"])
            target.update({"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": pointer}}})
    doc["extensionsUsed"] = doc.get("extensionsUsed", []) + ["KHR_animation_pointer"]
    return doc


def check_node_pointers(quatview, out):
    """The interpolation model (every path, every mode) with its channels as pointers samples and draws as
    the original; the same pointers one node further on draw differently."""
    original = os.path.join(out, "interpolation.gltf")
    make_models.write("interpolation.gltf", original)
    with open(original) as f:
        doc = json.load(f)
    failures = 0
    for name, shift in (("interpolation_pointers.gltf", 0), ("interpolation_pointers_shifted.gltf", 1)):
        path = os.path.join(out, name)
        with open(path, "w") as f:
            json.dump(as_pointers(doc, shift), f)
        for t in (0.3, 1.1, 2.7):
            args = ["--animation", "InterpolationTest", "--time", repr(t)]
            a = render(quatview, original, os.path.join(out, "interpolation_%r.png" % t), *args, camera=False)
            b = render(quatview, path, "%s_%r.png" % (path, t), *args, camera=False)
            same_pixels = filecmp.cmp(a, b, shallow=False)
            nodes = [json.loads(run([quatview, "animate", p, "--times", repr(t), "--json", "--animation",
                                     "InterpolationTest"]).stdout)["samples"][0]["nodes"] for p in (original, path)]
            same = same_pixels and nodes[0] == nodes[1]
            ok = same if shift == 0 else not same_pixels
            failures += not ok
            print("%s %s t=%r: %s" % ("ok" if ok else "FAILED", name, t,
                                      "the channels' poses and pixels" if shift == 0 else "another picture"))
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("out", help="the folder to write into")
    parser.add_argument("--reference-error", help="the numpy reference's error to report (a failing twin)")
    args = parser.parse_args()
    quatview, out, error = args.quatview, args.out, args.reference_error
    os.makedirs(out, exist_ok=True)
    animated = os.path.join(out, "pointer.gltf")
    model().write(animated)
    gltf = Gltf(animated)
    failures = 0
    largest = 0.0
    for k, t in enumerate(TIMES):
        got = pointer_values(quatview, animated, t)
        want = reference_values(gltf, t, error)
        for pointer, value in want.items():
            diff = float(np.max(np.abs(np.array(got[pointer]) - value)))
            largest = max(largest, diff)
            if diff > TOLERANCE:
                failures += 1
                print("FAILED t=%r %s: animate %s, Appendix C %s" % (t, pointer, got[pointer], list(value)))
        if error:
            continue
        still = static_file(out, "static_%02d.gltf" % k, got)
        a = render(quatview, animated, os.path.join(out, "animated_%02d.png" % k), "--animation", "0", "--time",
                   repr(t))
        s = render(quatview, still, still + ".png")
        same = filecmp.cmp(a, s, shallow=False)
        failures += not same
        print("%s t=%r: the animated render equals the static file's (%s)" % ("ok" if same else "FAILED", t,
                                                                                 "identical" if same else "differ"))
    print("largest difference from appendix_c.py: %.3g" % largest)
    if error:
        print("(against the %s reference: the check %s)" % (error, "failed, as it must" if failures else "PASSED"))
        return 0 if failures else 1
    # The twins: each property alone 0.1 s later is another picture.
    now, later = pointer_values(quatview, animated, TWIN_TIME), pointer_values(quatview, animated, TWIN_TIME + 0.1)
    a = render(quatview, animated, os.path.join(out, "twin_animated.png"), "--animation", "0", "--time",
               repr(TWIN_TIME))
    for n, pointer in enumerate(now):
        values = dict(now)
        values[pointer] = later[pointer]
        path = static_file(out, "twin_%d.gltf" % n, values)
        differs = not filecmp.cmp(a, render(quatview, path, path + ".png"), shallow=False)
        failures += not differs
        print("%s %s 0.1 s later draws differently" % ("ok" if differs else "FAILED", pointer))
    same = filecmp.cmp(a, render(quatview, static_file(out, "twin_now.gltf", now), os.path.join(out, "twin_now.png")),
                       shallow=False)
    failures += not same
    print("%s the static file of the values at %r draws as the animation" % ("ok" if same else "FAILED", TWIN_TIME))
    failures += check_hostile(quatview, out)
    failures += check_node_pointers(quatview, out)
    print("%d failures" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
