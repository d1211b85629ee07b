#!/usr/bin/env python3
"""quatview render --batch: every job's PNG byte-identical to the same single `render`, defaults and
overrides, bad jobs reported by line while the rest are written, refused outputs, standard input, and a
model edited between two jobs seen by the second. Standard library only.

usage: batch_test.py QUATVIEW MODELS_DIR OUT_DIR [CASE ...]
Each case has a twin that must be told apart (a slightly different render, the composed rotation, the
model before the edit): the proof that the comparison can fail.
"""
import argparse
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("quatview", help="the quatview binary")
parser.add_argument("models", help="the folder of generated test models")
parser.add_argument("out", help="the folder to write into")
parser.add_argument("cases", nargs="*", help="the cases to run (default: all)")
ARGS = parser.parse_args()
QUATVIEW, MODELS, OUT = ARGS.quatview, ARGS.models, ARGS.out
ENV = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)


def run(args, stdin=None):
    return subprocess.run([QUATVIEW] + args, input=stdin, capture_output=True, text=True, env=ENV, timeout=300)


def png_pixels(path):
    """RGBA8 (or RGB8) rows of a non-interlaced PNG, unfiltered: enough to see that an image is not blank."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width, height, channels = 8, b"", 0, 0, 4
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8, path
            channels = {2: 3, 6: 4, 0: 1, 4: 2}[colour]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            predictor = [0, a, b, (a + b) // 2, a if abs(b - c) <= abs(a - c) and abs(b - c) <= abs(a + b - 2 * c)
                         else (b if abs(a - c) <= abs(a + b - 2 * c) else c)]
            if kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                predictor[4] = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            line[i] = (line[i] + predictor[kind]) & 0xFF
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def distinct_colours(path):
    width, _, channels, rows = png_pixels(path)
    return len({row[i:i + channels] for row in rows for i in range(0, width * channels, channels)})


def same_bytes(a, b):
    return os.path.exists(a) and os.path.exists(b) and open(a, "rb").read() == open(b, "rb").read()


def fresh(name):
    folder = os.path.join(OUT, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    return folder


def job_flags(job):
    """A job as command-line flags (the test's own reading of docs/CLI.md, not quatview's)."""
    flags = []
    for name, value in job.items():
        if name == "model":
            flags.insert(0, value)
        elif name == "output":
            flags += ["-o", value]
        elif value is True:
            flags.append("--" + name)
        elif isinstance(value, list):
            for item in value:
                flags += ["--" + name, str(item)]
        else:
            flags += ["--" + name, str(value)]
    return flags


def write_jobs(folder, lines):
    path = os.path.join(folder, "jobs.jsonl")
    with open(path, "w") as out:
        for line in lines:
            out.write((line if isinstance(line, str) else json.dumps(line)) + "\n")
    return path


def case_identical():
    """Several models, orientations, sizes and shading modes in one batch, each equal to its single render."""
    d = fresh("identical")
    m = lambda name: os.path.join(MODELS, name)
    jobs = [
        {"model": m("letter_f.glb"), "output": f"{d}/letter.png", "axis-angle": "0,1,0,30"},
        {"model": m("letter_f.glb"), "output": f"{d}/letter_back.png", "orientation": "0,0,1,0", "size": "96x64"},
        {"model": m("hierarchy_textured.gltf"), "output": f"{d}/textured.png", "axis-angle": ["0,1,0,30", "1,0,0,20"]},
        {"model": m("quatview_axes.gltf"), "output": f"{d}/axes_normals.png", "shading": "normals", "size": "80x80"},
        {"model": m("letter_f.glb"), "output": f"{d}/letter_ortho.png", "projection": "ortho", "exposure": 1.5, "point-size": 2},
        {"output": f"{d}/default_model.png", "shading": "unlit", "background": "1,1,1"},
        {"model": m("hierarchy_textured.gltf"), "output": f"{d}/coordinates.png", "shading": "coordinates"},
        {"model": m("letter_f.glb"), "output": f"{d}/silhouette.png", "shading": "silhouette", "size": "128x96"},
        {"model": m("letter_f.glb"), "output": f"{d}/letter_again.png", "axis-angle": "0,1,0,30"},
    ]
    jobs_file = write_jobs(d, jobs)
    result = run(["render", "--batch", jobs_file, "--size", "128x128"])
    check(result.returncode == 0, f"identical: exit {result.returncode}: {result.stderr}")
    printed = result.stdout.split()
    check(printed == [j["output"] for j in jobs], f"identical: stdout lists {printed}")
    for job in jobs:
        # The batch's --size is the default: a job's own replaces it (a flag of one value is given once).
        flags = ([] if "size" in job else ["--size", "128x128"]) + job_flags(job)
        single = job["output"] + ".single.png"
        flags[flags.index(job["output"])] = single
        code = run(["render"] + flags).returncode
        check(code == 0 and same_bytes(job["output"], single), f"identical: {job['output']} differs from {flags}")
        check(distinct_colours(job["output"]) > 2, f"identical: {job['output']} is blank")
    # The twin: a render a degree off is told apart by the same comparison.
    twin = f"{d}/letter_off.png"
    run(["render", m("letter_f.glb"), "--size", "128x128", "--axis-angle", "0,1,0,31", "-o", twin])
    check(not same_bytes(f"{d}/letter.png", twin), "identical twin: a different orientation compared equal")
    check(same_bytes(f"{d}/letter.png", f"{d}/letter_again.png"), "identical: the same job twice differs")


def case_defaults():
    """Command-line flags are defaults; a job's option replaces the default of that name, and its rotation
    flags replace the defaults' rotation flags instead of composing with them."""
    d = fresh("defaults")
    letter = os.path.join(MODELS, "letter_f.glb")
    jobs = [{"output": f"{d}/inherits.png"},
            {"output": f"{d}/own_size.png", "size": "64x48"},
            {"output": f"{d}/own_turn.png", "axis-angle": "1,0,0,40"},
            {"output": f"{d}/own_quaternion.png", "orientation": "0.9238795,0.3826834,0,0"},
            {"output": f"{d}/lenient.png", "strict": False}]
    result = run(["render", letter, "--batch", write_jobs(d, jobs), "--size", "100x80", "--axis-angle", "0,1,0,60",
                  "--shading", "normals"])
    check(result.returncode == 0, f"defaults: exit {result.returncode}: {result.stderr}")
    expected = {"inherits": ["--size", "100x80", "--axis-angle", "0,1,0,60"],
                "own_size": ["--size", "64x48", "--axis-angle", "0,1,0,60"],
                "own_turn": ["--size", "100x80", "--axis-angle", "1,0,0,40"],
                "own_quaternion": ["--size", "100x80", "--orientation", "0.9238795,0.3826834,0,0"],
                "lenient": ["--size", "100x80", "--axis-angle", "0,1,0,60"]}
    for name, flags in expected.items():
        single = f"{d}/{name}.single.png"
        run(["render", letter, "--shading", "normals"] + flags + ["-o", single])
        check(same_bytes(f"{d}/{name}.png", single), f"defaults: {name} differs from render {flags}")
    composed = f"{d}/composed.png"
    run(["render", letter, "--shading", "normals", "--size", "100x80", "--axis-angle", "0,1,0,60", "--axis-angle",
         "1,0,0,40", "-o", composed])
    check(not same_bytes(f"{d}/own_turn.png", composed), "defaults twin: the job's turn composed with the default's")
    composed = f"{d}/composed_quaternion.png"
    run(["render", letter, "--shading", "normals", "--size", "100x80", "--axis-angle", "0,1,0,60", "--orientation",
         "0.9238795,0.3826834,0,0", "-o", composed])
    check(not same_bytes(f"{d}/own_quaternion.png", composed), "defaults twin: the job's quaternion composed")


