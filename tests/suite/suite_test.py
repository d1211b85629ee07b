#!/usr/bin/env python3
"""quatview test SUITE: a suite of generated models passes against the baselines it wrote itself, the
same suite with one model turned by 1 degree fails exactly that case, missing and unreadable baselines,
shards, worker processes, a SIGKILL during --update, bad suites, verify and the progress lines.

usage: suite_test.py QUATVIEW MODELS_DIR OUT_DIR CASE...
Every check has a twin that must be told apart: the turned model, a zero verify allowance, a corrupt
baseline, a duplicate name.
"""
import argparse
import json
import os
import pty
import random
import shutil
import signal
import struct
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree
import zlib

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


def run(args, env=None, timeout=300):
    return subprocess.run([QUATVIEW] + args, capture_output=True, text=True, env=env or ENV, timeout=timeout)


def png_rgba(path):
    """(width, height, rows of RGBA8 bytes) of an 8-bit RGBA non-interlaced PNG (what quatview writes)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 6, path
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * 4, [], bytearray(width * 4)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b, c = prev[i], prev[i - 4] if i >= 4 else 0
            p = a + b - c
            paeth = a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else (b if abs(p - b) <= abs(p - c) else c)
            line[i] = (line[i] + [0, a, b, (a + b) // 2, paeth][kind]) & 0xFF
        rows.append(bytes(line))
        prev = line
    return width, height, rows


def distinct_colours(path):
    width, _, rows = png_rgba(path)
    return len({row[i:i + 4] for row in rows for i in range(0, width * 4, 4)})


def read(path):
    with open(path, "rb") as f:
        return f.read()


def fresh(name):
    folder = os.path.join(OUT, name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(os.path.join(folder, "models"))
    for model in ("letter_f.glb", "hierarchy_textured.gltf", "hierarchy_textured.bin", "checker.png",
                  "quatview_axes.gltf", "cameras.gltf"):
        shutil.copy(os.path.join(MODELS, model), os.path.join(folder, "models"))
    return folder


# The suite: paths relative to the suite file, 96x96, a verify case, defaults and their overrides.
CASES = [
    {"name": "letter_30", "model": "models/letter_f.glb", "axis-angle": "0,1,0,30"},
    {"name": "letter_back", "model": "models/letter_f.glb", "orientation": "0,0,1,0", "metric": "pixel"},
    {"name": "letter_ortho", "model": "models/letter_f.glb", "projection": "ortho", "axis-angle": ["0,1,0,20", "1,0,0,15"]},
    {"name": "textured", "model": "models/hierarchy_textured.gltf", "axis-angle": "1,1,0,40"},
    {"name": "axes_normals", "model": "models/quatview_axes.gltf", "shading": "normals"},
    {"name": "axes_verified", "model": "models/quatview_axes.gltf", "axis-angle": "0.3,1,0.2,50", "verify": 0.05},
    {"name": "cameras_unlit", "model": "models/cameras.gltf", "shading": "unlit", "size": "80x64"},
    {"name": "letter_silhouette", "model": "models/letter_f.glb", "shading": "silhouette", "axis-angle": "0,0,1,10"},
]
DEFAULTS = {"size": "96x96", "background": "0.2,0.2,0.25"}


def write_suite(folder, cases=None, defaults=None, name="suite.json"):
    path = os.path.join(folder, name)
    with open(path, "w") as out:
        json.dump({"defaults": DEFAULTS if defaults is None else defaults, "cases": CASES if cases is None else cases},
                  out, indent=1)
    return path


def results(path):
    with open(path) as f:
        return json.load(f)


def verdicts(document):
    return {c["name"]: c["verdict"] for c in document["cases"]}


def case_update_then_pass():
    """--update all writes every baseline (each byte-identical to `render --batch` of the same job), the
    next run passes; the same suite with one model turned 1 degree fails exactly that case."""
    d = fresh("update_then_pass")
    suite = write_suite(d)
    r = run(["test", suite, "--update", "all", "--json", f"{d}/first.json"])
    check(r.returncode == 0, f"--update all exits 0 (got {r.returncode}: {r.stderr})")
    updated = [line for line in r.stdout.splitlines() if line.startswith("updated ")]
    check(len(updated) == len(CASES), f"--update all names every baseline it wrote: {r.stdout!r}")
    check(all(v == "new" for v in verdicts(results(f"{d}/first.json")).values()), "the first run's cases are new")
    baselines = os.path.join(d, "suite.baselines")
    for c in CASES:
        path = os.path.join(baselines, c["name"] + ".png")
        check(os.path.exists(path) and distinct_colours(path) > 3, f"baseline {path} written and not blank")

    # The same jobs through render --batch (the working directory is the suite's: its relative paths).
    jobs = os.path.join(d, "jobs.jsonl")
    with open(jobs, "w") as out:
        for c in CASES:
            job = dict(DEFAULTS)
            job.update({k: v for k, v in c.items() if k not in ("name", "metric", "threshold", "verify")})
            job["output"] = os.path.join(d, "batch", c["name"] + ".png")
            out.write(json.dumps(job) + "\n")
    os.makedirs(os.path.join(d, "batch"))
    r = subprocess.run([QUATVIEW, "render", "--batch", jobs], capture_output=True, text=True, env=ENV, cwd=d)
    check(r.returncode == 0, f"render --batch of the suite's jobs: {r.stderr}")
    for c in CASES:
        same = read(os.path.join(baselines, c["name"] + ".png")) == read(os.path.join(d, "batch", c["name"] + ".png"))
        check(same, f"{c['name']}: the baseline is byte-identical to render --batch's image")

    r = run(["test", suite, "--json", f"{d}/second.json", "--report", f"{d}/report"])
    check(r.returncode == 0, f"the run after --update all passes (got {r.returncode}: {r.stderr})")
    second = results(f"{d}/second.json")
    check(set(verdicts(second).values()) == {"pass"}, f"every case passes: {verdicts(second)}")
    check(second["summary"]["cases"] == len(CASES) and second["summary"]["passed"] == len(CASES), "summary counts")
    check(read(f"{d}/report/results.json") == read(f"{d}/second.json"), "--report DIR/results.json is --json's document")
    verified = next(c for c in second["cases"] if c["name"] == "axes_verified")
    check("verify" in verified and verified["verify"]["measured_error_deg"] < 0.05,
          f"the verify case reports the measured error: {verified.get('verify')}")
    check(all("verify" not in c for c in second["cases"] if c["name"] != "axes_verified"), "verify only where asked")
    for c in second["cases"]:
        for kind in ("expected", "actual"):
            path = os.path.join(d, "report", c["images"][kind])
            check(os.path.exists(path), f"{c['name']}: {kind} image in the report")
        check(read(os.path.join(d, "report", c["images"]["actual"])) == read(os.path.join(baselines, c["name"] + ".png")),
              f"{c['name']}: the report's actual image is the baseline's bytes")

    # The twin: one model turned by one degree more.
    turned = [dict(c) for c in CASES]
    turned[0]["axis-angle"] = "0,1,0,31"
    write_suite(d, turned)
    r = run(["test", suite, "--json", f"{d}/turned.json", "--report", f"{d}/report_turned", "--junit", f"{d}/junit.xml"])
    check(r.returncode == 1, f"one case turned 1 degree: exit 1 (got {r.returncode}: {r.stderr})")
    turned_results = results(f"{d}/turned.json")
    failed = [c for c in turned_results["cases"] if c["verdict"] != "pass"]
    check([c["name"] for c in failed] == ["letter_30"], f"exactly the turned case fails: {verdicts(turned_results)}")
    if failed:
        check(failed[0]["verdict"] == "fail" and failed[0]["message"], f"its verdict and message: {failed[0]}")
        check("diff" in failed[0]["images"] and distinct_colours(os.path.join(d, "report_turned", failed[0]["images"]["diff"])) > 1,
              "the failed case has a diff image")
    check("letter_30" in r.stderr, "the failed case is named on stderr")
    junit = ElementTree.parse(f"{d}/junit.xml").getroot()
    junit_failed = [case.get("name") for case in junit.iter("testcase") if case.find("failure") is not None]
    check(junit_failed == ["letter_30"], f"the JUnit XML has one failure naming the case: {junit_failed}")

    # The other twin: verify allowed 0 degrees fails that case only (the read-back error is never exactly 0).
    strict = [dict(c) for c in CASES]
    strict[5]["verify"] = 0
    write_suite(d, strict)
    r = run(["test", suite, "--json", f"{d}/strict.json"])
    check(r.returncode == 1, f"verify 0 fails (got {r.returncode})")
    check([n for n, v in verdicts(results(f"{d}/strict.json")).items() if v != "pass"] == ["axes_verified"],
          f"exactly the verify case fails: {verdicts(results(f'{d}/strict.json'))}")


def case_baselines():
    """A missing baseline is new (exit 1, the render kept); an unreadable one fails that case as an error
    and the others run; --update new writes only the new one, --update failed the unreadable one."""
    d = fresh("baselines")
    suite = write_suite(d)
    baselines = os.path.join(d, "suite.baselines")
    check(run(["test", suite, "--update", "all", "--quiet"]).returncode == 0, "baselines written")
    os.remove(os.path.join(baselines, "textured.png"))
    with open(os.path.join(baselines, "letter_back.png"), "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\nnot really")
    kept = {c["name"]: read(os.path.join(baselines, c["name"] + ".png")) for c in CASES
            if c["name"] not in ("textured", "letter_back")}
    r = run(["test", suite, "--json", f"{d}/run.json", "--report", f"{d}/report"])
    check(r.returncode == 1, f"new and unreadable: exit 1 (got {r.returncode}: {r.stderr})")
    v = verdicts(results(f"{d}/run.json"))
    check(v["textured"] == "new" and v["letter_back"] == "error", f"new and error: {v}")
    check(sum(1 for x in v.values() if x == "pass") == len(CASES) - 2, f"the others pass: {v}")
    textured = next(c for c in results(f"{d}/run.json")["cases"] if c["name"] == "textured")
    check("expected" not in textured["images"] and os.path.exists(os.path.join(d, "report", textured["images"]["actual"])),
          f"a new case has its render in the report and no expected image: {textured['images']}")
    corrupt = next(c for c in results(f"{d}/run.json")["cases"] if c["name"] == "letter_back")
    check("letter_back.png" in corrupt["message"] and "\n" not in corrupt["message"], f"the error says why: {corrupt}")

    r = run(["test", suite, "--update", "new"])
    check(r.returncode == 1, f"--update new leaves the unreadable case failing (got {r.returncode})")
    check([line for line in r.stdout.splitlines() if line.startswith("updated ")] ==
          [f"updated {os.path.join(baselines, 'textured.png')} (new)"], f"--update new writes the new one only: {r.stdout!r}")
    r = run(["test", suite, "--update", "failed"])
    check(r.returncode == 0, f"--update failed mends the unreadable one (got {r.returncode}: {r.stderr})")
    check("letter_back.png (unreadable)" in r.stdout and r.stdout.count("updated ") == 1, f"what it changed: {r.stdout!r}")
    r = run(["test", suite, "--update", "all"])
    check(r.returncode == 0 and "updated " not in r.stdout, f"--update all changes no baseline of the same bytes: {r.stdout!r}")
    for name, data in kept.items():
        check(read(os.path.join(baselines, name + ".png")) == data, f"{name}: baseline untouched")


def case_shards():
    """--shard 1/3..3/3 run every case exactly once together; a case keeps its shard when cases are added;
    GitLab's CI_NODE_INDEX/CI_NODE_TOTAL are the default."""
    d = fresh("shards")
    many = [dict(CASES[i % len(CASES)], name=f"case_{i:02d}") for i in range(24)]
    suite = write_suite(d, many)
    seen = {}
    for k in (1, 2, 3):
        r = run(["test", suite, "--shard", f"{k}/3", "--json", f"{d}/shard{k}.json", "--quiet"])
        check(r.returncode == 1, f"shard {k}/3 (no baselines): exit 1, got {r.returncode}: {r.stderr}")
        doc = results(f"{d}/shard{k}.json")
        check(doc["shard"] == {"index": k, "total": 3}, f"the document says which shard: {doc['shard']}")
        for c in doc["cases"]:
            seen.setdefault(c["name"], []).append(k)
        check(2 <= len(doc["cases"]) <= 14, f"shard {k}/3 has a fair share: {len(doc['cases'])} of 24")
    check(sorted(seen) == sorted(c["name"] for c in many), "the shards together ran every case")
    check(all(len(ks) == 1 for ks in seen.values()), f"each case exactly once: {seen}")
    # Added cases move no case of before to another shard.
    write_suite(d, many + [dict(CASES[0], name=f"added_{i}") for i in range(6)])
    r = run(["test", suite, "--json", f"{d}/env.json", "--quiet"], env=dict(ENV, CI_NODE_INDEX="2", CI_NODE_TOTAL="3"))
    doc = results(f"{d}/env.json")
    check(doc["shard"] == {"index": 2, "total": 3}, f"CI_NODE_INDEX/CI_NODE_TOTAL set the shard: {doc['shard']}")
    check(all(seen[c["name"]] == [2] for c in doc["cases"] if c["name"] in seen), "old cases keep their shard")
    check({n for n, ks in seen.items() if ks == [2]} <= {c["name"] for c in doc["cases"]}, "shard 2 keeps all its cases")
    r = run(["test", suite, "--quiet"], env=dict(ENV, CI_NODE_INDEX="4", CI_NODE_TOTAL="3"))
    check(r.returncode == 2 and "CI_NODE_INDEX" in r.stderr, f"a bad CI_NODE_INDEX is exit 2: {r.stderr}")


