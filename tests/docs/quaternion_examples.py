#!/usr/bin/env python3
"""The worked examples of docs/QUATERNIONS.md against numpy and the quatview command line.

  quaternion_examples.py QUATVIEW DOC OUTDIR
  quaternion_examples.py QUATVIEW DOC OUTDIR --doctored DOC_TEST

Reads every fenced block tagged `example` (key: value lines) and checks the numbers it states:
against an independent numpy evaluation of the algebra (Hamilton products, the sandwich, atan2, slerp
with the shorter-arc choice, the arcball's sphere mapping), and against quatview itself where its
command line shows the result: `verify` prints the composed rotation flags as `requested:` and must
find them in the pixels (`result: match`); `render --keyframes` prints each frame's orientation.
Quaternions to 1e-6 (component-wise: the page states the very quaternion, sign included), angles to
1e-4 degrees. Exit 0 when every example holds, 1 otherwise.

With --doctored, the proof that the check can fail: for every numeric field of every example, a copy
of the page with that one number changed (the last, or the first when the last is the only non-zero
one; +0.01, +1 for a viewport) must be reported, for exactly that example, by numpy, by the library
test DOC_TEST (tests/docs/quaternion_doc_test.cpp, run on the copy through QUATVIEW_QUATERNIONS_DOC)
and, for the fields the command line shows, by quatview's CLI.
"""
import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np

QUAT_TOL = 1e-6
DEGREES_TOL = 1e-4
KINDS = ("rotation", "gltf", "angle", "slerp", "arcball")
# The fields the command line shows, per kind (the others are checked by numpy and the library only).
CLI_FIELDS = {"rotation": ("flags", "quaternion"), "slerp": ("a", "b", "t", "result")}
TEXT_FIELDS = ("name", "kind")


# ---- the page ----

def parse_examples(text):
    """[(name, kind, {key: value string})] of every ```example block, in order."""
    examples = []
    for block in re.findall(r"^```example\n(.*?)^```$", text, flags=re.S | re.M):
        fields = {}
        for line in block.splitlines():
            key, sep, value = line.partition(":")
            if not sep:
                raise ValueError("example line without 'key:': %r" % line)
            fields[key.strip()] = value.strip()
        examples.append(fields)
    return examples


def numbers(example, key):
    return [float(v) for v in example[key].split(",")]


# ---- numpy ----

def qmul(a, b):
    """Hamilton product of w,x,y,z arrays: [ab - u.v, a v + b u + u x v]."""
    u, v = a[1:], b[1:]
    return np.concatenate(([a[0] * b[0] - u @ v], a[0] * v + b[0] * u + np.cross(u, v)))


def conj(q):
    return np.concatenate(([q[0]], -q[1:]))


def axis_angle(x, y, z, degrees):
    axis = np.array([x, y, z]) / np.linalg.norm([x, y, z])
    half = np.radians(degrees) / 2
    return np.concatenate(([np.cos(half)], np.sin(half) * axis))


def compose_flags(flags):
    """The product of --axis-angle / --orientation flags, each applied after (left of) the ones before."""
    words = flags.split()
    if len(words) % 2 or not words:
        raise ValueError("flags: want FLAG VALUE pairs: %r" % flags)
    q = np.array([1.0, 0, 0, 0])
    for flag, value in zip(words[::2], words[1::2]):
        v = [float(x) for x in value.split(",")]
        if flag == "--axis-angle":
            turn = axis_angle(*v)
        elif flag == "--orientation":
            turn = np.array(v) / np.linalg.norm(v)
        else:
            raise ValueError("flags: unknown flag %s" % flag)
        q = qmul(turn, q)
    return q / np.linalg.norm(q)


def sandwich(q, p):
    return qmul(qmul(q, np.concatenate(([0.0], p))), conj(q) / (q @ q))[1:]


def to_axis_angle(q):
    v = q[1:]
    s = np.linalg.norm(v)
    angle = 2 * np.arctan2(s, abs(q[0]))
    axis = np.sign(q[0]) * v / s if s > 0 else np.array([1.0, 0, 0])
    return axis, np.degrees(angle)


def slerp_shortest(a, b, t):
    if a @ b < 0:
        b = -b
    omega = np.arccos(np.clip(a @ b, -1, 1))
    return (np.sin((1 - t) * omega) * a + np.sin(t * omega) * b) / np.sin(omega)


