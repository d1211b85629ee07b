#!/usr/bin/env python3
"""Compressed assets from real pipelines (docs/TESTING.md, "Compressed assets"): our generated model
(model.py) compressed by gltfpack (live: a Debian package) and by glTF-Transform (the committed
fixtures/, make_fixtures.sh) must render equal to the uncompressed model within a tolerance derived
from each codec's quantisation; every case has a twin with a deliberate error that must differ.

Usage: run.py CASE --quatview BIN --work DIR [--fixtures DIR]; run.py --list prints the cases."""
import argparse
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pbr"))
import images  # noqa: E402
import model  # noqa: E402

SIZE = 256
TWIN_DEGREES = 1.0  # the "rotated" twins: the compressed model turned 1 degree more about Y


# --- GLB editing (the twins and the hostile cases change a fixture's JSON or its bytes) -------------

def read_glb(path):
    data = open(path, "rb").read()
    length = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + length])
    bin_chunk = data[20 + length + 8:] if len(data) > 20 + length else b""
    return doc, bytearray(bin_chunk)


def write_glb(path, doc, bin_chunk):
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = bytes(bin_chunk) + b"\0" * (-len(bin_chunk) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(body), 0x004E4942) + body
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks)


# --- Rendering and comparing -----------------------------------------------------------------------

def run(cmd, expect=None):
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode < 0:
        sys.exit(f"FAIL: {' '.join(cmd)} died by signal {-result.returncode}\n{result.stderr}")
    if expect is not None and result.returncode != expect:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {result.returncode}, expected {expect}\n{result.stdout}{result.stderr}")
    return result


def render(args, model_path, out, extra=()):
    run([args.quatview, "render", model_path, "-o", out, "--size", f"{SIZE}x{SIZE}", *extra], expect=0)
    return out


# --- The tolerance, derived from the quantisation --------------------------------------------------

def tolerance(reference_png, bits, work):
    """(levels, fraction) for `quatview compare`, from the quantisation `bits` = (position, normal, uv)
    and what the reference render shows.

    - Positions: `p` bits over the model's extent E move a vertex by at most sqrt(3) * E / (2^p - 1) / 2;
      times the image's pixels per unit (measured: the outline's width in pixels over the model's
      width) that is the largest shift of an edge, `shift` pixels.
    - UVs: `t` bits over [0, 1] move a texture lookup by at most sqrt(2) * size / (2^t - 1) / 2 texels;
      through the bilinear filter a colour changes by at most that times the largest step between
      neighbouring texels (model.describe()).
    - Normals: `n` bits (snorm or octahedral) turn a normal by at most sqrt(2) * (pi / 2) / (2^(n-1) - 1) / 2
      radians; the shaded colour changes by at most that times its slope per radian, bounded by 2 (the
      direct light's Lambert term E * albedo / pi = 0.57, plus the GGX lobe of roughness 0.5 at this light,
      whose slope stays below 1.5 per radian of the highlight).
    The per-channel tolerance is the sum, in 8-bit levels, plus one level for each image's rounding.
    Beyond it are only pixels of the outline where the shift moved the edge across one of the 4x MSAA
    samples: that pixel's coverage changes by a quarter, more than any per-channel tolerance. A sample
    lies in the band the edge sweeps with probability at most `shift`, so at most 4 * shift of the
    outline's pixels (counted in the reference: covered pixels beside uncovered ones and the reverse)
    change so. The UVs' shift moves the texture's edges too, but they are magnified and filtered (a
    texel spans about two pixels), so their change stays within the per-channel tolerance above."""
    p_bits, n_bits, t_bits = bits
    info = model.describe()
    pixels = images.read_png(reference_png)[0][..., :3] * 255.0
    background = pixels[0, 0]
    covered = np.any(np.abs(pixels - background) > 0.5, axis=-1)
    columns = np.nonzero(covered.any(axis=0))[0]
    px_per_unit = (columns[-1] - columns[0] + 1) / (2 * info["radii"][0])
    shift = math.sqrt(3) * info["extent"] / (2 ** p_bits - 1) / 2 * px_per_unit
    uv_texels = math.sqrt(2) * info["texture_size"] / (2 ** t_bits - 1) / 2
    normal_rad = math.sqrt(2) * (math.pi / 2) / (2 ** (n_bits - 1) - 1) / 2
    levels = math.ceil(255 * (uv_texels * info["texel_step"] + normal_rad * 2.0)) + 2
    inside = np.zeros(covered.shape, bool)  # covered pixels with an uncovered 4-neighbour, and the reverse
    for axis in (0, 1):
        change = np.diff(covered, axis=axis)
        lead = [slice(None)] * 2
        lead[axis] = slice(0, -1)
        trail = [slice(None)] * 2
        trail[axis] = slice(1, None)
        inside[tuple(lead)] |= change
        inside[tuple(trail)] |= change
    outline = int(inside.sum())
    fraction = outline * min(1.0, 4 * shift) / covered.size
    derivation = {"bits": bits, "px_per_unit": round(px_per_unit, 2), "edge_shift_px": round(shift, 4),
                  "uv_shift_texels": round(uv_texels, 4),
                  "normal_error_rad": round(normal_rad, 5), "levels": levels, "outline_pixels": outline,
                  "fraction": round(fraction, 6)}
    with open(os.path.join(work, "tolerance.json"), "w") as f:
        json.dump(derivation, f, indent=1)
    print("tolerance:", json.dumps(derivation))
    return levels, fraction