def case_jobs():
    """--jobs 2: the same verdicts and the same bytes as --jobs 1."""
    d = fresh("jobs")
    many = [dict(CASES[i % len(CASES)], name=f"case_{i:02d}") for i in range(12)]
    suite = write_suite(d, many)
    check(run(["test", suite, "--update", "all", "--quiet"]).returncode == 0, "baselines written")
    turned = [dict(c) for c in many]
    turned[3]["axis-angle"] = "1,1,0,41"  # one failure, so failures travel through the workers too
    write_suite(d, turned)
    one = run(["test", suite, "--jobs", "1", "--json", f"{d}/one.json", "--report", f"{d}/one"])
    two = run(["test", suite, "--jobs", "2", "--json", f"{d}/two.json", "--report", f"{d}/two"])
    check(one.returncode == 1 and two.returncode == 1, f"exit 1 both: {one.returncode} {two.returncode} {two.stderr}")
    a, b = results(f"{d}/one.json"), results(f"{d}/two.json")
    strip = lambda doc: [{k: v for k, v in c.items() if k != "seconds"} for c in doc["cases"]]
    check(strip(a) == strip(b), "--jobs 2 gives the same document as --jobs 1 (seconds aside)")
    check([c["name"] for c in a["cases"]] == [c["name"] for c in many], "cases in suite order")
    for c in a["cases"]:
        for kind, path in c["images"].items():
            check(read(os.path.join(d, "one", path)) == read(os.path.join(d, "two", c["images"][kind])),
                  f"{c['name']}: {kind} image bytes equal")