def case_bad_jobs():
    """Bad lines in the middle are reported by line number; the others are written; exit 2."""
    d = fresh("bad_jobs")
    letter = os.path.join(MODELS, "letter_f.glb")
    lines = [{"model": letter, "output": f"{d}/first.png"},
             "",
             "# a comment",
             "{\"model\": \"m.glb\", \"output\":",
             {"model": letter, "output": f"{d}/never1.png", "sise": "64x64"},
             {"model": f"{d}/missing.glb", "output": f"{d}/never2.png"},
             {"model": letter, "output": f"{d}/never3.png", "size": "0x10"},
             {"model": letter, "output": f"{d}/never4.png", "strict": "yes"},
             {"model": letter, "output": f"{d}/nofolder/never5.png"},
             "[1, 2]",
             "{\"output\": \"" + d + "/never6.png\", \"output\": \"" + d + "/never7.png\"}",
             "{\"output\": \"" + d + "/x.png\", \"pad\": \"" + "y" * 70000 + "\"}",
             {"model": letter, "output": f"{d}/last.png", "axis-angle": "0,1,0,90"}]
    result = run(["render", "--batch", write_jobs(d, lines), "--size", "64x64"])
    check(result.returncode == 2, f"bad jobs: exit {result.returncode}, expected 2")
    errors = result.stderr.splitlines()
    expected = {4: "not JSON", 5: "--sise: unknown option for render (did you mean --size?)", 6: "missing.glb",
                7: "--size: \"0x10\" is not WxH", 8: "/strict: is a switch", 9: "does not exist", 10: "a job is a JSON object",
                11: "/output: is given twice", 12: "longer than 65536 bytes"}
    check(len(errors) == len(expected), f"bad jobs: {len(errors)} stderr lines, expected {len(expected)}: {errors}")
    for line, text in expected.items():
        prefix = f"quatview: error: {d}/jobs.jsonl:{line}: "
        check(any(e.startswith(prefix) and text in e for e in errors), f"bad jobs: no '{prefix}...{text}' in {errors}")
    check(os.path.exists(f"{d}/first.png") and os.path.exists(f"{d}/last.png"), "bad jobs: the good jobs were not written")
    check(not any(n.startswith("never") or n == "x.png" for n in os.listdir(d)), f"bad jobs: wrote {os.listdir(d)}")
    single = f"{d}/last.single.png"
    run(["render", letter, "--size", "64x64", "--axis-angle", "0,1,0,90", "-o", single])
    check(same_bytes(f"{d}/last.png", single), "bad jobs: the job after the bad ones differs from its single render")
    check(result.stdout.split() == [f"{d}/first.png", f"{d}/last.png"], f"bad jobs: stdout {result.stdout!r}")
    # The twin: the same file with every line good exits 0.
    good = run(["render", "--batch", write_jobs(d, [lines[0], lines[-1]]), "--size", "64x64"])
    check(good.returncode == 0 and good.stderr == "", f"bad jobs twin: good jobs exit {good.returncode}: {good.stderr}")