def compare(args, actual, reference, levels, fraction, expect):
    diff = os.path.splitext(actual)[0] + ".diff.png"
    result = run([args.quatview, "compare", actual, reference, "--tolerance", str(levels), "--max-fraction",
                  f"{fraction:.6f}", "--diff", diff])
    print(result.stdout.strip())
    verdict = {0: "match", 1: "differ"}.get(result.returncode)
    if verdict != expect:
        sys.exit(f"FAIL: {actual} vs {reference}: {verdict or 'exit ' + str(result.returncode)}, expected {expect}"
                 f"\n{result.stderr}")


# --- The cases ---------------------------------------------------------------------------------------

# Quantisation of each pipeline: (position, normal, uv) bits.
GLTFPACK_BITS = (14, 8, 12)  # gltfpack's defaults (-vp 14 -vn 8 -vt 12)
DRACO_BITS = (14, 10, 12)  # glTF-Transform's draco defaults (quantizePosition, quantizeNormal, quantizeTexcoord)


def uncompressed(args):
    path = os.path.join(args.work, "model.gltf")
    model.write(path)
    return path, render(args, path, os.path.join(args.work, "uncompressed.png"))


def gltfpack(args, source, flags, name):
    out = os.path.join(args.work, name)
    run(["gltfpack", "-i", source, "-o", out, *flags], expect=0)
    return out


def fixture(args, name):
    return os.path.join(args.fixtures, name)


def check_rendering(args, compressed, bits, twin, extra=()):
    """The compressed model renders as the uncompressed one; its twin (a changed model or view) differs."""
    source, reference = uncompressed(args)
    levels, fraction = tolerance(reference, bits, args.work)
    actual = render(args, compressed, os.path.join(args.work, "compressed.png"), extra)
    compare(args, actual, reference, levels, fraction, "match")
    twin_model, twin_extra = twin(compressed)
    twin_png = render(args, twin_model, os.path.join(args.work, "twin.png"), twin_extra)
    compare(args, twin_png, reference, levels, fraction, "differ")
    return source


def rotated(path):
    return path, ("--axis-angle", f"0,1,0,{TWIN_DEGREES}")