def case_killed_update():
    """SIGKILL during --update all: every baseline is the old file or the new one, complete."""
    d = fresh("killed")
    many = [dict(CASES[i % len(CASES)], name=f"case_{i:02d}") for i in range(16)]
    suite = write_suite(d, many)
    baselines = os.path.join(d, "suite.baselines")
    check(run(["test", suite, "--update", "all", "--quiet"]).returncode == 0, "old baselines written")
    old = {c["name"]: read(os.path.join(baselines, c["name"] + ".png")) for c in many}
    turned = [dict(c, **{"exposure": 0.5}) for c in many]  # every image changes
    write_suite(d, turned)
    rng = random.Random(7)
    killed_between = 0
    for attempt in range(4):
        proc = subprocess.Popen([QUATVIEW, "test", suite, "--update", "all"], stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, env=ENV)
        first = proc.stdout.readline()  # the first baseline is written: the run is in the middle of updating
        time.sleep(rng.uniform(0, 0.05) * attempt)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        proc.stdout.close()
        states = []
        for c in many:
            data = read(os.path.join(baselines, c["name"] + ".png"))
            if data == old[c["name"]]:
                states.append("old")
                continue
            states.append("new")
            width, height, _ = png_rgba(os.path.join(baselines, c["name"] + ".png"))  # complete: decodes whole
            check((width, height) in ((96, 96), (80, 64)), f"{c['name']}: a complete new baseline")
        check(first.startswith(b"updated "), f"attempt {attempt}: killed after an update: {first!r}")
        killed_between += "old" in states and "new" in states
        for c in many:  # back to the old baselines for the next attempt
            with open(os.path.join(baselines, c["name"] + ".png"), "wb") as out:
                out.write(old[c["name"]])
    check(killed_between > 0, "at least one kill fell between two updates (some old, some new)")
    r = run(["test", suite, "--update", "all", "--quiet"])
    check(r.returncode == 0, f"a run after the kills completes the update (got {r.returncode})")
    r = run(["test", suite, "--quiet"])
    check(r.returncode == 0, "and then passes")