def case_refused_outputs():
    """An output may not overwrite an input (of its job, of an earlier job, the jobs file) nor an earlier output."""
    d = fresh("refused")
    model = f"{d}/model.png"  # a .glb by content: a name an output could collide with
    shutil.copy(os.path.join(MODELS, "letter_f.glb"), model)
    before = open(model, "rb").read()
    lines = [{"model": model, "output": f"{d}/a.png"},
             {"model": model, "output": model},
             {"model": os.path.join(MODELS, "letter_f.glb"), "output": model},
             {"output": f"{d}/./a.png"},
             {"output": f"{d}/b.png", "model": f"{d}/a.png"},
             {"output": f"{d}/jobs.jsonl.png"}]
    jobs_file = write_jobs(d, lines)
    result = run(["render", "--batch", jobs_file, "--size", "64x64"])
    check(result.returncode == 2, f"refused: exit {result.returncode}")
    errors = result.stderr.splitlines()
    for line, text in {2: "same file as MODEL", 3: "the input MODEL of line 1; refusing to overwrite it",
                       4: "the output -o of line 1; refusing to overwrite it",
                       5: "the output -o of line 1; refusing to read it"}.items():
        check(any(f"jobs.jsonl:{line}: " in e and text in e for e in errors), f"refused: line {line} '{text}' in {errors}")
    check(open(model, "rb").read() == before, "refused: the model was overwritten")
    check(os.path.exists(f"{d}/jobs.jsonl.png") and len(errors) == 4, f"refused: the good last job: {errors}")
    # The jobs file itself is an input.
    own = run(["render", "--batch", jobs_file + "x", "--size", "64x64"])
    check(own.returncode == 2, "refused: a missing jobs file is not exit 2")
    shutil.copy(jobs_file, f"{d}/self.png")
    with open(f"{d}/self.png", "w") as out:
        out.write(json.dumps({"output": f"{d}/self.png"}) + "\n")
    selfish = run(["render", "--batch", f"{d}/self.png", "--size", "64x64"])
    check(selfish.returncode == 2 and "the jobs file; refusing to overwrite it" in selfish.stderr,
          f"refused: a job overwrote its own jobs file: {selfish.stderr}")