def case_meshopt(args):
    """gltfpack -cc: EXT_meshopt_compression (vertex and index codecs, OCTAHEDRAL normals) and
    KHR_mesh_quantization; the fallback buffer has no data and must never be read."""
    source, _ = uncompressed(args)
    packed = gltfpack(args, source, ["-cc"], "meshopt.glb")
    doc, _ = read_glb(packed)
    assert "EXT_meshopt_compression" in doc["extensionsRequired"], doc.get("extensionsRequired")
    assert any(b.get("extensions", {}).get("EXT_meshopt_compression", {}).get("fallback") for b in doc["buffers"])
    check_rendering(args, packed, GLTFPACK_BITS, rotated)


def case_meshopt_wrong_filter(args):
    """Twin of meshopt: the normals' OCTAHEDRAL filter dropped (decoded, but unfiltered) must differ."""
    source, reference = uncompressed(args)
    packed = gltfpack(args, source, ["-cc"], "meshopt.glb")
    doc, bin_chunk = read_glb(packed)
    filters = [v["extensions"]["EXT_meshopt_compression"] for v in doc["bufferViews"]
               if v.get("extensions", {}).get("EXT_meshopt_compression", {}).get("filter") == "OCTAHEDRAL"]
    assert filters, "gltfpack -cc wrote no OCTAHEDRAL filter"
    for f in filters:
        del f["filter"]
    broken = os.path.join(args.work, "no_filter.glb")
    write_glb(broken, doc, bin_chunk)
    levels, fraction = tolerance(reference, GLTFPACK_BITS, args.work)
    compare(args, render(args, broken, os.path.join(args.work, "no_filter.png")), reference, levels, fraction, "differ")


def case_quantized(args):
    """gltfpack without compression: KHR_mesh_quantization alone (integer positions, snorm normals,
    normalized UVs, the dequantisation in the node's transform)."""
    source, _ = uncompressed(args)
    packed = gltfpack(args, source, [], "quantized.glb")
    doc, _ = read_glb(packed)
    assert doc["extensionsRequired"] == ["KHR_mesh_quantization"], doc.get("extensionsRequired")
    check_rendering(args, packed, GLTFPACK_BITS, rotated)


def swapped_attributes(path):
    """The Draco attribute ids of NORMAL and POSITION exchanged: decodes fine, draws the wrong thing."""
    doc, bin_chunk = read_glb(path)
    mapping = doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]
    mapping["POSITION"], mapping["NORMAL"] = mapping["NORMAL"], mapping["POSITION"]
    out = os.path.splitext(path)[0] + ".swapped.glb"
    write_glb(out, doc, bin_chunk)
    return out, ()


def case_draco(args):
    """glTF-Transform's Draco (fixtures/draco.glb); twin: the attribute mapping swapped."""
    local = os.path.join(args.work, "draco.glb")
    shutil.copy(fixture(args, "draco.glb"), local)
    check_rendering(args, local, DRACO_BITS, swapped_attributes)


def case_webp_draco(args):
    """glTF-Transform's lossless WebP then Draco (fixtures/webp_draco.glb): the texture's only source is
    the WebP image (no fallback). Lossless, so only Draco's quantisation counts; twin: rotated."""
    doc, _ = read_glb(fixture(args, "webp_draco.glb"))
    assert "EXT_texture_webp" in doc["extensionsRequired"] and "source" not in doc["textures"][0]
    check_rendering(args, fixture(args, "webp_draco.glb"), DRACO_BITS, rotated)