def case_bad_suites():
    """A bad suite is exit 2 with one line naming the file and the case's JSON pointer; nothing renders."""
    d = fresh("bad")
    bad = [
        ([CASES[0], CASES[1], CASES[2], dict(CASES[3], name="letter_30")], None,
         'suite.json: /cases/3/name: duplicate name "letter_30"'),
        ([CASES[0], dict(CASES[1], name="Letter_30")], None, "suite.json: /cases/1/name: duplicate name"),
        ([dict(CASES[0], name="../escape")], None, "suite.json: /cases/0/name: \"../escape\" is not a file-name safe name"),
        ([{"model": "models/letter_f.glb"}], None, "suite.json: /cases/0/name: every case needs a name"),
        ([CASES[0], dict(CASES[1], size="0x10")], None, "suite.json: /cases/1/size:"),
        ([CASES[0]], {"size": "big"}, "suite.json: /defaults/size:"),
        ([dict(CASES[0], output="x.png")], None, "suite.json: /cases/0/output:"),
        ([dict(CASES[0], frames=4)], None, "suite.json: /cases/0/frames:"),
        ([dict(CASES[0], turntable=4, verify=0.1)], None, "suite.json: /cases/0/verify:"),
        ([dict(CASES[0], depth="d.pfm")], None, "suite.json: /cases/0/depth:"),
        ([dict(CASES[0], metric="psnr")], None, "suite.json: /cases/0/metric: must be one of"),
        ([dict(CASES[0], threshold="high")], None, "suite.json: /cases/0/threshold:"),
        ([dict(CASES[0], shadng="lit")], None, "suite.json: /cases/0/shadng: unknown option"),
        ([dict(CASES[0], verify=0.1, animation=0)], None, "suite.json: /cases/0/verify:"),
        ([CASES[0], "box"], None, "suite.json: /cases/1: a case is a JSON object"),
    ]
    for cases, defaults, expected in bad:
        suite = write_suite(d, cases, defaults)
        r = subprocess.run([QUATVIEW, "test", "suite.json"], capture_output=True, text=True, env=ENV, cwd=d)
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 2, f"{expected}: exit 2 (got {r.returncode}: {r.stderr})")
        check(len(lines) == 1 and lines[0].startswith("quatview: error: " + expected),
              f"one line naming the file and the case: expected {expected!r}, got {r.stderr!r}")
    check(not os.path.exists(os.path.join(d, "suite.baselines")), "a bad suite writes nothing")
    # JSON Lines: the line's number; plain arrays; not JSON.
    with open(os.path.join(d, "suite.jsonl"), "w") as out:
        out.write(json.dumps(CASES[0]) + "\n# a comment\n\n" + json.dumps(dict(CASES[1], name="letter_30")) + "\n")
    r = subprocess.run([QUATVIEW, "test", "suite.jsonl"], capture_output=True, text=True, env=ENV, cwd=d)
    check(r.returncode == 2 and r.stderr.startswith('quatview: error: suite.jsonl:4: /name: duplicate name "letter_30"'),
          f"JSON Lines name the line: {r.stderr!r}")
    with open(os.path.join(d, "deep.jsonl"), "w") as out:
        out.write('{"name": "deep", "extra": ' + "[" * 100 + "]" * 100 + "}\n")
    r = subprocess.run([QUATVIEW, "test", "deep.jsonl"], capture_output=True, text=True, env=ENV, cwd=d)
    check(r.returncode == 2 and r.stderr.startswith("quatview: error: deep.jsonl:1: JSON nested deeper than 64"),
          f"JSON Lines nesting is bounded: {r.stderr!r}")
    with open(os.path.join(d, "deep.json"), "w") as out:
        out.write('{"cases": [{"name": "deep", "extra": ' + "[" * 100 + "]" * 100 + "}]}")
    r = subprocess.run([QUATVIEW, "test", "deep.json"], capture_output=True, text=True, env=ENV, cwd=d)
    check(r.returncode == 2 and "deep.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1,
          f"JSON nesting is bounded: {r.stderr!r}")
    with open(os.path.join(d, "array.json"), "w") as out:
        json.dump([CASES[0], dict(CASES[1], name="bad name")], out)
    r = subprocess.run([QUATVIEW, "test", "array.json"], capture_output=True, text=True, env=ENV, cwd=d)
    check(r.returncode == 2 and r.stderr.startswith("quatview: error: array.json: /1/name:"), f"a plain array: {r.stderr!r}")
    with open(os.path.join(d, "broken.json"), "w") as out:
        out.write('{"cases": [{"name": "a"')
    r = run(["test", os.path.join(d, "broken.json")])
    check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, f"not JSON: exit 2, one line: {r.stderr!r}")
    # An output that is an input: refused before anything renders.
    suite = write_suite(d, [CASES[0]])
    r = run(["test", suite, "--json", suite])
    check(r.returncode == 2 and "refusing to overwrite" in r.stderr, f"--json over the suite: {r.stderr!r}")
    # A model that does not load is that case's error (exit 1), not a bad suite.
    suite = write_suite(d, [CASES[0], dict(CASES[1], model="models/missing.glb")])
    r = run(["test", suite, "--update", "all", "--json", f"{d}/missing.json"])
    check(r.returncode == 1, f"a missing model: exit 1 (got {r.returncode}: {r.stderr})")
    v = verdicts(results(f"{d}/missing.json"))
    check(v == {"letter_30": "new", "letter_back": "error"}, f"the missing model's case is an error: {v}")


