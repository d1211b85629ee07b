#!/usr/bin/env python3
"""quatview test with sequence cases (issue 22, item 6): a turntable case and an animation case pass
against the baselines `--update all` wrote (one animated WebP each, its frames those of `render -o
NAME.webp` and, encoded as PNG, of `render -o frame_%04d.png`, byte for byte); one animation keyframe
moved fails exactly that case naming its first differing frame (JSON, and the JUnit XML parsed here);
a wrong frame count fails naming both counts; a missing baseline is new, an unreadable one an error;
--jobs 2, shards and --merge carry the frames; SIGKILL during --update leaves each sequence old or
complete.

usage: sequence_test.py QUATVIEW MODELS_DIR OUT_DIR CASE...
The baselines are decoded by Pillow (its own WebP reader), not by quatview.
"""
import argparse
import base64
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

from PIL import Image

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("quatview", help="the quatview binary")
parser.add_argument("models", help="the folder of generated test models")
parser.add_argument("out", help="the folder to write into")
parser.add_argument("cases", nargs="*", help="the cases to run")
ARGS = parser.parse_args()
QUATVIEW, MODELS, OUT = ARGS.quatview, ARGS.models, ARGS.out
ENV = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "CI_NODE_INDEX", "CI_NODE_TOTAL")}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)


def run(args, cwd=None, timeout=300):
    return subprocess.run([QUATVIEW] + args, capture_output=True, text=True, env=ENV, cwd=cwd, timeout=timeout)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def load(path):
    with open(path) as f:
        return json.load(f)


def webp_frames(path):
    """Every frame of an animated WebP as RGBA bytes, by Pillow."""
    frames = []
    with Image.open(path) as image:
        for k in range(getattr(image, "n_frames", 1)):
            image.seek(k)
            frames.append(image.convert("RGBA").tobytes())
    return frames


def png_pixels(path):
    with Image.open(path) as image:
        return image.convert("RGBA").tobytes()


# A slab that turns about the vertical (its own animation) inside eight small still markers at the
# corners of [-1, 1]^3: the markers alone set the animation's framing, so moving a key changes only the
# frames whose times it reaches.
def box(centre, half):
    """A box of per-axis half sizes `half` (a number for a cube)."""
    half = half if isinstance(half, (list, tuple)) else (half, half, half)
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            u, v = [(axis + 1) % 3, (axis + 2) % 3]
            base = len(positions)
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = list(centre)
                p[axis] += sign * half[axis]
                p[u] += a * half[u]
                p[v] += b * half[v]
                positions.append(p)
                normals.append(n)
            quad = [0, 1, 2, 0, 2, 3] if sign > 0 else [0, 2, 1, 0, 3, 2]
            indices += [base + i for i in quad]
    return positions, normals, indices


