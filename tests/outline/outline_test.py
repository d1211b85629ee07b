"""The scene outline from the command line (issue 23, items 1 and 12), on the generated model of
outline_model.py (its docstring gives the tree):

  hide       `render --hide N|NAME` (repeatable: a leaf, a subtree, the skinned mesh, the instanced node,
             the animated node while it turns) equals, byte for byte, the same file with those nodes'
             primitives written as zero-area triangles over the same vertices (the same framing, nothing
             drawn); the twin: each differs from the render without --hide
  isolate    `render --isolate N` equals the file with every node outside N's subtree degenerate, and
             with --hide inside it too; the twin: it differs from the whole model
  frame      `render --frame-node N --isolate N` equals the file with every mesh outside N's subtree
             removed (so the framing is that part's alone); the twin: without --frame-node it differs
  batch      a batch job's "hide" (a list) and "isolate" keys give the single render's bytes
  verify     `verify --hide` and `--isolate` measure the orientation of what is drawn (within 0.05 deg)
  unknown    an unknown node, a node of no scene drawn, an empty value, a part with no mesh to frame:
             exit 2 with one line naming the file, the flag and the nodes the file has

    python3 outline_test.py QUATVIEW WORKDIR CASE
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from outline_model import NAMES, PARENTS, model  # noqa: E402

LOOK = ["--size", "200x150", "--axis-angle", "1,-1.2,0,40"]


class Failure(Exception):
    pass


def run(quatview, *args, expect=0):
    p = subprocess.run([quatview, *map(str, args)], capture_output=True, text=True, timeout=300)
    if p.returncode != expect:
        raise Failure(f"{' '.join(map(str, args))}: exit {p.returncode} (expected {expect}): {p.stderr.strip()}")
    return p


def write(work, name, **kwargs):
    path = work / name
    path.write_text(model(**kwargs))
    return path


def render(quatview, model_path, out, *flags):
    run(quatview, "render", model_path, "-o", out, *LOOK, *flags)
    return Path(out).read_bytes()


def flag_keys(flags):
    """Command-line flags as a batch job's keys ("--hide a --hide b" -> {"hide": ["a", "b"]})."""
    job = {}
    for name, value in zip(flags[0::2], flags[1::2]):
        key = name[2:]
        if key == "hide":
            job.setdefault(key, []).append(value)
        else:
            job[key] = value
    return job


def batch_renders(quatview, work, stem, jobs):
    """Draws (model, flags) jobs in one `render --batch` (one context: the case stays fast; outline.batch
    proves a job is the single render), returning each image's bytes."""
    lines, outs = [], []
    for k, (model_path, flags) in enumerate(jobs):
        out = work / f"{stem}_{k}.png"
        outs.append(out)
        lines.append(json.dumps({"model": str(model_path), "output": str(out), "size": LOOK[1],
                                 LOOK[2][2:]: LOOK[3], **flag_keys(flags)}))
    listing = work / f"{stem}.jsonl"
    listing.write_text("\n".join(lines) + "\n")
    run(quatview, "render", "--batch", listing, "--quiet")
    return [out.read_bytes() for out in outs]


def subtree(node):
    inside = {node}
    changed = True
    while changed:
        changed = False
        for n, p in enumerate(PARENTS):
            if p in inside and n not in inside:
                inside.add(n)
                changed = True
    return inside


MESH_NODES = [0, 3, 4, 5, 8, 9]


def hide(quatview, work):
    full = write(work, "outline.gltf")
    cases = [  # (flags, the nodes drawn as nothing, extra flags for both)
        (["--hide", "4"], {4}, []),
        (["--hide", "wheels"], {3, 4}, []),
        (["--hide", "arm", "--hide", "9"], {8, 9}, []),
        (["--hide", "lamp", "--hide", "lamp"], {5}, []),
        (["--hide", "0"], {0, 3, 4, 5}, []),
        (["--hide", "wheel_l"], {3}, ["--animation", "0", "--time", "0.5"]),
        (["--hide", "wheel_r"], {4}, ["--animation", "spin", "--time", "0.5"]),
    ]
    jobs = []
    for k, (flags, gone, extra) in enumerate(cases):
        reference = write(work, f"hidden_{k}.gltf", degenerate=tuple(sorted(gone)))
        jobs += [(reference, extra), (full, flags + extra), (full, extra)]
    images = batch_renders(quatview, work, "hidden", jobs)
    # A single render too: the command line's own path.
    flags, gone, extra = cases[1]
    if render(quatview, full, work / "hidden_single.png", *flags) != images[3 * 1 + 1]:
        raise Failure(f"render {' '.join(flags)} differs from the batch job with the same flags")
    for k, (flags, gone, extra) in enumerate(cases):
        expected, got, whole = images[3 * k:3 * k + 3]
        if got != expected:
            raise Failure(f"render {' '.join(flags + extra)} differs from the file with nodes {sorted(gone)} drawn as nothing")
        if got == whole:
            raise Failure(f"render {' '.join(flags + extra)} is the picture without --hide (the twin)")
    return f"{len(cases)} --hide cases equal their degenerate files byte for byte and differ from the whole model"