def case_progress():
    """Not a terminal: one plain line per case; a terminal: one updating line; --quiet: nothing."""
    d = fresh("progress")
    suite = write_suite(d)
    run(["test", suite, "--update", "all", "--quiet"])
    r = run(["test", suite])
    lines = [line for line in r.stderr.splitlines() if line.startswith("quatview: [")]
    check(len(lines) == len(CASES) and all(" pass " in line for line in lines), f"a line per case: {r.stderr!r}")
    check("\r" not in r.stderr, "no carriage returns in a log")
    check(run(["test", suite, "--quiet"]).stderr == "", "--quiet: nothing on stderr")
    pid, fd = pty.fork()
    if pid == 0:
        os.execve(QUATVIEW, [QUATVIEW, "test", suite], ENV)
    shown = b""
    while True:
        try:
            chunk = os.read(fd, 4096)
        except OSError:
            break
        if not chunk:
            break
        shown += chunk
    _, status = os.waitpid(pid, 0)
    text = shown.decode(errors="replace")
    check(os.WEXITSTATUS(status) == 0, f"on a terminal: exit 0 ({text!r})")
    check(f"{len(CASES)}/{len(CASES)} cases, 0 failed" in text and "cases/s" in text and "s left" in text,
          f"on a terminal: the updating line: {text!r}")
    check("quatview: [" not in text, "on a terminal passing cases have no line of their own")


CASES_BY_NAME = {"update_then_pass": case_update_then_pass, "baselines": case_baselines, "shards": case_shards,
                 "jobs": case_jobs, "killed_update": case_killed_update, "bad_suites": case_bad_suites,
                 "progress": case_progress}

if __name__ == "__main__":
    for name in ARGS.cases:
        CASES_BY_NAME[name]()
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("ok")