def basisu_model(args, name, required, fallback_image):
    """The uncompressed model with a KHR_texture_basisu source (a KTX2 header quatview never decodes)
    beside its PNG `source`, which is the fallback."""
    source, _ = uncompressed(args)
    glb = os.path.join(args.work, "plain.glb")
    run(["gltfpack", "-i", source, "-o", glb, "-noq"], expect=0)  # the same model as one GLB, unquantised
    doc, bin_chunk = read_glb(glb)
    ktx2 = b"\xabKTX 20\xbb\r\n\x1a\n" + bytes(68)
    offset = len(bin_chunk) + (-len(bin_chunk) % 4)
    bin_chunk += b"\0" * (offset - len(bin_chunk)) + ktx2
    doc["buffers"][0]["byteLength"] = len(bin_chunk)
    doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(ktx2)})
    doc["images"].append({"bufferView": len(doc["bufferViews"]) - 1, "mimeType": "image/ktx2"})
    texture = doc["textures"][0]
    texture["extensions"] = {"KHR_texture_basisu": {"source": len(doc["images"]) - 1}}
    if fallback_image is not None:  # a different PNG as the fallback: must show
        png = images.encode_png(np.full((8, 8, 3), fallback_image))
        offset = len(bin_chunk) + (-len(bin_chunk) % 4)
        bin_chunk += b"\0" * (offset - len(bin_chunk)) + png
        doc["buffers"][0]["byteLength"] = len(bin_chunk)
        doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(png)})
        doc["images"].append({"bufferView": len(doc["bufferViews"]) - 1, "mimeType": "image/png"})
        texture["source"] = len(doc["images"]) - 1
    doc.setdefault("extensionsUsed", []).append("KHR_texture_basisu")
    if required:
        doc.setdefault("extensionsRequired", []).append("KHR_texture_basisu")
    out = os.path.join(args.work, name)
    write_glb(out, doc, bin_chunk)
    return out


def case_basisu(args):
    """KHR_texture_basisu used with a fallback: the PNG fallback is drawn (exactly the uncompressed
    picture: same data), with a warning naming the extension. Required: refused by name (exit 2).
    Twin: a different fallback image must show."""
    _, reference = uncompressed(args)
    used = basisu_model(args, "basisu.glb", False, None)
    result = run([args.quatview, "render", used, "-o", os.path.join(args.work, "basisu.png"), "--size",
                  f"{SIZE}x{SIZE}"], expect=0)
    assert "KHR_texture_basisu" in result.stderr and "fallback" in result.stderr, result.stderr
    compare(args, os.path.join(args.work, "basisu.png"), reference, 0, 0.0, "match")
    twin = basisu_model(args, "basisu_twin.glb", False, (0.2, 0.9, 0.2))
    compare(args, render(args, twin, os.path.join(args.work, "basisu_twin.png")), reference, 0, 0.0, "differ")
    required = basisu_model(args, "basisu_required.glb", True, None)
    result = run([args.quatview, "render", required, "-o", os.path.join(args.work, "refused.png")], expect=2)
    want = ("extensionsRequired[", "requires KHR_texture_basisu (KTX2 textures), which quatview cannot decode: "
            "no Debian package provides a Basis Universal transcoder")
    assert all(w in result.stderr for w in want) and result.stderr.count("\n") == 1, result.stderr
    assert not os.path.exists(os.path.join(args.work, "refused.png"))


def case_info(args):
    """`quatview info` lists the compression extensions as required, drawn and decoded."""
    for path, names in ((fixture(args, "webp_draco.glb"), ("KHR_draco_mesh_compression", "EXT_texture_webp")),):
        result = run([args.quatview, "info", path, "--json"], expect=0)
        listed = {e["name"]: e for e in json.loads(result.stdout)["extensions"]}
        for name in names:
            assert listed[name] == {"name": name, "required": True, "drawn": True, "decoded": True}, listed
    source, _ = uncompressed(args)
    packed = gltfpack(args, source, ["-cc"], "meshopt.glb")
    listed = {e["name"]: e for e in json.loads(run([args.quatview, "info", packed, "--json"], expect=0).stdout)
              ["extensions"]}
    assert listed["EXT_meshopt_compression"]["decoded"] and not listed["KHR_mesh_quantization"]["decoded"], listed
    text = run([args.quatview, "info", packed], expect=0).stdout
    assert "EXT_meshopt_compression" in text and "decoded" in text, text