def case_stdin():
    """--batch - reads standard input; the output equals the file's."""
    d = fresh("stdin")
    letter = os.path.join(MODELS, "letter_f.glb")
    jobs = [{"model": letter, "output": f"{d}/s{k}.png", "axis-angle": f"0,1,0,{k * 36}"} for k in range(3)]
    result = run(["render", "--batch", "-", "--size", "64x64"], "\n".join(json.dumps(j) for j in jobs))
    check(result.returncode == 0, f"stdin: exit {result.returncode}: {result.stderr}")
    for k, job in enumerate(jobs):
        single = f"{d}/s{k}.single.png"
        run(["render", letter, "--size", "64x64", "--axis-angle", f"0,1,0,{k * 36}", "-o", single])
        check(same_bytes(job["output"], single), f"stdin: {job['output']} differs")
    bad = run(["render", "--batch", "-"], "{\"output\": 3}\n")
    check(bad.returncode == 2 and "<stdin>:1: " in bad.stderr, f"stdin: a bad line: {bad.returncode} {bad.stderr}")


def case_model_edited():
    """A model replaced between two jobs of one batch: the second job draws the new file."""
    d = fresh("edited")
    model = f"{d}/model.glb"
    shutil.copy(os.path.join(MODELS, "letter_f.glb"), model)
    process = subprocess.Popen([QUATVIEW, "render", "--batch", "-", "--size", "64x64"], stdin=subprocess.PIPE,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    process.stdin.write(json.dumps({"model": model, "output": f"{d}/before.png"}) + "\n")
    process.stdin.flush()
    check(process.stdout.readline().strip() == f"{d}/before.png", "edited: the first job's line")
    process.stdin.write(json.dumps({"model": model, "output": f"{d}/same.png"}) + "\n")
    process.stdin.flush()
    check(process.stdout.readline().strip() == f"{d}/same.png", "edited: the second job's line")
    shutil.copy(os.path.join(MODELS, "bench_100k.glb"), model + ".new")
    os.replace(model + ".new", model)
    process.stdin.write(json.dumps({"model": model, "output": f"{d}/after.png"}) + "\n")
    process.stdin.close()
    process.wait(timeout=120)
    check(process.returncode == 0, f"edited: exit {process.returncode}: {process.stderr.read()}")
    single = f"{d}/after.single.png"
    run(["render", model, "--size", "64x64", "-o", single])
    check(same_bytes(f"{d}/after.png", single), "edited: the job after the edit does not show the new model")
    check(same_bytes(f"{d}/before.png", f"{d}/same.png"), "edited: the unchanged model rendered differently")
    check(not same_bytes(f"{d}/before.png", f"{d}/after.png"), "edited twin: the old and new models look the same")


def case_write_failure():
    """A write that fails (a name too long for its temporary) fails its job only; exit 3 at the end."""
    d = fresh("write_failure")
    lines = [{"output": f"{d}/ok.png"}, {"output": f"{d}/{'n' * 250}.png"},
             {"output": f"{d}/turn_%02d.png", "turntable": 3}]
    result = run(["render", "--batch", write_jobs(d, lines), "--size", "32x32"])
    check(result.returncode == 3, f"write failure: exit {result.returncode}, expected 3")
    check(result.stderr.startswith(f"quatview: error: {d}/jobs.jsonl:2: ") and "cannot write: File name too long"
          in result.stderr and len(result.stderr.splitlines()) == 1, f"write failure: stderr {result.stderr!r}")
    printed = [line.split()[0] for line in result.stdout.splitlines()]
    check(printed == [f"{d}/ok.png"] + [f"{d}/turn_{k:02d}.png" for k in range(3)], f"write failure: stdout {printed}")
    check(all(os.path.exists(p) for p in printed), "write failure: the other jobs were not written")


def case_usage():
    """--batch takes no -o; a default that is bad fails before any job."""
    d = fresh("usage")
    jobs_file = write_jobs(d, [{"output": f"{d}/a.png"}])
    with_output = run(["render", "--batch", jobs_file, "-o", f"{d}/b.png"])
    check(with_output.returncode == 2 and "-o: is each job's own" in with_output.stderr, "usage: -o with --batch")
    bad_default = run(["render", "--batch", jobs_file, "--size", "0x0"])
    check(bad_default.returncode == 2 and not os.path.exists(f"{d}/a.png"), "usage: a bad default ran the jobs")


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}
for name in ARGS.cases or CASES:
    CASES[name]()
print("\n".join(failures) if failures else "all batch checks passed")
sys.exit(1 if failures else 0)