def spinner(last_key_degrees):
    import math
    blob, views, accessors = bytearray(), [], []

    def add(values, fmt, type_, count, minmax=None, target=None):
        while len(blob) % 4:
            blob.append(0)
        view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(values) * struct.calcsize(fmt)}
        if target:
            view["target"] = target
        blob.extend(struct.pack("<%d%s" % (len(values), fmt), *values))
        views.append(view)
        accessor = {"bufferView": len(views) - 1, "componentType": 5125 if fmt == "I" else 5126, "count": count,
                    "type": type_}
        if minmax:
            accessor["min"], accessor["max"] = minmax
        accessors.append(accessor)
        return len(accessors) - 1

    def mesh_of(positions, normals, indices):
        flat = [c for p in positions for c in p]
        lo = [min(p[i] for p in positions) for i in range(3)]
        hi = [max(p[i] for p in positions) for i in range(3)]
        return {"attributes": {"POSITION": add(flat, "f", "VEC3", len(positions), (lo, hi), 34962),
                               "NORMAL": add([c for n in normals for c in n], "f", "VEC3", len(normals), None, 34962)},
                "indices": add(indices, "I", "SCALAR", len(indices), None, 34963)}

    # The turning part: a slab off the axis, so no two frames' turns look alike.
    meshes = [{"primitives": [dict(mesh_of(*box((0.3, 0, 0), (0.35, 0.25, 0.15))), material=0)]},
              {"primitives": [dict(mesh_of(*box((0, 0, 0), 0.05)), material=1)]}]
    nodes = [{"mesh": 0}]
    for x in (-1, 1):
        for y in (-1, 1):
            for z in (-1, 1):
                nodes.append({"mesh": 1, "translation": [x * 0.95, y * 0.95, z * 0.95]})
    keys = [0.0, 1.2, 2.0]
    degrees = [0.0, 72.0, last_key_degrees]
    rotations = []
    for d in degrees:  # about the vertical
        h = math.radians(d) / 2
        rotations += [0.0, math.sin(h), 0.0, math.cos(h)]
    times = add(keys, "f", "SCALAR", 3, ([0.0], [2.0]))
    values = add(rotations, "f", "VEC4", 3)
    doc = {"asset": {"version": "2.0", "generator": "quatview tests/suite/sequence_test.py"},
           "scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}], "nodes": nodes, "meshes": meshes,
           "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.5, 0.1, 1], "metallicFactor": 0}},
                         {"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.6, 0.9, 1], "metallicFactor": 0}}],
           "animations": [{"name": "spin", "samplers": [{"input": times, "output": values, "interpolation": "LINEAR"}],
                           "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}]}],
           "buffers": [{"byteLength": len(blob),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
           "bufferViews": views, "accessors": accessors}
    return doc


# Frames 0..4 sample t = 0, 0.5, 1, 1.5, 2: the last key (t = 2) reaches frames 3 and 4 only.
DEFAULTS = {"size": "72x72", "background": "0.2,0.2,0.25", "metric": "pixel", "axis-angle": "1,0,0,25"}
CASES = [
    {"name": "letter_turn", "model": "models/letter_f.glb", "turntable": 6, "elevation": 20},
    {"name": "spin_anim", "model": "models/spinner.gltf", "animation": "spin", "frames": 5},
    {"name": "letter_still", "model": "models/letter_f.glb", "axis-angle": "0,1,0,30"},
]


def fresh(name, last_key=120.0, cases=None):
    folder = os.path.join(OUT, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(os.path.join(folder, "models"))
    shutil.copy(os.path.join(MODELS, "letter_f.glb"), os.path.join(folder, "models"))
    write_model(folder, last_key)
    write_suite(folder, cases or CASES)
    return folder, os.path.join(folder, "suite.json")


def write_model(folder, last_key):
    with open(os.path.join(folder, "models", "spinner.gltf"), "w") as f:
        json.dump(spinner(last_key), f)


def write_suite(folder, cases):
    with open(os.path.join(folder, "suite.json"), "w") as f:
        json.dump({"defaults": DEFAULTS, "cases": cases}, f, indent=1)


def render_args(case):
    """The case as `render` flags (the suite's defaults, the case's keys replacing them)."""
    job = dict(DEFAULTS)
    job.update({k: v for k, v in case.items() if k != "name"})
    job.pop("metric")
    args = [job.pop("model")]
    for key, value in job.items():
        for v in (value if isinstance(value, list) else [value]):
            args += ["--" + key, str(v)]
    return args


def by_name(document):
    return {c["name"]: c for c in document["cases"]}


def case_pass_and_frames():
    """--update all writes NAME.webp per sequence; the run after passes; the baseline is `render -o
    NAME.webp`'s bytes and the report's frames `render -o frame_%04d.png`'s."""
    d, suite = fresh("pass_and_frames")
    r = run(["test", suite, "--update", "all", "--json", f"{d}/first.json"])
    check(r.returncode == 0, f"--update all exits 0 ({r.returncode}: {r.stderr})")
    baselines = os.path.join(d, "suite.baselines")
    check(sorted(os.listdir(baselines)) == ["letter_still.png", "letter_turn.webp", "spin_anim.webp"],
          f"one WebP per sequence, a PNG for the still case: {sorted(os.listdir(baselines))}")
    first = by_name(load(f"{d}/first.json"))
    check(all(c["verdict"] == "new" for c in first.values()), "the first run's cases are new")
    for name, count in (("letter_turn", 6), ("spin_anim", 5)):
        frames = webp_frames(os.path.join(baselines, name + ".webp"))
        check(len(frames) == count, f"{name}: the baseline has {count} frames (Pillow read {len(frames)})")
        check(len(set(frames)) == count, f"{name}: its frames differ from each other (the model moves)")
        check(first[name]["frames"] == count, f"{name}: the document counts the frames: {first[name].get('frames')}")

    r = run(["test", suite, "--json", f"{d}/second.json", "--report", f"{d}/report", "--junit", f"{d}/junit.xml"])
    check(r.returncode == 0, f"the run after --update all passes ({r.returncode}: {r.stderr})")
    second = by_name(load(f"{d}/second.json"))
    check({c["verdict"] for c in second.values()} == {"pass"}, f"every case passes: {second}")
    for name, count in (("letter_turn", 6), ("spin_anim", 5)):
        c = second[name]
        check(c["frame_values"] == [0.0] * count and c["failed_frames"] == 0 and c["frame"] == 0,
              f"{name}: every frame equals its baseline's: {c}")
        check(len(c["frame_images"]) == count and all({"expected", "actual"} <= set(f) for f in c["frame_images"]),
              f"{name}: each frame's expected and actual in the report")
    check("frames" not in second["letter_still"], "a still case has no frames fields")

    # render: the same job's WebP is the baseline's bytes, its PNG frames the report's actual frames.
    for name in ("letter_turn", "spin_anim"):
        case = next(c for c in CASES if c["name"] == name)
        webp = os.path.join(d, name + ".webp")
        r = run(["render"] + render_args(case) + ["-o", webp, "--quiet"], cwd=d)
        check(r.returncode == 0, f"render {name}: {r.stderr}")
        check(read(webp) == read(os.path.join(baselines, name + ".webp")),
              f"{name}: the baseline is byte-identical to render -o {name}.webp")
        os.makedirs(os.path.join(d, "render_" + name))
        r = run(["render"] + render_args(case) + ["-o", os.path.join(d, "render_" + name, "f_%04d.png"), "--quiet"], cwd=d)
        check(r.returncode == 0, f"render {name} PNG frames: {r.stderr}")
        for k, images in enumerate(second[name]["frame_images"]):
            rendered = read(os.path.join(d, "render_" + name, "f_%04d.png" % k))
            check(read(os.path.join(d, "report", images["actual"])) == rendered,
                  f"{name} frame {k}: the report's actual PNG is render's frame byte for byte")
            check(png_pixels(os.path.join(d, "report", images["expected"])) == webp_frames(webp)[k],
                  f"{name} frame {k}: the expected PNG has the baseline frame's pixels")
    junit = ElementTree.parse(f"{d}/junit.xml").getroot()
    check([t.get("name") for t in junit.iter("testcase")] == [c["name"] for c in CASES] and
          all(t.find("failure") is None for t in junit.iter("testcase")), "JUnit: every case passes")


def case_keyframe_moved():
    """The animation's last key moved 15 degrees: exactly spin_anim fails, at frame 3 (the first frame
    whose time the key reaches), its worst frame 4; JSON and JUnit say so. Twin: the key put back passes."""
    d, suite = fresh("keyframe_moved")
    check(run(["test", suite, "--update", "all", "--quiet"]).returncode == 0, "baselines written")
    write_model(d, 135.0)
    r = run(["test", suite, "--json", f"{d}/moved.json", "--junit", f"{d}/junit.xml", "--report", f"{d}/report"])
    check(r.returncode == 1, f"a moved key fails: exit 1 ({r.returncode}: {r.stderr})")
    doc = by_name(load(f"{d}/moved.json"))
    check([n for n, c in doc.items() if c["verdict"] != "pass"] == ["spin_anim"],
          f"exactly the animation case fails: {[(n, c['verdict']) for n, c in doc.items()]}")
    spin = doc["spin_anim"]
    values = spin["frame_values"]
    check(values[:3] == [0.0, 0.0, 0.0] and all(v > 0 for v in values[3:]),
          f"frames 0-2 equal the baseline, 3 and 4 differ: {values}")
    check(spin["frame"] == 3 and spin["failed_frames"] == 2 and spin["worst_frame"] == 4 and spin["value"] == values[3]
          and spin["worst_value"] == values[4], f"the first differing frame 3 and the worst 4: {spin}")
    check(spin["message"].startswith("frame 3 of 5 differs: pixel ") and "worst, frame 4" in spin["message"],
          f"the message names the frame: {spin['message']!r}")
    check(spin["images"]["diff"] == spin["frame_images"][3]["diff"] and "diff" not in spin["frame_images"][0],
          f"the case's images are frame 3's; an equal frame has no diff: {spin['images']}")
    junit = ElementTree.parse(f"{d}/junit.xml").getroot()
    failed = [t for t in junit.iter("testcase") if t.find("failure") is not None]
    check([t.get("name") for t in failed] == ["spin_anim"], f"JUnit: one failure, spin_anim: {[t.get('name') for t in failed]}")
    if failed:
        failure = failed[0].find("failure")
        check("frame 3 of 5" in failure.get("message") and "\nframe: 3\n" in failure.text and
              "worst frame: 4" in failure.text, f"JUnit names the frame: {failure.get('message')!r} {failure.text!r}")
    check("spin_anim" in r.stderr and "frame 3" in r.stderr, f"the progress line names it: {r.stderr!r}")
    write_model(d, 120.0)
    check(run(["test", suite, "--quiet"]).returncode == 0, "the key put back: the suite passes again")


def case_frame_count():
    """A baseline of another frame count fails the case naming both counts; --update failed mends it;
    a missing baseline is new, an unreadable one an error, the other cases pass."""
    d, suite = fresh("frame_count")
    check(run(["test", suite, "--update", "all", "--quiet"]).returncode == 0, "baselines written")
    fewer = [dict(c, frames=4) if c["name"] == "spin_anim" else c for c in CASES]
    write_suite(d, fewer)
    r = run(["test", suite, "--json", f"{d}/count.json", "--report", f"{d}/report"])
    doc = by_name(load(f"{d}/count.json"))
    check(r.returncode == 1 and doc["spin_anim"]["verdict"] == "fail", f"4 frames against 5: fail ({r.returncode})")
    check("4 frames, the baseline has 5" in doc["spin_anim"]["message"], f"both counts named: {doc['spin_anim']['message']!r}")
    check(len(doc["spin_anim"]["frame_images"]) == 5, "the report shows the baseline's five frames and the four")
    check(doc["letter_turn"]["verdict"] == "pass" and doc["letter_still"]["verdict"] == "pass", "the others pass")
    r = run(["test", suite, "--update", "failed"])
    check(r.returncode == 0 and "spin_anim.webp (failed)" in r.stdout, f"--update failed rewrites it: {r.stdout!r}")
    check(len(webp_frames(os.path.join(d, "suite.baselines", "spin_anim.webp"))) == 4, "now of four frames")
    os.remove(os.path.join(d, "suite.baselines", "letter_turn.webp"))
    with open(os.path.join(d, "suite.baselines", "spin_anim.webp"), "wb") as f:
        f.write(b"RIFF\x10\x00\x00\x00WEBPnot really")
    r = run(["test", suite, "--json", f"{d}/broken.json"])
    doc = by_name(load(f"{d}/broken.json"))
    check(r.returncode == 1 and doc["letter_turn"]["verdict"] == "new" and doc["spin_anim"]["verdict"] == "error" and
          doc["letter_still"]["verdict"] == "pass", f"missing: new, unreadable: error: {[(n, c['verdict']) for n, c in doc.items()]}")
    check("spin_anim.webp" in doc["spin_anim"]["message"], f"the error names the file: {doc['spin_anim']['message']!r}")
    # The frames held together are bounded before the first draws: 6 frames of 72x72 are 124416 bytes.
    write_suite(d, CASES)
    r = run(["test", suite, "--json", f"{d}/budget.json", "--max-image-bytes", "124415"])
    doc = by_name(load(f"{d}/budget.json"))
    check(r.returncode == 1 and doc["letter_turn"]["verdict"] == "error" and
          "6 frames of 72x72 take 124416 bytes" in doc["letter_turn"]["message"],
          f"over --max-image-bytes: that case's error: {doc['letter_turn']}")
    r = run(["test", suite, "--json", f"{d}/budget.json", "--max-image-bytes", "124416"])
    check(by_name(load(f"{d}/budget.json"))["letter_turn"]["verdict"] != "error", "at the budget: drawn")
    bad = [dict(CASES[0], verify=0.1)]
    write_suite(d, bad)
    r = run(["test", suite])
    check(r.returncode == 2 and "suite.json: /cases/0/verify:" in r.stderr, f"verify on a sequence is refused: {r.stderr!r}")


def case_jobs_shards():
    """--jobs 2 gives --jobs 1's document; two shards merged give every case once, the frames' images
    copied into the merged report."""
    many = [dict(c, name=f"{c['name']}_{i}") for i in range(2) for c in CASES]
    d, suite = fresh("jobs_shards", cases=many)
    check(run(["test", suite, "--update", "all", "--quiet"]).returncode == 0, "baselines written")
    write_model(d, 135.0)
    one = run(["test", suite, "--jobs", "1", "--json", f"{d}/one.json", "--report", f"{d}/one"])
    two = run(["test", suite, "--jobs", "2", "--json", f"{d}/two.json", "--report", f"{d}/two"])
    check(one.returncode == 1 and two.returncode == 1, f"exit 1 both: {one.returncode} {two.returncode} {two.stderr}")
    strip = lambda doc: [{k: v for k, v in c.items() if k != "seconds"} for c in doc["cases"]]
    check(strip(load(f"{d}/one.json")) == strip(load(f"{d}/two.json")), "--jobs 2: the same document as --jobs 1")
    for c in load(f"{d}/one.json")["cases"]:
        for k, images in enumerate(c.get("frame_images", [])):
            for key, path in images.items():
                check(read(os.path.join(d, "one", path)) == read(os.path.join(d, "two", path)),
                      f"{c['name']} frame {k} {key}: the same bytes")
    for k in (1, 2):
        run(["test", suite, "--shard", f"{k}/2", "--report", f"{d}/shard{k}", "--quiet"])
    r = run(["test", "--merge", f"{d}/shard1", f"{d}/shard2", "--report", f"{d}/merged", "--json", f"{d}/merged.json"])
    check(r.returncode == 1, f"the merge fails as the run did ({r.returncode}: {r.stderr})")
    merged = by_name(load(f"{d}/merged.json"))
    check(sorted(merged) == sorted(c["name"] for c in many), f"every case once: {sorted(merged)}")
    spin = merged["spin_anim_0"]
    check(spin["frame"] == 3 and spin["verdict"] == "fail", f"the merged case keeps its frame: {spin.get('frame')}")
    for k, images in enumerate(spin["frame_images"]):
        for key, path in images.items():
            check(not os.path.isabs(path) and os.path.exists(os.path.join(d, "merged", path)),
                  f"frame {k} {key} copied into the merged report: {path}")
    check(spin["images"]["actual"] == spin["frame_images"][3]["actual"], "the shown frame's images are its frame's files")


def case_killed_update():
    """SIGKILL during --update all of sequences: every NAME.webp is the old file or a complete new one."""
    many = [dict(CASES[0], name=f"turn_{i:02d}", turntable=6 + i % 3) for i in range(10)]
    d, suite = fresh("killed", cases=many)
    baselines = os.path.join(d, "suite.baselines")
    check(run(["test", suite, "--update", "all", "--quiet"]).returncode == 0, "old baselines written")
    old = {c["name"]: read(os.path.join(baselines, c["name"] + ".webp")) for c in many}
    write_suite(d, [dict(c, exposure=0.5) for c in many])  # every frame changes
    mixed = 0
    for attempt in range(3):
        proc = subprocess.Popen([QUATVIEW, "test", suite, "--update", "all"], stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, env=ENV)
        first = proc.stdout.readline()
        time.sleep(0.02 * attempt)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        proc.stdout.close()
        check(first.startswith(b"updated "), f"attempt {attempt}: killed during the update: {first!r}")
        states = []
        for c in many:
            path = os.path.join(baselines, c["name"] + ".webp")
            if read(path) == old[c["name"]]:
                states.append("old")
                continue
            states.append("new")
            frames = webp_frames(path)
            check(len(frames) == c["turntable"], f"{c['name']}: a new baseline is complete ({len(frames)} frames)")
        mixed += "old" in states and "new" in states
        for c in many:
            with open(os.path.join(baselines, c["name"] + ".webp"), "wb") as f:
                f.write(old[c["name"]])
    check(mixed > 0, "a kill fell between two updates (some old, some new)")


CASES_BY_NAME = {"pass_and_frames": case_pass_and_frames, "keyframe_moved": case_keyframe_moved,
                 "frame_count": case_frame_count, "jobs_shards": case_jobs_shards, "killed_update": case_killed_update}

if __name__ == "__main__":
    for name in ARGS.cases:
        CASES_BY_NAME[name]()
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("ok")