def arcball_point(width, height, x, y):
    r = min(width, height) / 2
    p = np.array([(x - width / 2) / r, (height / 2 - y) / r])
    mag = p @ p
    if mag > 1:
        return np.concatenate((p / np.sqrt(mag), [0.0]))
    return np.concatenate((p, [np.sqrt(1 - mag)]))


def numpy_values(e):
    """{field: value numpy computes for it} for the example's checked fields."""
    kind = e["kind"]
    out = {}
    if kind == "rotation":
        q = compose_flags(e["flags"])
        out["quaternion"] = q
        axis, degrees = to_axis_angle(q)
        out["axis-angle-of"] = np.concatenate((axis, [degrees]))
        if "vector" in e:
            out["result"] = sandwich(q, np.array(numbers(e, "vector")))
    elif kind == "gltf":
        x, y, z, w = numbers(e, "xyzw")
        q = np.array([w, x, y, z])
        out["quaternion"] = q
        out["result"] = sandwich(q, np.array(numbers(e, "vector")))
    elif kind == "angle":
        a, b = np.array(numbers(e, "a")), np.array(numbers(e, "b"))
        cos_half = abs(a @ b) / (np.linalg.norm(a) * np.linalg.norm(b))
        out["degrees"] = np.array([np.degrees(2 * np.arccos(min(1.0, cos_half)))])
    elif kind == "slerp":
        out["result"] = slerp_shortest(np.array(numbers(e, "a")), np.array(numbers(e, "b")), numbers(e, "t")[0])
    elif kind == "arcball":
        width, height = numbers(e, "viewport")
        p0 = arcball_point(width, height, *numbers(e, "press"))
        p1 = arcball_point(width, height, *numbers(e, "release"))
        drag = np.concatenate(([p0 @ p1], np.cross(p0, p1)))
        q = qmul(drag, np.array(numbers(e, "start")))
        out["result"] = q / np.linalg.norm(q)
    else:
        raise ValueError("unknown kind %r" % kind)
    return out


def tolerance(field):
    return DEGREES_TOL if field == "degrees" else QUAT_TOL


def differences(e, computed, source):
    """Lines naming each stated field that `computed` contradicts."""
    problems = []
    for field, value in computed.items():
        if field not in e:
            continue
        stated = np.array(numbers(e, field))
        tol = np.full(len(stated), tolerance(field))
        if field == "axis-angle-of":
            tol[3] = DEGREES_TOL
        if stated.shape != np.shape(value) or np.any(np.abs(stated - value) > tol):
            problems.append("example '%s': %s: %s says %s, the page %s" %
                            (e["name"], field, source, np.array2string(np.asarray(value), precision=9), e[field]))
    return problems


def check_numpy(e):
    return differences(e, numpy_values(e), "numpy")


# ---- the command line ----

def run(command):
    return subprocess.run(command, capture_output=True, text=True, check=False)


def wxyz(text):
    return np.array([float(v) for v in text.split(",")])


def check_cli(e, quatview, outdir):
    kind = e["kind"]
    if kind == "rotation":
        result = run([quatview, "verify", "--size", "128x128"] + e["flags"].split())
        requested = re.search(r"^requested: (\S+)$", result.stdout, flags=re.M)
        if requested is None:
            return ["example '%s': verify printed no 'requested:' (exit %d): %s" %
                    (e["name"], result.returncode, result.stderr.strip())]
        problems = differences(e, {"quaternion": wxyz(requested.group(1))}, "quatview verify")
        if result.returncode != 0 or "result: match" not in result.stdout:
            problems.append("example '%s': verify did not find the orientation in the pixels:\n%s" %
                            (e["name"], result.stdout))
        return problems
    if kind == "slerp":
        # Keys at times 0 and 1; N frames evenly spaced from 0 to 1 put frame k at time k/(N-1).
        t = numbers(e, "t")[0]
        frames = 3 if t == 0.5 else 0
        if frames == 0:
            return ["example '%s': the CLI check needs t = 0.5 (frames at 0, 0.5, 1)" % e["name"]]
        keys = {"interpolation": "slerp",
                "keyframes": [{"time": 0, "orientation": numbers(e, "a")}, {"time": 1, "orientation": numbers(e, "b")}]}
        folder = os.path.join(outdir, e["name"])
        os.makedirs(folder, exist_ok=True)
        keys_path = os.path.join(folder, "keys.json")
        with open(keys_path, "w") as f:
            json.dump(keys, f)
        result = run([quatview, "render", "--keyframes", keys_path, "--frames", str(frames), "--size", "16x16",
                      "-o", os.path.join(folder, "frame_%d.png")])
        lines = result.stdout.split()
        if result.returncode != 0 or len(lines) != 2 * frames:
            return ["example '%s': render --keyframes failed (exit %d): %s %s" %
                    (e["name"], result.returncode, result.stdout, result.stderr.strip())]
        return differences(e, {"result": wxyz(lines[3])}, "quatview render --keyframes")
    return []