def check_hostile(args, path, stream, pointer):
    """Truncations and single bit flips of the compressed stream that `stream(doc)` locates (the JSON
    object with its byteOffset and byteLength): each is refused (exit 2, one line naming `pointer`) or,
    for a flip the codec cannot notice, loads as other data; never a crash, a hang, or another exit."""
    doc, bin_chunk = read_glb(path)
    start, length = stream(doc).get("byteOffset", 0), stream(doc)["byteLength"]
    rng = random.Random(12)
    variants = [("cut", n) for n in sorted({1, 2, 4, 8, 16, length // 4, length // 2, length - 1})]
    variants += [("flip", rng.randrange(length * 8)) for _ in range(60)]
    refused = loaded = at_extension = 0
    for kind, at in variants:
        changed, data = json.loads(json.dumps(doc)), bytearray(bin_chunk)
        if kind == "cut":
            stream(changed)["byteLength"] = at
        else:
            data[start + at // 8] ^= 1 << (at % 8)
        variant = os.path.join(args.work, "hostile.glb")
        write_glb(variant, changed, data)
        result = subprocess.run([args.quatview, "info", variant], capture_output=True, text=True, timeout=60)
        what = f"{path}: {kind} at {at}"
        if result.returncode == 2:
            # A cut stream is refused at the extension; a flipped one there or, when it decodes to data
            # that breaks a later rule (an index out of range), by that rule: one line either way.
            assert result.stderr.count("\n") == 1 and (pointer in result.stderr or kind == "flip"), (what, result.stderr)
            refused += 1
            at_extension += pointer in result.stderr
        elif result.returncode == 0 and kind == "flip":
            loaded += 1
        else:
            sys.exit(f"FAIL: {what}: exit {result.returncode}\n{result.stderr}")
    print(f"{path}: {refused} of {len(variants)} variants refused ({at_extension} naming {pointer}), "
          f"{loaded} bit flips decoded as other data")


def case_hostile(args):
    """Truncated and bit-flipped Draco and meshopt streams: refused at the extension, never a crash."""
    def draco_view(doc):
        extension = doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
        return doc["bufferViews"][extension["bufferView"]]

    check_hostile(args, fixture(args, "draco.glb"), draco_view,
                  "meshes[0].primitives[0].extensions.KHR_draco_mesh_compression")
    source, _ = uncompressed(args)
    packed = gltfpack(args, source, ["-cc"], "meshopt.glb")
    doc, _ = read_glb(packed)
    for mode in ("ATTRIBUTES", "TRIANGLES"):
        index = next(i for i, v in enumerate(doc["bufferViews"])
                     if v.get("extensions", {}).get("EXT_meshopt_compression", {}).get("mode") == mode)
        check_hostile(args, packed, lambda d: d["bufferViews"][index]["extensions"]["EXT_meshopt_compression"],
                      f"bufferViews[{index}].extensions.EXT_meshopt_compression")


def case_fixtures(args):
    """make_fixtures.sh still makes the committed fixtures from today's model.py (needs gltf-transform)."""
    out = os.path.join(args.work, "fixtures")
    run([os.path.join(HERE, "make_fixtures.sh"), out], expect=0)
    for name in ("draco.glb", "webp_draco.glb"):
        if open(os.path.join(out, name), "rb").read() != open(fixture(args, name), "rb").read():
            sys.exit(f"FAIL: fixtures/{name} is not what make_fixtures.sh makes now: rerun it and commit")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case", nargs="?")
    parser.add_argument("--list", action="store_true")
    parser.add_argument("--quatview")
    parser.add_argument("--work")
    parser.add_argument("--fixtures", default=os.path.join(HERE, "fixtures"))
    args = parser.parse_args()
    if args.list:
        print(";".join(sorted(CASES)))
        return
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    CASES[args.case](args)
    print("PASS")


if __name__ == "__main__":
    main()
