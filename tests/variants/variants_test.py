"""KHR_materials_variants (issue 20, items 6 and 11), on the generated shoe (shoe_model.py):

  baked      for every variant k, `render --variant k` is byte for byte the render of the same file with
             variant k's materials written as the primitives' own; --variant NAME is the same as its
             index; without --variant the file's own materials are drawn (the variants file without the
             flag equals the file with no extension); every variant's picture differs from the others'
             (so the comparison could fail)
  batch      a batch job's "variant" key gives the single render's bytes
  unknown    an unknown variant is exit 2 with one line naming the file, --variant and the variants the
             file has; a file without variants says it has none
  info       `info --json` lists the variants by index and name with the primitives each changes and
             the material it draws them with; KHR_materials_variants is listed as drawn
  verify     `verify --variant` measures the variant (the masked leather's holes are in its silhouette)

    python3 variants_test.py QUATVIEW WORKDIR CASE
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from shoe_model import MAPPINGS, OWN, VARIANTS, shoe  # noqa: E402


class Failure(Exception):
    pass


def run(quatview, *args, expect=0):
    p = subprocess.run([quatview, *map(str, args)], capture_output=True, text=True, timeout=300)
    if p.returncode != expect:
        raise Failure(f"{' '.join(map(str, args))}: exit {p.returncode} (expected {expect}): {p.stderr.strip()}")
    return p


def render(quatview, model, out, *flags):
    run(quatview, "render", model, "-o", out, "--size", "160x120", "--axis-angle", "1,1,0,30", *flags)
    return Path(out).read_bytes()


def baked(quatview, work):
    model = work / "shoe.gltf"
    model.write_text(shoe())
    plain = work / "shoe_plain.gltf"
    plain.write_text(shoe(variants=False))
    own = render(quatview, model, work / "own.png")
    if own != render(quatview, plain, work / "plain.png"):
        raise Failure("without --variant the variants file is not drawn as the file with no extension")
    pictures = {}
    for k, name in enumerate(VARIANTS):
        reference = work / f"baked_{k}.gltf"
        reference.write_text(shoe(baked=k))
        expected = render(quatview, reference, work / f"baked_{k}.png")
        by_index = render(quatview, model, work / f"variant_{k}.png", "--variant", k)
        by_name = render(quatview, model, work / f"variant_{name}.png", "--variant", name)
        if by_index != expected:
            raise Failure(f"--variant {k} differs from the file with variant {k}'s materials as its own")
        if by_name != by_index:
            raise Failure(f"--variant {name} differs from --variant {k}")
        pictures[name] = by_index
    distinct = set(pictures.values()) | {own}
    if len(distinct) != len(VARIANTS) + 1:
        raise Failure("two variants (or a variant and the own materials) draw the same picture")
    return f"{len(VARIANTS)} variants equal their baked files byte for byte, by index and by name"


def batch(quatview, work):
    model = work / "shoe.gltf"
    model.write_text(shoe())
    single = render(quatview, model, work / "single.png", "--variant", "beach")
    jobs = work / "jobs.jsonl"
    jobs.write_text(json.dumps({"model": str(model), "output": str(work / "job.png"), "size": "160x120",
                                "axis-angle": "1,1,0,30", "variant": "beach"}) + "\n")
    run(quatview, "render", "--batch", jobs, "--quiet")
    if (work / "job.png").read_bytes() != single:
        raise Failure("the batch job's variant differs from the single render's")
    return "a batch job's \"variant\" draws the single render's bytes"


def unknown(quatview, work):
    model = work / "shoe.gltf"
    model.write_text(shoe())
    p = run(quatview, "render", model, "-o", work / "x.png", "--variant", "plaid", expect=2)
    lines = p.stderr.strip().splitlines()
    want = ["shoe.gltf", "--variant", "plaid", "0 (midnight)", "1 (beach)", "2 (signal)"]
    if len(lines) != 1 or not all(w in lines[0] for w in want):
        raise Failure(f"the message does not name the file, the flag and the variants: {p.stderr!r}")
    if (work / "x.png").exists():
        raise Failure("a refused render wrote its output")
    plain = work / "shoe_plain.gltf"
    plain.write_text(shoe(variants=False))
    p = run(quatview, "render", plain, "-o", work / "y.png", "--variant", "0", expect=2)
    if "it has none" not in p.stderr:
        raise Failure(f"a file without variants does not say so: {p.stderr!r}")
    run(quatview, "render", model, "-o", work / "z.png", "--variant", "3", expect=2)
    return "unknown names and indices are exit 2 naming the file's variants"


def info(quatview, work):
    model = work / "shoe.gltf"
    model.write_text(shoe())
    doc = json.loads(run(quatview, "info", model, "--json").stdout)
    variants = doc["variants"]
    if [v["name"] for v in variants] != VARIANTS or [v["index"] for v in variants] != list(range(len(VARIANTS))):
        raise Failure(f"info lists {variants}")
    for k, v in enumerate(variants):
        expected = [{"primitive": f"/meshes/0/primitives/{p}", "material": m}
                    for p in range(len(OWN)) for m, listed in MAPPINGS[p] if k in listed]
        if v["changes"] != expected:
            raise Failure(f"variant {k} changes {v['changes']}, expected {expected}")
    extensions = {e["name"]: e for e in doc["extensions"]}
    if not extensions["KHR_materials_variants"]["drawn"]:
        raise Failure("KHR_materials_variants is not listed as drawn")
    text = run(quatview, "info", model).stdout
    if "variants: 3" not in text or "midnight" not in text:
        raise Failure(f"the text form does not list the variants:\n{text}")
    return "info lists every variant with the primitives it changes"


def verify(quatview, work):
    model = work / "shoe.gltf"
    model.write_text(shoe())
    for k in range(len(VARIANTS)):
        run(quatview, "verify", model, "--variant", k, "--axis-angle", "0,1,0,40", "--size", "256x256")
    own = render(quatview, model, work / "sil_own.png", "--shading", "silhouette")
    leather = render(quatview, model, work / "sil_leather.png", "--shading", "silhouette", "--variant", "midnight")
    if own == leather:
        raise Failure("the masked variant's silhouette is the own materials' one")
    return "verify measures each variant; the masked variant's silhouette has its holes"


CASES = {"baked": baked, "batch": batch, "unknown": unknown, "info": info, "verify": verify}

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("work", type=Path, help="the folder to write into (the case's folder below it)")
    parser.add_argument("case", choices=CASES)
    args = parser.parse_args()
    quatview, work, case = args.quatview, args.work / args.case, args.case
    work.mkdir(parents=True, exist_ok=True)
    try:
        print(CASES[case](quatview, work))
    except Failure as failure:
        print(f"FAIL: {failure}", file=sys.stderr)
        sys.exit(1)