# ---- the library test ----

def run_library(doc_test, doc):
    env = dict(os.environ, QUATVIEW_QUATERNIONS_DOC=doc)
    result = subprocess.run([doc_test], capture_output=True, text=True, check=False, env=env)
    return result.returncode, result.stdout + result.stderr


# ---- main ----

def check_all(examples, quatview, outdir):
    problems = []
    kinds = {e.get("kind") for e in examples}
    for kind in KINDS:
        if kind not in kinds:
            problems.append("no example of kind %s" % kind)
    for e in examples:
        problems += check_numpy(e) + check_cli(e, quatview, outdir)
    return problems


def doctor(text, example_index, field):
    """The page with one number of `field` in example `example_index` changed: the last one, or the first
    when the last is the only non-zero one (a change of scale alone would name the same rotation)."""
    block = list(re.finditer(r"^```example\n(.*?)^```$", text, flags=re.S | re.M))[example_index]
    line = re.search(r"^%s:(.*)$" % re.escape(field), block.group(1), flags=re.M)
    found = list(re.finditer(r"-?\d+(\.\d+)?", line.group(1)))
    nonzero = [m for m in found if float(m.group(0)) != 0]
    number = found[0] if nonzero == [found[-1]] and len(found) > 1 else found[-1]
    step = 1 if field == "viewport" else 0.01
    start = block.start(1) + line.start(1) + number.start()
    return text[:start] + repr(float(number.group(0)) + step) + text[start + len(number.group(0)):]


def check_doctored(doc, examples, quatview, outdir, doc_test):
    """Problems if any doctored copy goes unreported by a checker that should see it."""
    code, output = run_library(doc_test, doc)
    if code != 0:
        return ["the library test fails on the page itself:\n" + output]
    with open(doc) as f:
        text = f.read()
    problems = []
    copies = 0
    for index, e in enumerate(examples):
        for field in e:
            if field in TEXT_FIELDS:
                continue
            copies += 1
            copy_text = doctor(text, index, field)
            doctored = parse_examples(copy_text)[index]
            what = "example '%s' with %s: %s" % (e["name"], field, doctored[field])
            missed = []
            if not check_numpy(doctored):
                missed.append("numpy")
            path = os.path.join(outdir, "doctored.md")
            with open(path, "w") as f:
                f.write(copy_text)
            code, output = run_library(doc_test, path)
            blamed = [x["name"] for x in examples if "example '%s'" % x["name"] in output]
            if code == 0 or blamed != [e["name"]]:
                missed.append("the library test (blamed %s)" % blamed)
            if field in CLI_FIELDS.get(e["kind"], ()) and not check_cli(doctored, quatview, outdir):
                missed.append("the command line")
            print("doctored %-60s %s" % (what, "missed by " + ", ".join(missed) if missed else "caught"))
            problems += ["%s missed %s" % (m, what) for m in missed]
    print("%d doctored copies" % copies)
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("quatview")
    parser.add_argument("doc")
    parser.add_argument("outdir")
    parser.add_argument("--doctored", metavar="DOC_TEST", help="the library test executable")
    args = parser.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    with open(args.doc) as f:
        examples = parse_examples(f.read())
    if args.doctored:
        problems = check_doctored(args.doc, examples, args.quatview, args.outdir, args.doctored)
    else:
        problems = check_all(examples, args.quatview, args.outdir)
        for e in examples:
            wrong = any("example '%s'" % e["name"] in p for p in problems)
            print("%-40s %-9s %s" % (e["name"], e["kind"], "WRONG" if wrong else "ok"))
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