def isolate(quatview, work):
    full = write(work, "outline.gltf")
    cases = [(["--isolate", "1"], 1, set()), (["--isolate", "body", "--hide", "lamp"], 0, {5}),
             (["--isolate", "8"], 8, set()), (["--isolate", "crowd"], 9, set())]
    jobs = [(full, [])]
    for k, (flags, node, hidden) in enumerate(cases):
        gone = {n for n in MESH_NODES if n not in subtree(node)} | hidden
        jobs += [(write(work, f"isolated_{k}.gltf", degenerate=tuple(sorted(gone))), []), (full, flags)]
    images = batch_renders(quatview, work, "isolated", jobs)
    whole = images[0]
    for k, (flags, node, hidden) in enumerate(cases):
        expected, got = images[1 + 2 * k:3 + 2 * k]
        if got != expected:
            raise Failure(f"render {' '.join(flags)} differs from the file with everything outside node {node} drawn as nothing")
        if got == whole:
            raise Failure(f"render {' '.join(flags)} is the whole model's picture (the twin)")
    return f"{len(cases)} --isolate cases equal their degenerate files byte for byte"


def frame(quatview, work):
    full = write(work, "outline.gltf")
    nodes = [1, 8, 5]
    jobs = []
    for k, node in enumerate(nodes):
        reference = write(work, f"framed_{k}.gltf", removed=tuple(n for n in MESH_NODES if n not in subtree(node)))
        flags = ["--isolate", str(node)]
        jobs += [(reference, []), (full, flags + ["--frame-node", NAMES[node]]), (full, flags)]
    images = batch_renders(quatview, work, "framed", jobs)
    for k, node in enumerate(nodes):
        expected, got, fitted = images[3 * k:3 * k + 3]
        if got != expected:
            raise Failure(f"--frame-node {node} --isolate {node} differs from the file with only that part's meshes")
        if got == fitted:
            raise Failure(f"--frame-node {node} draws what --isolate alone draws (the twin)")
    return f"{len(nodes)} --frame-node cases frame their part as the file holding only that part"


def batch(quatview, work):
    full = write(work, "outline.gltf")
    single = render(quatview, full, work / "single.png", "--hide", "wheels", "--hide", "8", "--isolate", "0")
    jobs = work / "jobs.jsonl"
    jobs.write_text("\n".join(json.dumps(job) for job in [
        {"model": str(full), "output": str(work / "job.png"), "size": "200x150", "axis-angle": "1,-1.2,0,40",
         "hide": ["wheels", "8"], "isolate": "0"},
        {"model": str(full), "output": str(work / "job_whole.png"), "size": "200x150", "axis-angle": "1,-1.2,0,40"},
    ]) + "\n")
    run(quatview, "render", "--batch", jobs, "--quiet")
    if (work / "job.png").read_bytes() != single:
        raise Failure("the batch job's hide and isolate differ from the single render's")
    if (work / "job_whole.png").read_bytes() != render(quatview, full, work / "single_whole.png"):
        raise Failure("the batch's next job (no hide) differs from the single render: the hiding leaked")
    if (work / "job_whole.png").read_bytes() == single:
        raise Failure("the job without hide draws the hidden picture (the twin)")
    return "a batch job's \"hide\" list and \"isolate\" draw the single render's bytes, and the next job all"


def verify(quatview, work):
    full = write(work, "outline.gltf")

    def measured(*flags):
        p = run(quatview, "verify", full, "--axis-angle", "0.3,1,0.2,40", "--json", *flags)  # exit 1 above 0.05 deg
        return json.loads(p.stdout)

    whole = measured()["pixels"]
    for flags in (["--hide", "wheels", "--hide", "arm"], ["--isolate", "body"]):
        pixels = measured(*flags)["pixels"]
        if not 0 < pixels < whole:  # the twin: the parts hidden are not measured
            raise Failure(f"verify {' '.join(flags)} measured {pixels} pixels, the whole model {whole}")
    return "verify measures the orientation (within 0.05 deg) of what is drawn with parts hidden or isolated"


def unknown(quatview, work):
    full = write(work, "outline.gltf")
    out = work / "never.png"
    cases = [
        (["--hide", "nosuch"], ["--hide", "no node \"nosuch\"", "11:", "0 (body)", "10 (spare)"]),
        (["--isolate", "11"], ["--isolate", "no node \"11\""]),
        (["--hide", "spare"], ["--hide", "node 10", "not in the scene drawn"]),
        (["--frame-node", "rig"], ["--frame-node", "node 2", "no mesh"]),
        (["--hide", ""], ["--hide"]),
    ]
    for flags, words in cases:
        p = run(quatview, "render", full, "-o", out, *flags, expect=2)
        lines = p.stderr.strip().splitlines()
        if len(lines) != 1 or not lines[0].startswith("quatview: error: "):
            raise Failure(f"render {' '.join(flags)}: not one error line: {p.stderr!r}")
        for w in words:
            if w not in lines[0]:
                raise Failure(f"render {' '.join(flags)}: {lines[0]!r} does not say {w!r}")
        if flags[1] and str(full) not in lines[0]:
            raise Failure(f"render {' '.join(flags)}: {lines[0]!r} does not name the file")
    if out.exists():
        raise Failure("a refused render wrote its output")
    p = run(quatview, "verify", full, "--axis-angle", "0,1,0,10", "--hide", "nosuch", expect=2)
    if "--hide" not in p.stderr:
        raise Failure(f"verify --hide nosuch: {p.stderr!r}")
    p = run(quatview, "verify", full, "--axis-angle", "0,1,0,10", "--frame-node", "0", expect=2)
    return f"{len(cases) + 2} refusals, each one line naming the file, the flag and the nodes"


CASES = {f.__name__: f for f in (hide, isolate, frame, batch, verify, unknown)}

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("work", type=Path, help="the folder to write into (the case's folder below it)")
    parser.add_argument("case", choices=CASES)
    args = parser.parse_args()
    quatview, work, case = args.quatview, args.work / args.case, args.case
    work.mkdir(parents=True, exist_ok=True)
    try:
        print(f"ok: {CASES[case](quatview, work)}")
    except Failure as e:
        print(f"FAIL: {e}")
        sys.exit(1)
