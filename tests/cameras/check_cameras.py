#!/usr/bin/env python3
"""The file's cameras (glTF 3.10), golden-free, through `quatview render --camera` (issue 10, proof 4).

  check_cameras.py QUATVIEW MODELS_DIR OUTDIR

1. A perspective camera placed where quatview's framing camera sits (on +Z of the bounding-sphere
   centre at r * 1.05 / sin(22.5 deg), 45 deg field of view) renders the default model exactly as the
   framing camera does, at any orientation (the turn is about the sphere centre in the camera's axes).
2. The same model with its mesh node moved by a rigid transform M, and the camera node by M too, renders
   the same picture through the camera: the view is the inverse of the camera node's world transform
   (scale removed), so the model transformed by the inverse camera is what the default camera sees.
   Compared at the rest orientation only: a turn pivots about the centre of the world-space box, and
   the box of a rotated model is not the rotated box (the framing does not allow more).
3. Failing twins: the camera node rotated 1 degree more, or moved by 1% of the radius, must differ.
   A scale on the camera node changes nothing (the spec removes it), and a test checks that too.
4. `verify --camera` reads the orientation back through a file camera within 0.05 degrees (perspective
   and orthographic cameras of assets' cameras.gltf, 300x200 so the aspect ratios differ), and
   measuring those pixels as if seen through the other camera must fail.
Images go to OUTDIR.
"""
import argparse
import json
import math
import os
import subprocess
import sys

SIZE = "160x160"


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def quat_mul(a, b):  # x, y, z, w
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz]


def quat_axis_angle(axis, degrees):
    x, y, z = normalize(axis)
    h = math.radians(degrees) / 2
    return [x * math.sin(h), y * math.sin(h), z * math.sin(h), math.cos(h)]


def rotate(q, v):
    qv = quat_mul(quat_mul(q, list(v) + [0.0]), [-q[0], -q[1], -q[2], q[3]])
    return qv[:3]


def run(command):
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    return result.returncode, result.stdout + result.stderr


def bounding_sphere(quatview, model):
    code, text = run([quatview, "info", model, "--json"])
    if code != 0:
        raise SystemExit("info failed: " + text)
    info = json.loads(text[text.index("{"):])
    return info["boundingSphere"]["center"], info["boundingSphere"]["radius"]


def write_variant(base, path, camera_translation, camera_rotation, mesh_transform=None, camera_scale=None):
    doc = json.loads(json.dumps(base))
    doc["cameras"] = [{"type": "perspective", "name": "framing",
                       "perspective": {"yfov": math.radians(45), "aspectRatio": 1.0, "znear": 0.05, "zfar": 100}}]
    camera = {"name": "camera", "camera": 0, "translation": camera_translation, "rotation": camera_rotation}
    if camera_scale:
        camera["scale"] = camera_scale
    mesh_node = doc["nodes"][0]
    if mesh_transform:
        mesh_node.update(mesh_transform)
    doc["nodes"].append(camera)
    doc["scenes"][0]["nodes"] = [0, len(doc["nodes"]) - 1]
    with open(path, "w") as f:
        json.dump(doc, f)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("models", help="the folder of generated test models")
    parser.add_argument("outdir", help="the folder to write into")
    args = parser.parse_args()
    quatview, models, outdir = args.quatview, args.models, args.outdir
    os.makedirs(outdir, exist_ok=True)
    base_path = os.path.join(models, "quatview_axes.gltf")
    with open(base_path) as f:
        base = json.load(f)
    center, radius = bounding_sphere(quatview, base_path)
    distance = radius * 1.05 / math.sin(math.radians(22.5))
    identity = [0.0, 0.0, 0.0, 1.0]
    # M: a rigid move of the whole model; the camera rides along.
    m_rotation = quat_axis_angle((0.4, -1.0, 0.7), 63.0)
    m_translation = [2.0, -1.5, 0.75]
    eye = [center[0], center[1], center[2] + distance]
    moved_eye = [a + b for a, b in zip(rotate(m_rotation, eye), m_translation)]
    moved = {"rotation": m_rotation, "translation": m_translation}
    variants = {
        "placed": dict(camera_translation=eye, camera_rotation=identity),
        "moved": dict(camera_translation=moved_eye, camera_rotation=m_rotation, mesh_transform=moved),
        "moved.camera_off_1deg": dict(camera_translation=moved_eye,
                                      camera_rotation=quat_mul(m_rotation, quat_axis_angle((0, 1, 0), 1.0)),
                                      mesh_transform=moved),
        "moved.camera_shifted": dict(camera_translation=[moved_eye[0] + 0.01 * radius] + moved_eye[1:],
                                     camera_rotation=m_rotation, mesh_transform=moved),
        "moved_scaled": dict(camera_translation=moved_eye, camera_rotation=m_rotation, mesh_transform=moved,
                             camera_scale=[1.0, 1.0, 1.3]),
    }
    failures = 0
    for orientation in ("1,0,0,0", "0.8,0.2,-0.5,0.26"):
        expected = os.path.join(outdir, "framing.%s.png" % orientation)
        code, text = run([quatview, "render", base_path, "--size", SIZE, "--orientation", orientation, "-o", expected])
        if code != 0:
            raise SystemExit("render failed: " + text)
        for name, fields in variants.items():
            if name.startswith("moved") and orientation != "1,0,0,0":
                continue
            model = os.path.join(outdir, name + ".gltf")
            write_variant(base, model, **fields)
            actual = os.path.join(outdir, "%s.%s.png" % (name, orientation))
            code, text = run([quatview, "render", model, "--camera", "framing", "--size", SIZE,
                              "--orientation", orientation, "-o", actual])
            if code not in (0,):
                print("FAILED %s: render exit %d: %s" % (name, code, text.strip()))
                failures += 1
                continue
            # The same scene seen from the same place: only rounding of the different matrices differs.
            code, text = run([quatview, "compare", actual, expected, "--tolerance", "8", "--max-fraction", "0.002"])
            want = "differ" if "." in name else "match"
            got = "match" if code == 0 else "differ"
            ok = want == got
            failures += not ok
            print("%s %s at %s: expected %s: %s" % ("ok" if ok else "FAILED", name, orientation, want,
                                                    " ".join(text.split())))
    failures += check_verify(quatview, os.path.join(models, "cameras.gltf"), outdir)
    return 1 if failures else 0


def check_verify(quatview, model, outdir):
    failures = 0
    turn = "0.3,1,0.2,37"
    for camera, other in (("oblique", "left_ortho"), ("left_ortho", "oblique")):
        coordinates = os.path.join(outdir, "verify.%s.pfm" % camera)
        depth = os.path.join(outdir, "verify.%s.depth.pfm" % camera)
        code, text = run([quatview, "render", model, "--camera", camera, "--axis-angle", turn, "--size", "300x200",
                          "--shading", "coordinates", "-o", coordinates, "--depth", depth])
        if code != 0:
            raise SystemExit("render failed: " + text)
        for through, want in ((camera, 0), (other, 1)):
            code, text = run([quatview, "verify", model, "--camera", through, "--axis-angle", turn,
                              "--image", coordinates, "--depth", depth])
            error = [line for line in text.splitlines() if line.startswith("error:")]
            ok = code == want
            failures += not ok
            print("%s verify of %s pixels through %s: exit %d (want %d) %s" %
                  ("ok" if ok else "FAILED", camera, through, code, want, error[0] if error else text.strip()))
    return failures


if __name__ == "__main__":
    sys.exit(main())
