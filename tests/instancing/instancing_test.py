"""EXT_mesh_gpu_instancing (issue 21, items 5 and 10), on the generated boxes (instancing_model.py):

  nodes      27 instances (rotations, non-uniform scales, one mirrored) render byte for byte as the same
             file written as 27 child nodes with the same numbers, lit, in the normals and silhouette
             views, with ROTATION stored as normalised shorts, and through the file's camera; the twin
             (each rotation read w, x, y, z) must differ
  info       `info --json` counts the instances, and the vertices and triangles of every instance; the
             extension is listed as drawn, and loading warns of nothing
  budget     a million instances of a cube are refused by the triangles budget before anything is read:
             exit 2, one line naming the file, the primitive, the node and its instances; with the
             triangles budget raised, the vertices and draw-calls budgets count every instance too
             (below them refuses naming the instances; at them, the file loads)
  verify     `verify` recovers the orientation of the instanced file
  hostile    the pre-pass refuses a wrong format, unequal counts and a bad index (exit 2, one line naming
             the place) and warns of a custom attribute without "_"

    python3 instancing_test.py QUATVIEW WORKDIR CASE
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from instancing_model import cube_field, model  # noqa: E402


class Failure(Exception):
    pass


def run(quatview, *args, expect=0):
    p = subprocess.run([quatview, *map(str, args)], capture_output=True, text=True, timeout=600)
    if p.returncode != expect:
        raise Failure(f"{' '.join(map(str, args))}: exit {p.returncode} (expected {expect}): {p.stderr.strip()}")
    return p


def render(quatview, path, out, *flags):
    run(quatview, "render", path, "-o", out, "--size", "200x150", "--axis-angle", "1,1,0,25", *flags)
    return Path(out).read_bytes()


def nodes(quatview, work):
    instanced, separate, twin = work / "instanced.gltf", work / "nodes.gltf", work / "twin.gltf"
    instanced.write_text(model())
    separate.write_text(model(nodes=True))
    twin.write_text(model(wxyz=True))
    cameras = (work / "instanced_camera.gltf", work / "nodes_camera.gltf")
    cameras[0].write_text(model(camera=True))
    cameras[1].write_text(model(nodes=True, camera=True))
    checked = 0
    for flags in ([], ["--shading", "normals"], ["--shading", "silhouette"]):
        tag = "_".join(flags).replace("-", "") or "lit"
        a = render(quatview, instanced, work / f"instanced_{tag}.png", *flags)
        b = render(quatview, separate, work / f"nodes_{tag}.png", *flags)
        if a != b:
            raise Failure(f"the instanced file ({tag}) differs from the same file as 27 nodes")
        if tag == "lit" and render(quatview, twin, work / "twin.png", *flags) == a:
            raise Failure("the twin (rotations read w, x, y, z) draws the same picture: the comparison cannot fail")
        checked += 1
    shorts = (work / "instanced_short.gltf", work / "nodes_short.gltf")
    shorts[0].write_text(model(short_rotations=True))
    shorts[1].write_text(model(nodes=True, short_rotations=True))
    if render(quatview, shorts[0], work / "instanced_short.png") != render(quatview, shorts[1], work / "nodes_short.png"):
        raise Failure("rotations stored as normalised shorts differ from nodes with their float values")
    a = render(quatview, cameras[0], work / "instanced_camera.png", "--camera", "0")
    b = render(quatview, cameras[1], work / "nodes_camera.png", "--camera", "0")
    if a != b:
        raise Failure("through the file's camera the instanced file differs from the nodes")
    return (f"27 instances equal 27 nodes byte for byte in {checked} shadings, with normalised-short rotations and "
            "through the file camera; the twin differs")


def info(quatview, work):
    path = work / "instanced.gltf"
    path.write_text(model())
    p = run(quatview, "info", path, "--json")
    if p.stderr.strip():
        raise Failure(f"loading warned: {p.stderr.strip()}")
    doc = json.loads(p.stdout)
    separate = work / "nodes.gltf"
    separate.write_text(model(nodes=True))
    reference = json.loads(run(quatview, "info", separate, "--json").stdout)
    if doc["instances"] != 27 or reference["instances"] != 0:
        raise Failure(f"instances: {doc['instances']} and {reference['instances']}, expected 27 and 0")
    for key in ("vertices", "triangles"):
        if doc[key] != reference[key] or doc[key] == 0:
            raise Failure(f"{key}: {doc[key]} instanced, {reference[key]} as nodes")
    extensions = {e["name"]: e for e in doc["extensions"]}
    if not extensions["EXT_mesh_gpu_instancing"]["drawn"]:
        raise Failure("EXT_mesh_gpu_instancing is not listed as drawn")
    if "instances: 27" not in run(quatview, "info", path).stdout:
        raise Failure("the text form does not count the instances")
    return f"info counts 27 instances, {doc['triangles']} triangles, as the 27-node file does"


def budget(quatview, work):
    text, data = cube_field(1_000_000)
    path = work / "million.gltf"
    (work / "million.bin").write_bytes(data)
    doc = json.loads(text)
    doc["buffers"][0]["uri"] = "million.bin"
    path.write_text(json.dumps(doc))
    p = run(quatview, "render", path, "-o", work / "million.png", expect=2)
    lines = p.stderr.strip().splitlines()
    want = ["million.gltf", "meshes[0].primitives[0]", "nodes[0]", "1000000 instances", "--limit triangles"]
    if len(lines) != 1 or not all(w in lines[0] for w in want):
        raise Failure(f"the refusal does not name the file, the place and the budget: {p.stderr!r}")
    if (work / "million.png").exists():
        raise Failure("a refused render wrote its output")
    # Through the triangles budget, the vertices and draw-calls budgets count the instances as well.
    # 8 vertices x 1,000,000 instances drawn: 7,999,999 refuses at the instances (9,000,000 leaves room for
    # the mesh itself, read and given flat normals).
    p = run(quatview, "info", path, "--limit", "triangles=12000000", "--limit", "vertices=7999999",
            "--limit", "draw-calls=2000000", expect=2)
    if "--limit vertices" not in p.stderr or "1000000 instances" not in p.stderr:
        raise Failure(f"the vertices budget does not count instances: {p.stderr!r}")
    p = run(quatview, "info", path, "--limit", "triangles=12000000", "--limit", "vertices=9000000", expect=2)
    if "--limit draw-calls" not in p.stderr:
        raise Failure(f"the draw-calls budget does not count instances: {p.stderr!r}")
    doc = json.loads(run(quatview, "info", path, "--json", "--limit", "triangles=12000000", "--limit",
                         "vertices=9000000", "--limit", "draw-calls=1000000").stdout)
    if doc["instances"] != 1_000_000 or doc["triangles"] != 12_000_000:
        raise Failure(f"info counts {doc['instances']} instances and {doc['triangles']} triangles")
    return ("a million instanced cubes are refused by the triangles budget, then the vertices and draw-calls "
            "budgets, before anything is drawn")


def verify(quatview, work):
    path = work / "instanced.gltf"
    path.write_text(model())
    p = run(quatview, "verify", path, "--axis-angle", "0.3,1,0.2,40", "--size", "256x256")
    return "verify: " + p.stdout.strip().splitlines()[-1]


def hostile(quatview, work):
    base = json.loads(model())
    attributes = lambda d: d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]  # noqa: E731
    cases = {
        "format": (lambda d: d["accessors"][attributes(d)["TRANSLATION"]].update(type="VEC4", count=20),
                   "EXT_MESH_GPU_INSTANCING_ATTRIBUTE_INVALID_FORMAT", "attributes.TRANSLATION"),
        "rotation": (lambda d: d["accessors"][attributes(d)["ROTATION"]].update(componentType=5122),
                     "EXT_MESH_GPU_INSTANCING_ATTRIBUTE_INVALID_FORMAT", "attributes.ROTATION"),
        "count": (lambda d: d["accessors"][attributes(d)["SCALE"]].update(count=26),
                  "EXT_MESH_GPU_INSTANCING_UNEQUAL_ACCESSOR_COUNT", "attributes.SCALE"),
        "index": (lambda d: attributes(d).update(SCALE=99), "UNRESOLVED_REFERENCE", "attributes.SCALE"),
        "empty": (lambda d: d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"].update(attributes={}),
                  "EMPTY_ENTITY", "EXT_mesh_gpu_instancing.attributes"),
    }
    for name, (change, code, place) in cases.items():
        doc = json.loads(json.dumps(base))
        change(doc)
        path = work / f"hostile_{name}.gltf"
        path.write_text(json.dumps(doc))
        p = run(quatview, "render", path, "-o", work / f"hostile_{name}.png", expect=2)
        lines = p.stderr.strip().splitlines()
        if len(lines) != 1 or path.name not in lines[0] or place not in lines[0]:
            raise Failure(f"{name}: the refusal does not name the file and {place}: {p.stderr!r}")
        issues = json.loads(run(quatview, "validate", path, "--json", expect=1).stdout)
        codes = {i["code"] for i in issues["issues"]}
        if code not in codes:
            raise Failure(f"{name}: validate reports {sorted(codes)}, not {code}")
    doc = json.loads(json.dumps(base))
    attributes(doc)["COLOR"] = attributes(doc).pop("_ID")
    path = work / "hostile_name.gltf"
    path.write_text(json.dumps(doc))
    p = run(quatview, "render", path, "-o", work / "hostile_name.png")
    if "EXT_MESH_GPU_INSTANCING_INVALID_ATTRIBUTE" not in p.stderr and "COLOR" not in p.stderr:
        raise Failure(f"a custom attribute without \"_\" is not warned of: {p.stderr!r}")
    return f"{len(cases)} hostile files refused naming the place, with their codes; a bad custom name warned of"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("work", type=Path, help="the folder to write into")
    parser.add_argument("case", help="the case to run")
    args = parser.parse_args()
    quatview, work, case = args.quatview, args.work, args.case
    work = work / case
    work.mkdir(parents=True, exist_ok=True)
    try:
        print(globals()[case](quatview, work))
    except Failure as failure:
        print(f"FAIL {case}: {failure}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
