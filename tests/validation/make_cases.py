#!/usr/bin/env python3
"""Write the validation corpus: small glTF / GLB files, each making exactly one point.

    python3 tests/validation/make_cases.py [--out DIR]

Writes every case into tests/data/validation/ (or DIR), removes .gltf/.glb/.bin files there
that are no longer generated, and rewrites the case table in tests/validation/README.md
(between the CASES markers), with the Khronos glTF-Validator's recorded verdict from
tests/data/validation/expected.json when that file exists.

Standard library only; the output is deterministic (same bytes on every run).

Every case starts from one of a few tiny valid documents (the one-triangle base below) and
changes one thing. The name of a file is its defect; names starting with "valid_" are files
the glTF 2.0 specification (and the validator) call valid, including the ones Debian's
tinygltf 2.7 is stricter about.
"""

import argparse
import base64
import copy
import json
import os
import re
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
DEFAULT_OUT = os.path.join(REPO, "tests", "data", "validation")
README = os.path.join(HERE, "README.md")

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
GENERATOR = "quatview tests/validation/make_cases.py"

# --------------------------------------------------------------------------------------------
# Binary helpers


def f32(*values):
    return struct.pack("<%df" % len(values), *values)


def u16(*values):
    return struct.pack("<%dH" % len(values), *values)


def pad4(data, fill=b"\0"):
    return data + fill * (-len(data) % 4)


def data_uri(data, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode("ascii"))


class Blob:
    """A buffer being laid out: add() appends 4-byte aligned data and returns its offset."""

    def __init__(self):
        self.data = b""

    def add(self, data, align=4):
        self.data += b"\0" * (-len(self.data) % align)
        offset = len(self.data)
        self.data += data
        return offset


# --------------------------------------------------------------------------------------------
# The valid base: one scene, one node, one mesh, one indexed TRIANGLES primitive.
#   accessors[0] POSITION FLOAT VEC3 x3: (0,0,0) (1,0,0) (0,1,0) in bufferViews[0] (0..36)
#   accessors[1] indices UNSIGNED_SHORT x3: 0 1 2 in bufferViews[1] (36..42)
#   buffers[0] 42 bytes (base64 data URI in .gltf, the BIN chunk in .glb)

TRI_POSITIONS = f32(0, 0, 0, 1, 0, 0, 0, 1, 0)
TRI_INDICES = u16(0, 1, 2)


def base(positions=TRI_POSITIONS, indices=TRI_INDICES):
    blob = positions + indices
    doc = {
        "asset": {"version": "2.0", "generator": GENERATOR},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": FLOAT, "count": len(positions) // 12, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": USHORT, "count": len(indices) // 2, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": ARRAY_BUFFER},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices),
             "target": ELEMENT_ARRAY_BUFFER},
        ],
        "buffers": [{"byteLength": len(blob)}],
    }
    return doc, blob


def gltf_bytes(doc, blob=None):
    """The .gltf text; buffers[0] gets `blob` as a data URI (unless the case set its own)."""
    doc = copy.deepcopy(doc)
    if blob is not None and isinstance(doc.get("buffers"), list) and doc["buffers"]:
        b0 = doc["buffers"][0]
        b0.setdefault("byteLength", len(blob))
        if "uri" not in b0:
            b0["uri"] = data_uri(blob)
            # keep "uri" before "byteLength" for readability
            doc["buffers"][0] = {"uri": b0.pop("uri"), **b0}
    return (json.dumps(doc, indent=2) + "\n").encode("utf-8")


GLB_MAGIC, GLB_JSON, GLB_BIN = 0x46546C67, 0x4E4F534A, 0x004E4942


def glb_chunk(kind, payload):
    return struct.pack("<II", len(payload), kind) + payload


def json_chunk(doc):
    return glb_chunk(GLB_JSON, pad4(json.dumps(doc, separators=(",", ":")).encode("utf-8"), b" "))


def bin_chunk(blob):
    return glb_chunk(GLB_BIN, pad4(blob))


def glb_bytes(chunks, declared_length=None, trailing=b""):
    body = b"".join(chunks)
    length = 12 + len(body) if declared_length is None else declared_length
    return struct.pack("<III", GLB_MAGIC, 2, length) + body + trailing


def glb_doc(doc, blob):
    """A GLB of `doc` whose buffers[0] is the BIN chunk (byteLength = the padded blob)."""
    doc = copy.deepcopy(doc)
    doc["buffers"][0] = {"byteLength": len(pad4(blob))}
    return doc


# --------------------------------------------------------------------------------------------
# Tiny images, written by hand (no image library): 1x1 PNG, 8x8 grey baseline JPEG, 1x1 GIF.


def png_1x1():
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    ihdr = struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)  # 1x1, 8-bit RGB
    idat = zlib.compress(b"\x00\xff\x00\x00", 9)  # filter 0, one red pixel
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat) + chunk(b"IEND", b"")


def jpeg_8x8():
    """A baseline JPEG, 8x8 grey, one block: DC difference 0 then end-of-block.

    Huffman tables with a single 1-bit code each (DC: category 0, AC: EOB), so the entropy-coded
    data is the two bits 00 padded with ones: 0x3F."""
    def segment(marker, payload):
        return struct.pack(">BBH", 0xFF, marker, len(payload) + 2) + payload

    app0 = b"JFIF\0" + struct.pack(">BBBHHBB", 1, 1, 0, 1, 1, 0, 0)
    dqt = b"\x00" + bytes([1] * 64)  # table 0, 8-bit, all ones
    sof0 = struct.pack(">BHHB", 8, 8, 8, 1) + bytes([1, 0x11, 0])  # 8-bit, 8x8, 1 component
    counts = bytes([1] + [0] * 15)  # one code of length 1
    dht_dc = b"\x00" + counts + b"\x00"  # class 0 (DC) table 0: symbol 0
    dht_ac = b"\x10" + counts + b"\x00"  # class 1 (AC) table 0: symbol 0x00 (EOB)
    sos = bytes([1, 1, 0x00, 0, 63, 0])
    return (b"\xff\xd8" + segment(0xE0, app0) + segment(0xDB, dqt) + segment(0xC0, sof0)
            + segment(0xC4, dht_dc) + segment(0xC4, dht_ac) + segment(0xDA, sos) + b"\x3f"
            + b"\xff\xd9")


def gif_1x1():
    header = b"GIF89a" + struct.pack("<HHBBB", 1, 1, 0x80, 0, 0)  # global colour table, 2 entries
    palette = b"\xff\x00\x00\x00\x00\x00"
    image = b"\x2c" + struct.pack("<HHHHB", 0, 0, 1, 1, 0)
    lzw = b"\x02\x02\x44\x01\x00"  # min code size 2; clear, index 0, end
    return header + palette + image + lzw + b"\x3b"


def with_image(doc, blob, image_bytes, mime):
    """Add images[0] (in a bufferView of buffers[0]) and textures[0] using it."""
    blob_obj = Blob()
    blob_obj.data = blob
    offset = blob_obj.add(image_bytes)
    doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(image_bytes)})
    doc["buffers"][0]["byteLength"] = len(blob_obj.data)
    doc["images"] = [{"bufferView": len(doc["bufferViews"]) - 1, "mimeType": mime}]
    doc["textures"] = [{"source": 0}]
    return doc, blob_obj.data


# --------------------------------------------------------------------------------------------
# The cases. Each function returns the file's bytes (or a dict of {filename: bytes} for cases
# with side files). CASES: (file name, the one point it makes, where in the file, function).

CASES = []
CASES_BY_NAME = []  # (name, fn) pairs, for cases built from another case


def case(name, point, where=""):
    def register(fn):
        CASES.append((name, point, where, fn))
        CASES_BY_NAME.append((name, fn))
        return fn
    return register


def edit(mutate):
    """A .gltf case: the base document changed by mutate(doc)."""
    def build():
        doc, blob = base()
        mutate(doc)
        return gltf_bytes(doc, blob)
    return build


# ---- positive controls ----------------------------------------------------------------------

case("valid_triangle.gltf", "positive control: the one-triangle base document")(edit(lambda d: None))


@case("valid_triangle.glb", "positive control: the base as GLB (JSON chunk, BIN chunk)")
def _():
    doc, blob = base()
    return glb_bytes([json_chunk(glb_doc(doc, blob)), bin_chunk(blob)])


@case("valid_indexed_quad_trs.gltf",
      "positive control: indexed quad (4 vertices, 6 indices), node with translation, unit rotation, scale")
def _():
    positions = f32(-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0)
    doc, blob = base(positions, u16(0, 1, 2, 0, 2, 3))
    doc["accessors"][0]["min"] = [-0.5, -0.5, 0]
    doc["accessors"][0]["max"] = [0.5, 0.5, 0]
    doc["nodes"][0].update({"translation": [1, 0, 0], "rotation": [0, 0, 0.6, 0.8], "scale": [2, 2, 2]})
    return gltf_bytes(doc, blob)


@case("valid_sparse_accessor.gltf",
      "positive control: POSITION with a bufferView (third vertex 0,0,0) and a sparse substitution making it 0,1,0")
def _():
    doc, _unused = base()
    b = Blob()
    pos = b.add(f32(0, 0, 0, 1, 0, 0, 0, 0, 0))
    idx = b.add(TRI_INDICES)
    sidx = b.add(u16(2))
    sval = b.add(f32(0, 1, 0))
    doc["bufferViews"] = [
        {"buffer": 0, "byteOffset": pos, "byteLength": 36, "target": ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": idx, "byteLength": 6, "target": ELEMENT_ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": sidx, "byteLength": 2},
        {"buffer": 0, "byteOffset": sval, "byteLength": 12},
    ]
    doc["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 2, "componentType": USHORT},
                                     "values": {"bufferView": 3}}
    doc["buffers"] = [{"byteLength": len(b.data)}]
    return gltf_bytes(doc, b.data)


@case("valid_two_scenes.gltf", "positive control: two scenes, the default is scene 1 (node 1, moved by +2 in x)")
def _():
    doc, blob = base()
    doc["scene"] = 1
    doc["scenes"] = [{"nodes": [0]}, {"nodes": [1]}]
    doc["nodes"] = [{"mesh": 0}, {"mesh": 0, "translation": [2, 0, 0]}]
    return gltf_bytes(doc, blob)


case("valid_asset_only.gltf",
     "positive control: the smallest valid glTF, {\"asset\": {\"version\": \"2.0\"}}: nothing to draw")(
    lambda: gltf_bytes({"asset": {"version": "2.0"}}))


# ---- valid, but Debian's tinygltf 2.7 is stricter -------------------------------------------


@case("valid_skin_without_inverse_bind_matrices.gltf",
      "skin without inverseBindMatrices (the spec: identity matrices); JOINTS_0/WEIGHTS_0 on the triangle, joint = nodes[1]")
def _():
    return gltf_bytes(*skinned([0, 0, 0, 0], [1, 0, 0, 0], joint_count=1))


@case("valid_accessor_without_buffer_view.gltf",
      "accessor without bufferView and without sparse (all zeros): TEXCOORD_0 of the triangle")
def _():
    doc, blob = base()
    doc["accessors"].append({"componentType": FLOAT, "count": 3, "type": "VEC2"})
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
    return gltf_bytes(doc, blob)


@case("valid_sparse_accessor_without_buffer_view.gltf",
      "POSITION accessor without bufferView (zeros) whose sparse part sets vertices 1 and 2 to (1,0,0), (0,1,0)")
def _():
    doc, _unused = base()
    b = Blob()
    idx = b.add(TRI_INDICES)
    sidx = b.add(u16(1, 2))
    sval = b.add(f32(1, 0, 0, 0, 1, 0))
    doc["bufferViews"] = [
        {"buffer": 0, "byteOffset": idx, "byteLength": 6, "target": ELEMENT_ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": sidx, "byteLength": 4},
        {"buffer": 0, "byteOffset": sval, "byteLength": 24},
    ]
    doc["accessors"] = [
        {"componentType": FLOAT, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0],
         "sparse": {"count": 2, "indices": {"bufferView": 1, "componentType": USHORT},
                    "values": {"bufferView": 2}}},
        {"bufferView": 0, "componentType": USHORT, "count": 3, "type": "SCALAR"},
    ]
    doc["buffers"] = [{"byteLength": len(b.data)}]
    return gltf_bytes(doc, b.data)


@case("valid_unused_buffer_without_uri.gltf",
      "in a .gltf, buffers[1] has no uri (4 bytes) and nothing reads it")
def _():
    doc, blob = base()
    doc["buffers"].append({"byteLength": 4})
    return gltf_bytes(doc, blob)


@case("valid_glb_unused_second_buffer_without_uri.glb",
      "in a .glb, buffers[0] is the BIN chunk and buffers[1] (no uri, 4 bytes) is read by nothing")
def _():
    doc, blob = base()
    doc = glb_doc(doc, blob)
    doc["buffers"].append({"byteLength": 4})
    return glb_bytes([json_chunk(doc), bin_chunk(blob)])


@case("valid_glb_trailing_bytes.glb",
      "4 zero bytes after the last chunk, outside the header's length (the validator: GLB_EXTRA_DATA warning)")
def _():
    doc, blob = base()
    return glb_bytes([json_chunk(glb_doc(doc, blob)), bin_chunk(blob)], trailing=b"\0\0\0\0")


@case("valid_khr_animation_pointer.gltf",
      "KHR_animation_pointer channel: target.path \"pointer\", no target.node, pointer /nodes/0/translation")
def _():
    doc, _unused = base()
    b = Blob()
    pos = b.add(TRI_POSITIONS)
    idx = b.add(TRI_INDICES)
    times = b.add(f32(0, 1))
    values = b.add(f32(0, 0, 0, 1, 0, 0))
    doc["bufferViews"] = [
        {"buffer": 0, "byteOffset": pos, "byteLength": 36, "target": ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": idx, "byteLength": 6, "target": ELEMENT_ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": times, "byteLength": 8},
        {"buffer": 0, "byteOffset": values, "byteLength": 24},
    ]
    doc["accessors"] += [
        {"bufferView": 2, "componentType": FLOAT, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
        {"bufferView": 3, "componentType": FLOAT, "count": 2, "type": "VEC3"},
    ]
    doc["animations"] = [{
        "channels": [{"sampler": 0, "target": {
            "path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": "/nodes/0/translation"}}}}],
        "samplers": [{"input": 2, "output": 3}],
    }]
    doc["extensionsUsed"] = ["KHR_animation_pointer"]
    doc["buffers"] = [{"byteLength": len(b.data)}]
    return gltf_bytes(doc, b.data)


@case("khr_animation_pointer_with_node.gltf",
      "valid_khr_animation_pointer.gltf with target.node 0 as well (the extension requires no node)",
      "/animations/0/channels/0/target/node")
def _():
    doc = json.loads(dict(CASES_BY_NAME)["valid_khr_animation_pointer.gltf"]())
    doc["animations"][0]["channels"][0]["target"]["node"] = 0
    return gltf_bytes(doc)


@case("valid_asset_version_2_1.gltf",
      "asset.version \"2.1\" (and minVersion \"2.0\"): an unknown minor version is a warning, not an error")
def _():
    doc, blob = base()
    doc["asset"].update({"version": "2.1", "minVersion": "2.0"})
    return gltf_bytes(doc, blob)


# ---- JSON types -----------------------------------------------------------------------------


def _primitives_not_array(d):
    d["meshes"][0]["primitives"] = d["meshes"][0]["primitives"][0]


case("json_primitives_not_array.gltf", "meshes[0].primitives is an object (the primitive itself), not an array",
     "/meshes/0/primitives")(edit(_primitives_not_array))


def _pbr_not_object(d):
    d["materials"] = [{"pbrMetallicRoughness": [1, 0, 0, 1]}]
    d["meshes"][0]["primitives"][0]["material"] = 0


case("json_pbr_not_object.gltf", "materials[0].pbrMetallicRoughness is an array [1,0,0,1], not an object",
     "/materials/0/pbrMetallicRoughness")(edit(_pbr_not_object))
case("json_string_for_number.gltf", "accessors[0].count is the string \"3\"",
     "/accessors/0/count")(edit(lambda d: d["accessors"][0].update(count="3")))
case("json_negative_index.gltf", "meshes[0].primitives[0].attributes.NORMAL is -1",
     "/meshes/0/primitives/0/attributes/NORMAL")(
    edit(lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(NORMAL=-1)))
case("json_float_index.gltf", "meshes[0].primitives[0].indices is 1.5, not an integer",
     "/meshes/0/primitives/0/indices")(edit(lambda d: d["meshes"][0]["primitives"][0].update(indices=1.5)))
case("negative_buffer_view_byte_offset.gltf", "bufferViews[0].byteOffset is -4",
     "/bufferViews/0/byteOffset")(edit(lambda d: d["bufferViews"][0].update(byteOffset=-4)))
case("negative_byte_stride.gltf", "bufferViews[0].byteStride is -12",
     "/bufferViews/0/byteStride")(edit(lambda d: d["bufferViews"][0].update(byteStride=-12)))
case("negative_scene.gltf", "scene is -1", "/scene")(edit(lambda d: d.update(scene=-1)))


case("accessor_count_zero.gltf", "accessors[2] (FLOAT VEC3, no bufferView, used by nothing) has count 0",
     "/accessors/2/count")(edit(lambda d: d["accessors"].append(
         {"componentType": FLOAT, "count": 0, "type": "VEC3"})))

# ---- buffer layout --------------------------------------------------------------------------


@case("indices_buffer_view_with_byte_stride.gltf",
      "the indices' bufferView has byteStride 4 (data 0,1,2 spaced 4 bytes apart; byteLength 10)",
      "/meshes/0/primitives/0/indices")
def _():
    doc, blob = base(TRI_POSITIONS, u16(0, 0, 1, 0, 2))
    doc["accessors"][1]["count"] = 3
    doc["bufferViews"][1]["byteStride"] = 4
    return gltf_bytes(doc, blob)


@case("accessor_byte_offset_unaligned.gltf",
      "indices accessor (UNSIGNED_SHORT) byteOffset 1: not a multiple of its 2-byte component",
      "/accessors/1/byteOffset")
def _():
    doc, blob = base(TRI_POSITIONS, b"\0" + u16(0, 1, 2) + b"\0")
    doc["accessors"][1].update(byteOffset=1, count=3)
    return gltf_bytes(doc, blob)


@case("buffer_view_offset_unaligned_for_float.gltf",
      "POSITION's bufferView starts at byte 2 of the buffer: FLOAT data not 4-byte aligned",
      "/meshes/0/primitives/0/attributes/POSITION")
def _():
    blob = b"\0\0" + TRI_POSITIONS + b"\0\0" + TRI_INDICES
    doc, _unused = base()
    doc["bufferViews"][0]["byteOffset"] = 2
    doc["bufferViews"][1]["byteOffset"] = 40
    doc["buffers"][0]["byteLength"] = len(blob)
    return gltf_bytes(doc, blob)


@case("byte_stride_not_multiple_of_4.gltf",
      "POSITION's bufferView has byteStride 13 (vertices 13 bytes apart, byteLength 38)",
      "/bufferViews/0/byteStride")
def _():
    positions = f32(0, 0, 0) + b"\0" + f32(1, 0, 0) + b"\0" + f32(0, 1, 0)
    doc, _unused = base()
    blob = pad4(positions) + TRI_INDICES
    doc["bufferViews"][0].update(byteLength=len(positions), byteStride=13)
    doc["bufferViews"][1]["byteOffset"] = len(pad4(positions))
    doc["buffers"][0]["byteLength"] = len(blob)
    return gltf_bytes(doc, blob)


@case("sparse_indices_not_increasing.gltf",
      "sparse indices 2, 1 (must be strictly increasing); the values (0,1,0), (1,0,0) equal the base data",
      "/accessors/0/sparse")
def _():
    doc, _unused = base()
    b = Blob()
    pos = b.add(TRI_POSITIONS)
    idx = b.add(TRI_INDICES)
    sidx = b.add(u16(2, 1))
    sval = b.add(f32(0, 1, 0, 1, 0, 0))
    doc["bufferViews"] = [
        {"buffer": 0, "byteOffset": pos, "byteLength": 36, "target": ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": idx, "byteLength": 6, "target": ELEMENT_ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": sidx, "byteLength": 4},
        {"buffer": 0, "byteOffset": sval, "byteLength": 24},
    ]
    doc["accessors"][0]["sparse"] = {"count": 2, "indices": {"bufferView": 2, "componentType": USHORT},
                                     "values": {"bufferView": 3}}
    doc["buffers"] = [{"byteLength": len(b.data)}]
    return gltf_bytes(doc, b.data)


@case("buffer_without_uri_read_in_gltf.gltf",
      "in a .gltf, buffers[0] (read by both bufferViews) has no uri: there is no GLB chunk to stand for it "
      "(the validator does not object: see README)", "/buffers/0")
def _():
    doc, _blob = base()
    return gltf_bytes(doc)


@case("glb_buffer_without_bin_chunk.glb",
      "a GLB with only the JSON chunk; buffers[0] (no uri, read by both bufferViews) has no BIN chunk",
      "/buffers/0")
def _():
    doc, blob = base()
    return glb_bytes([json_chunk(glb_doc(doc, blob))])


# ---- nodes and transforms -------------------------------------------------------------------

case("node_matrix_and_trs.gltf", "nodes[0] has both a matrix (translation by x+1) and scale [2,2,2]",
     "/nodes/0")(edit(lambda d: d["nodes"][0].update(
         matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1], scale=[2, 2, 2])))
case("node_matrix_shear.gltf", "nodes[0].matrix has a shear (column 1 is (0.5,1,0,0)): not decomposable to TRS",
     "/nodes/0/matrix")(edit(lambda d: d["nodes"][0].update(
         matrix=[1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])))
case("node_matrix_projective.gltf", "nodes[0].matrix has a projective bottom row (0.5,0,0,1)",
     "/nodes/0/matrix")(edit(lambda d: d["nodes"][0].update(
         matrix=[1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])))
case("node_rotation_non_unit.gltf", "nodes[0].rotation is [0,0,1,1] (length sqrt 2)",
     "/nodes/0/rotation")(edit(lambda d: d["nodes"][0].update(rotation=[0, 0, 1, 1])))

# ---- references out of range ----------------------------------------------------------------

case("camera_index_out_of_range.gltf", "nodes[0].camera is 0; there are no cameras",
     "/nodes/0/camera")(edit(lambda d: d["nodes"][0].update(camera=0)))
case("skin_index_out_of_range.gltf", "nodes[0].skin is 0; there are no skins",
     "/nodes/0/skin")(edit(lambda d: d["nodes"][0].update(skin=0)))
@case("skin_joint_out_of_range.gltf", "skins[0].joints[1] is 9; there are three nodes", "/skins/0/joints/1")
def _():
    doc, blob = skinned([0, 1, 0, 0], [0.75, 0.25, 0, 0])
    doc["skins"][0]["joints"][1] = 9
    return gltf_bytes(doc, blob)


@case("skin_skeleton_out_of_range.gltf", "skins[0].skeleton is 9; there are three nodes", "/skins/0/skeleton")
def _():
    doc, blob = skinned([0, 1, 0, 0], [0.75, 0.25, 0, 0])
    doc["skins"][0]["skeleton"] = 9
    return gltf_bytes(doc, blob)


def with_camera(camera):
    """The base document with cameras[0] = camera, on nodes[0]."""
    def mutate(d):
        d["cameras"] = [camera]
        d["nodes"][0]["camera"] = 0
    return edit(mutate)


case("camera_perspective_zfar_below_znear.gltf", "a perspective camera's zfar 0.5 is below its znear 1",
     "/cameras/0/perspective/zfar")(
    with_camera({"type": "perspective", "perspective": {"yfov": 1.0, "znear": 1.0, "zfar": 0.5}}))
case("camera_perspective_yfov_zero.gltf", "a perspective camera's yfov is 0", "/cameras/0/perspective/yfov")(
    with_camera({"type": "perspective", "perspective": {"yfov": 0, "znear": 0.1}}))
case("camera_orthographic_xmag_zero.gltf", "an orthographic camera's xmag is 0", "/cameras/0/orthographic/xmag")(
    with_camera({"type": "orthographic", "orthographic": {"xmag": 0, "ymag": 1, "znear": 0, "zfar": 1}}))
case("camera_orthographic_zfar_zero.gltf", "an orthographic camera's zfar is 0", "/cameras/0/orthographic/zfar")(
    with_camera({"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0, "zfar": 0}}))

case("mesh_index_out_of_range.gltf", "nodes[0].mesh is 5; there is one mesh",
     "/nodes/0/mesh")(edit(lambda d: d["nodes"][0].update(mesh=5)))
case("node_index_out_of_range.gltf", "scenes[0].nodes is [4]; there is one node",
     "/scenes/0/nodes/0")(edit(lambda d: d["scenes"][0].update(nodes=[4])))
case("scene_index_out_of_range.gltf", "scene is 2; there is one scene",
     "/scene")(edit(lambda d: d.update(scene=2)))
case("accessor_index_out_of_range.gltf", "meshes[0].primitives[0].attributes.NORMAL is 9; there are 2 accessors",
     "/meshes/0/primitives/0/attributes/NORMAL")(
    edit(lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(NORMAL=9)))

# ---- asset and versions ---------------------------------------------------------------------

case("asset_version_3_0.gltf", "asset.version is \"3.0\"",
     "/asset/version")(edit(lambda d: d["asset"].update(version="3.0")))
case("asset_min_version_2_1.gltf", "asset.minVersion \"2.1\" with version \"2.0\"",
     "/asset/minVersion")(edit(lambda d: d["asset"].update(minVersion="2.1")))
case("asset_missing.gltf", "no asset object", "/asset")(edit(lambda d: d.pop("asset")))
case("gltf_1_0_version.gltf", "the 2.0 document but asset.version \"1.0\"",
     "/asset/version")(edit(lambda d: d["asset"].update(version="1.0")))


@case("gltf_1_0_layout.gltf",
      "a glTF 1.0 document: objects keyed by id instead of arrays, string references, asset.version \"1.0\"", "/")
def _():
    blob = TRI_POSITIONS + TRI_INDICES
    doc = {
        "asset": {"version": "1.0", "generator": GENERATOR},
        "scene": "defaultScene",
        "scenes": {"defaultScene": {"nodes": ["node0"]}},
        "nodes": {"node0": {"meshes": ["mesh0"]}},
        "meshes": {"mesh0": {"primitives": [{"attributes": {"POSITION": "position"}, "indices": "indices",
                                             "mode": 4}]}},
        "accessors": {
            "position": {"bufferView": "vertices", "byteOffset": 0, "byteStride": 12, "componentType": FLOAT,
                         "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            "indices": {"bufferView": "elements", "byteOffset": 0, "componentType": USHORT, "count": 3,
                        "type": "SCALAR"},
        },
        "bufferViews": {
            "vertices": {"buffer": "data", "byteOffset": 0, "byteLength": 36, "target": ARRAY_BUFFER},
            "elements": {"buffer": "data", "byteOffset": 36, "byteLength": 6, "target": ELEMENT_ARRAY_BUFFER},
        },
        "buffers": {"data": {"uri": data_uri(blob), "byteLength": len(blob), "type": "arraybuffer"}},
    }
    return gltf_bytes(doc)


# ---- extensions -----------------------------------------------------------------------------

case("extension_required_not_used.gltf",
     "extensionsRequired [\"KHR_materials_unlit\"] with no extensionsUsed",
     "/extensionsRequired/0")(edit(lambda d: d.update(extensionsRequired=["KHR_materials_unlit"])))


def _draco(d):
    d["extensionsUsed"] = ["KHR_draco_mesh_compression"]
    d["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    d["meshes"][0]["primitives"][0]["extensions"] = {
        "KHR_draco_mesh_compression": {"bufferView": 1, "attributes": {"POSITION": 0}}}


case("extension_required_draco.gltf",
     "extensionsRequired KHR_draco_mesh_compression; the primitive carries the "
     "extension object (its 'compressed' data is not real Draco)", "/extensionsRequired/0")(edit(_draco))


def _meshopt(d):
    d["extensionsUsed"] = ["EXT_meshopt_compression"]
    d["extensionsRequired"] = ["EXT_meshopt_compression"]
    d["bufferViews"][0]["extensions"] = {"EXT_meshopt_compression": {
        "buffer": 0, "byteOffset": 0, "byteLength": 36, "byteStride": 12, "count": 3, "mode": "ATTRIBUTES"}}


case("extension_required_meshopt.gltf",
     "extensionsRequired EXT_meshopt_compression on bufferViews[0]; the data "
     "is not really compressed", "/extensionsRequired/0")(edit(_meshopt))

# ---- images ---------------------------------------------------------------------------------


@case("valid_image_png.gltf", "positive control: images[0] is a 1x1 PNG in a bufferView, mimeType image/png")
def _():
    doc, blob = base()
    return gltf_bytes(*with_image(doc, blob, png_1x1(), "image/png"))


@case("image_png_mime_on_jpeg.gltf", "images[0] has mimeType image/png but its bytes are a JPEG", "/images/0")
def _():
    doc, blob = base()
    return gltf_bytes(*with_image(doc, blob, jpeg_8x8(), "image/png"))


@case("image_gif.gltf", "images[0] is a GIF with mimeType image/gif (glTF allows PNG and JPEG only)",
      "/images/0/mimeType")
def _():
    doc, blob = base()
    return gltf_bytes(*with_image(doc, blob, gif_1x1(), "image/gif"))


@case("valid_image_jpeg.gltf", "positive control: the JPEG of image_png_mime_on_jpeg with mimeType image/jpeg")
def _():
    doc, blob = base()
    return gltf_bytes(*with_image(doc, blob, jpeg_8x8(), "image/jpeg"))


# ---- GLB container --------------------------------------------------------------------------


def _glb_parts():
    doc, blob = base()
    return json_chunk(glb_doc(doc, blob)), bin_chunk(blob)


@case("glb_duplicate_json_chunk.glb", "chunks JSON, BIN, JSON (the same JSON twice)", "")
def _():
    j, b = _glb_parts()
    return glb_bytes([j, b, j])


@case("glb_duplicate_bin_chunk.glb", "chunks JSON, BIN, BIN (the same BIN twice)", "")
def _():
    j, b = _glb_parts()
    return glb_bytes([j, b, b])


@case("glb_bin_chunk_not_second.glb",
      "chunks JSON, an unknown chunk type 0x54584554 (4 bytes), BIN: the BIN chunk is third", "")
def _():
    j, b = _glb_parts()
    return glb_bytes([j, glb_chunk(0x54584554, b"\0\0\0\0"), b])


@case("glb_bin_chunk_first.glb", "chunks BIN, JSON: the first chunk is not JSON", "")
def _():
    j, b = _glb_parts()
    return glb_bytes([b, j])


@case("glb_trailing_bytes_in_length.glb",
      "4 zero bytes after the last chunk, counted in the header's length (a cut-off chunk header)", "")
def _():
    j, b = _glb_parts()
    return glb_bytes([j, b, b"\0\0\0\0"])


# ---- accessor data --------------------------------------------------------------------------

case("accessor_max_wrong.gltf", "POSITION max is [2,1,0]; the data's maximum is [1,1,0]",
     "/accessors/0/max/0")(edit(lambda d: d["accessors"][0].update(max=[2, 1, 0])))
case("position_without_min_max.gltf", "POSITION accessor has no min and no max",
     "/accessors/0")(edit(lambda d: [d["accessors"][0].pop("min"), d["accessors"][0].pop("max")]))


@case("index_out_of_range.gltf", "the index data is 0, 1, 7; POSITION has 3 vertices",
      "/meshes/0/primitives/0/indices")
def _():
    doc, blob = base(TRI_POSITIONS, u16(0, 1, 7))
    return gltf_bytes(doc, blob)


def _with_normals(normals, count):
    def build():
        doc, blob = base()
        b = Blob()
        b.data = blob
        off = b.add(normals)
        doc["bufferViews"].append({"buffer": 0, "byteOffset": off, "byteLength": len(normals),
                                   "target": ARRAY_BUFFER})
        doc["accessors"].append({"bufferView": 2, "componentType": FLOAT, "count": count, "type": "VEC3"})
        doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2
        doc["buffers"][0]["byteLength"] = len(b.data)
        return gltf_bytes(doc, b.data)
    return build


case("valid_normals.gltf", "positive control: unit NORMAL (0,0,1) on the three vertices")(
    _with_normals(f32(0, 0, 1, 0, 0, 1, 0, 0, 1), 3))
case("attribute_counts_differ.gltf", "NORMAL has count 2 (unit normals), POSITION has count 3",
     "/meshes/0/primitives/0/attributes/NORMAL")(_with_normals(f32(0, 0, 1, 0, 0, 1), 2))
case("normal_not_unit_length.gltf", "NORMAL is (0,0,2) on the three vertices",
     "/meshes/0/primitives/0/attributes/NORMAL")(_with_normals(f32(0, 0, 2, 0, 0, 2, 0, 0, 2), 3))


# ---- unused or undecodable objects (the validator calls these files valid) -------------------

case("valid_unused_accessor_unknown_type.gltf",
     "accessors[2] (no bufferView, used by nothing) has type \"VEC5\", which glTF does not define")(
    edit(lambda d: d["accessors"].append({"componentType": FLOAT, "count": 1, "type": "VEC5"})))


@case("valid_unused_image_unrecognised_format.gltf",
      "images[0] (image/png, in a bufferView, used by no texture) holds 16 bytes that are no image format")
def _():
    doc, blob = base()
    doc, blob = with_image(doc, blob, b"not an image!!!!", "image/png")
    del doc["textures"]
    return gltf_bytes(doc, blob)


def _unused_mesh_indices_without_view(d):
    d["accessors"].append({"componentType": USHORT, "count": 3, "type": "SCALAR"})
    d["meshes"].append({"primitives": [{"attributes": {"POSITION": 0}, "indices": 2}]})


case("valid_unused_mesh_indices_without_buffer_view.gltf",
     "meshes[1] (used by no node) has indices accessors[2] without a bufferView (all zeros)")(
    edit(_unused_mesh_indices_without_view))


def png_undecodable():
    """A 1x1 PNG whose header is right and whose IDAT is not zlib data."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    ihdr = struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", b"\x01\x02\x03\x04") + chunk(b"IEND", b"")


@case("valid_texture_image_not_decodable.gltf",
      "the base colour texture's images[0] is a PNG with a right header and IDAT bytes that are not zlib data")
def _():
    doc, blob = base()
    doc, blob = with_image(doc, blob, png_undecodable(), "image/png")
    doc["accessors"].append({"componentType": FLOAT, "count": 3, "type": "VEC2"})
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
    doc["meshes"][0]["primitives"][0]["material"] = 0
    doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    return gltf_bytes(doc, blob)


def _animation_times_without_view(d):
    d["accessors"] += [{"componentType": FLOAT, "count": 2, "type": "SCALAR", "min": [0], "max": [0]},
                       {"componentType": FLOAT, "count": 2, "type": "VEC3"}]
    d["animations"] = [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                        "samplers": [{"input": 2, "output": 3}]}]


case("valid_animation_times_without_buffer_view.gltf",
     "animations[0]'s key times are accessors[2] without a bufferView (0, 0: not increasing, so not sampled)")(
    edit(_animation_times_without_view))

# ---- JSON types of what quatview reads ------------------------------------------------------

case("json_name_not_string.gltf", "scenes[0].name is the number 42", "/scenes/0/name")(
    edit(lambda d: d["scenes"][0].update(name=42)))


def _extension_not_object(d):
    d["accessors"].append({"componentType": FLOAT, "count": 3, "type": "VEC2"})
    d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
    d["meshes"][0]["primitives"][0]["material"] = 0
    d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {
        "index": 0, "extensions": {"KHR_texture_transform": "Not an object"}}}}]
    d["extensionsUsed"] = ["KHR_texture_transform"]


@case("extension_not_object.gltf",
      "the base colour texture's extensions.KHR_texture_transform is the string \"Not an object\"",
      "/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform")
def _():
    doc, blob = base()
    doc, blob = with_image(doc, blob, png_1x1(), "image/png")
    _extension_not_object(doc)
    return gltf_bytes(doc, blob)

def _light_intensity_string(d):
    d["extensionsUsed"] = ["KHR_lights_punctual"]
    d["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": "bright"}]}}
    d["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 0}}})
    d["scenes"][0]["nodes"].append(1)


case("json_light_intensity_string.gltf", "KHR_lights_punctual lights[0].intensity is the string \"bright\"",
     "/extensions/KHR_lights_punctual/lights/0/intensity")(edit(_light_intensity_string))


def _material_extension(extension, properties):
    """The base triangle drawn with a material carrying one extension object."""
    def mutate(d):
        d["meshes"][0]["primitives"][0]["material"] = 0
        d["materials"] = [{"extensions": {extension: properties}}]
        d["extensionsUsed"] = [extension]
    return edit(mutate)


case("extension_property_wrong_type.gltf", "KHR_materials_clearcoat.clearcoatFactor is the string \"a\"",
     "/materials/0/extensions/KHR_materials_clearcoat/clearcoatFactor")(
    _material_extension("KHR_materials_clearcoat", {"clearcoatFactor": "a"}))
case("extension_colour_out_of_range.gltf", "KHR_materials_sheen.sheenColorFactor is [2, 0, 0] (each within 0..1)",
     "/materials/0/extensions/KHR_materials_sheen/sheenColorFactor/0")(
    _material_extension("KHR_materials_sheen", {"sheenColorFactor": [2, 0, 0]}))
case("extension_ior_below_one.gltf", "KHR_materials_ior.ior is 0.5 (0, or at least 1)",
     "/materials/0/extensions/KHR_materials_ior/ior")(_material_extension("KHR_materials_ior", {"ior": 0.5}))
case("valid_diffuse_transmission_out_of_range.gltf",
     "KHR_materials_diffuse_transmission.diffuseTransmissionFactor is 2: outside its schema, but the validator "
     "does not read this extension (quatview warns and draws without it)")(
    _material_extension("KHR_materials_diffuse_transmission", {"diffuseTransmissionFactor": 2}))
case("json_number_array_element_wrong_type.gltf", "nodes[0].translation is [0, \"a\", 0]",
     "/nodes/0/translation")(edit(lambda d: d["nodes"][0].update(translation=[0, "a", 0])))
case("extensions_used_empty.gltf", "extensionsUsed is an empty array", "/extensionsUsed")(
    edit(lambda d: d.update(extensionsUsed=[])))


def _texture(d, info):
    d["meshes"][0]["primitives"][0]["material"] = 0
    d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": info}}]


@case("texture_transform_offset_wrong_length.gltf", "KHR_texture_transform.offset has one number, not two",
      "/materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/offset")
def _():
    doc, blob = base()
    doc, blob = with_image(doc, blob, png_1x1(), "image/png")
    doc["accessors"].append({"componentType": FLOAT, "count": 3, "type": "VEC2"})
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = len(doc["accessors"]) - 1
    _texture(doc, {"index": 0, "extensions": {"KHR_texture_transform": {"offset": [1]}}})
    doc["extensionsUsed"] = ["KHR_texture_transform"]
    return gltf_bytes(doc, blob)


@case("texture_without_texcoord.gltf", "the base colour texture reads TEXCOORD_0, which the primitive does not have",
      "/meshes/0/primitives/0/material")
def _():
    doc, blob = base()
    doc, blob = with_image(doc, blob, png_1x1(), "image/png")
    _texture(doc, {"index": 0})
    return gltf_bytes(doc, blob)


# ---- skins and morph weights ----------------------------------------------------------------


def skinned(joints, weights, joint_count=2):
    """The base triangle skinned: JOINTS_0 (UNSIGNED_BYTE) and WEIGHTS_0 (FLOAT) of every vertex as
    given, a skin of `joint_count` joint nodes."""
    doc, _unused = base()
    b = Blob()
    pos = b.add(TRI_POSITIONS)
    idx = b.add(TRI_INDICES)
    j = b.add(bytes(joints * 3))
    w = b.add(f32(*(weights * 3)))
    doc["bufferViews"] = [
        {"buffer": 0, "byteOffset": pos, "byteLength": 36, "target": ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": idx, "byteLength": 6, "target": ELEMENT_ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": j, "byteLength": 12, "target": ARRAY_BUFFER},
        {"buffer": 0, "byteOffset": w, "byteLength": 48, "target": ARRAY_BUFFER},
    ]
    doc["accessors"] += [
        {"bufferView": 2, "componentType": UBYTE, "count": 3, "type": "VEC4"},
        {"bufferView": 3, "componentType": FLOAT, "count": 3, "type": "VEC4"},
    ]
    doc["meshes"][0]["primitives"][0]["attributes"].update({"JOINTS_0": 2, "WEIGHTS_0": 3})
    # The joints a chain (nodes[1] the root, each the parent of the next): a skin's joints need a common root.
    doc["nodes"] = [{"mesh": 0, "skin": 0}] + [{"name": "joint%d" % i} for i in range(joint_count)]
    for i in range(1, joint_count):
        doc["nodes"][i]["children"] = [i + 1]
    doc["scenes"][0]["nodes"] = [0, 1]
    doc["skins"] = [{"joints": list(range(1, joint_count + 1))}]
    doc["buffers"] = [{"byteLength": len(b.data)}]
    return doc, b.data


@case("valid_skin_two_joints.gltf", "positive control: every vertex 0.75 joint 0, 0.25 joint 1 (two joints)")
def _():
    return gltf_bytes(*skinned([0, 1, 0, 0], [0.75, 0.25, 0, 0]))


@case("joints_index_duplicate.gltf", "JOINTS_0 is (1, 1, 0, 0) with weights (0.5, 0.5, 0, 0): joint 1 twice",
      "/meshes/0/primitives/0/attributes/JOINTS_0")
def _():
    return gltf_bytes(*skinned([1, 1, 0, 0], [0.5, 0.5, 0, 0]))


@case("joints_index_out_of_range.gltf", "JOINTS_0 is (2, 0, 0, 0) with weight 1; the skin has joints 0 and 1",
      "/meshes/0/primitives/0/attributes/JOINTS_0")
def _():
    return gltf_bytes(*skinned([2, 0, 0, 0], [1, 0, 0, 0]))


@case("weights_negative.gltf", "WEIGHTS_0 is (1.5, -0.5, 0, 0): a negative weight",
      "/meshes/0/primitives/0/attributes/WEIGHTS_0")
def _():
    return gltf_bytes(*skinned([0, 1, 0, 0], [1.5, -0.5, 0, 0]))


@case("weights_not_normalized.gltf", "WEIGHTS_0 is (0.5, 0.25, 0, 0): the sum is 0.75, not 1",
      "/meshes/0/primitives/0/attributes/WEIGHTS_0")
def _():
    return gltf_bytes(*skinned([0, 1, 0, 0], [0.5, 0.25, 0, 0]))


def _skin_without_joints_data(d):
    d["nodes"] = [{"mesh": 0, "skin": 0}, {"name": "joint"}]
    d["scenes"][0]["nodes"] = [0, 1]
    d["skins"] = [{"joints": [1]}]


case("node_skin_with_non_skinned_mesh.gltf",
     "nodes[0] has skin 0, but its mesh has no JOINTS_0 or WEIGHTS_0", "/nodes/0")(edit(_skin_without_joints_data))


@case("node_skin_no_scene.gltf",
      "the skinned nodes[0] is in scenes[0]; its skin's joint nodes[1] is in no scene", "/nodes/0")
def _():
    doc, blob = skinned([0, 0, 0, 0], [1, 0, 0, 0], joint_count=1)
    doc["scenes"][0]["nodes"] = [0]
    return gltf_bytes(doc, blob)


def _node_weights_invalid(d):
    d["nodes"][0]["weights"] = [0.5]


case("node_weights_invalid.gltf", "nodes[0].weights is [0.5]; its mesh has no morph targets",
     "/nodes/0/weights")(edit(_node_weights_invalid))

# ---- index and vertex data ------------------------------------------------------------------


@case("index_equal_to_vertex_count.gltf", "the index data is 0, 1, 3; POSITION has 3 vertices (0-2)",
      "/meshes/0/primitives/0/indices")
def _():
    doc, blob = base(TRI_POSITIONS, u16(0, 1, 3))
    return gltf_bytes(doc, blob)


@case("vertex_not_finite.gltf", "POSITION's second vertex is (NaN, 0, 0); min and max are those of the others",
      "/accessors/0")
def _():
    doc, blob = base(f32(0, 0, 0, float("nan"), 0, 0, 0, 1, 0))
    doc["accessors"][0]["max"] = [0, 1, 0]
    return gltf_bytes(doc, blob)


@case("normal_not_finite.gltf", "NORMAL (no min or max: only the finite check reads it) has an infinite component",
      "/accessors/2")
def _():
    doc, blob = base()
    blob = pad4(blob)
    normals = f32(0, 0, 1, 0, 0, 1, 0, float("inf"), 1)
    doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(normals),
                               "target": ARRAY_BUFFER})
    doc["accessors"].append({"bufferView": 2, "componentType": FLOAT, "count": 3, "type": "VEC3"})
    doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2
    doc["buffers"][0]["byteLength"] = len(blob + normals)
    return gltf_bytes(doc, blob + normals)


# ---- attribute semantics and formats (glTF 3.7.2.1, 3.7.2.2, KHR_mesh_quantization) -------------
# Each adds one attribute (or morph target) to the base triangle: an accessor of the given format
# without a bufferView (zeros), so only its format and name matter.

BYTE, SHORT = 5120, 5122


def with_attribute(semantic, component_type, kind, normalized=False, target=False):
    def build():
        doc, blob = base()
        accessor = {"componentType": component_type, "count": 3, "type": kind}
        if normalized:
            accessor["normalized"] = True
        doc["accessors"].append(accessor)
        primitive = doc["meshes"][0]["primitives"][0]
        if target:
            primitive["targets"] = [{semantic: 2}]
        else:
            primitive["attributes"][semantic] = 2
        return gltf_bytes(doc, blob)
    return build


case("attribute_format_texcoord_vec3.gltf", "TEXCOORD_0 is VEC3 FLOAT (VEC2 expected)",
     "/meshes/0/primitives/0/attributes/TEXCOORD_0")(with_attribute("TEXCOORD_0", FLOAT, "VEC3"))
case("attribute_format_joints_normalized.gltf", "JOINTS_0 is normalized UNSIGNED_BYTE (joint indices are not)",
     "/meshes/0/primitives/0/attributes/JOINTS_0")(with_attribute("JOINTS_0", UBYTE, "VEC4", normalized=True))
case("attribute_format_normal_short_unquantized.gltf",
     "NORMAL is normalized SHORT in a file without KHR_mesh_quantization (FLOAT only)",
     "/meshes/0/primitives/0/attributes/NORMAL")(with_attribute("NORMAL", SHORT, "VEC3", normalized=True))
case("attribute_format_texcoord2_vec3.gltf", "TEXCOORD_2 (which nothing draws) is VEC3 FLOAT",
     "/meshes/0/primitives/0/attributes/TEXCOORD_2")(
    lambda: _texcoord2_vec3())
case("attribute_format_target_normal_short_unquantized.gltf",
     "a morph target's NORMAL is normalized SHORT in a file without KHR_mesh_quantization",
     "/meshes/0/primitives/0/targets/0/NORMAL")(
    lambda: _with_normals(with_attribute("NORMAL", SHORT, "VEC3", normalized=True, target=True)))
case("valid_quantized_attributes.gltf",
     "KHR_mesh_quantization: NORMAL normalized BYTE, TEXCOORD_0 UNSIGNED_SHORT (not normalized)")(
    lambda: _quantized_attributes())
case("valid_quantized_morph_target_positions.gltf",
     "KHR_mesh_quantization: a morph target's POSITION deltas are SHORT, not normalized (0,0,0 0,0,0 0,1,0), "
     "each padded to 8 bytes")(
    lambda: _quantized_morph_target())
case("morph_target_packed_unaligned.gltf",
     "the same deltas tightly packed: 6-byte elements, not aligned to 4 bytes (drawn all the same)",
     "/meshes/0/primitives/0/targets/0/POSITION")(lambda: _quantized_morph_target(packed=True))
case("attribute_name_invalid.gltf", "an attribute named TEXCOORD_01 (a set has no leading zero)",
     "/meshes/0/primitives/0/attributes/TEXCOORD_01")(with_attribute("TEXCOORD_01", FLOAT, "VEC2"))
case("attribute_sets_not_continuous.gltf", "TEXCOORD_1 without TEXCOORD_0",
     "/meshes/0/primitives/0/attributes")(with_attribute("TEXCOORD_1", FLOAT, "VEC2"))
case("attribute_weights_without_joints.gltf", "WEIGHTS_0 without JOINTS_0",
     "/meshes/0/primitives/0/attributes")(with_attribute("WEIGHTS_0", FLOAT, "VEC4"))
case("morph_target_without_base_attribute.gltf", "a morph target moves TANGENT, which the primitive does not have",
     "/meshes/0/primitives/0/targets/0/TANGENT")(with_attribute("TANGENT", FLOAT, "VEC3", target=True))
case("morph_target_position_without_bounds.gltf", "a morph target's POSITION accessor has no min and max",
     "/meshes/0/primitives/0/targets/0/POSITION")(with_attribute("POSITION", FLOAT, "VEC3", target=True))
case("extensions_used_not_array.gltf", "extensionsUsed is the string \"KHR_mesh_quantization\", not an array",
     "/extensionsUsed")(edit(lambda d: d.update({"extensionsUsed": "KHR_mesh_quantization"})))
case("quantization_not_required.gltf", "KHR_mesh_quantization in extensionsUsed but not in extensionsRequired",
     "/extensionsUsed/0")(edit(lambda d: d.update({"extensionsUsed": ["KHR_mesh_quantization"]})))
case("valid_normal_texture_without_tangents.gltf",
     "a normal texture on a primitive without TANGENT (the validator warns: tangents are generated)")(
    lambda: _normal_mapped({"normalTexture": {"index": 0}}))
case("clearcoat_normal_texture_without_tangent_space.gltf",
     "a clearcoat normal texture, no core normal texture, no TANGENT: nothing to generate a tangent space by",
     "/meshes/0/primitives/0/material")(
    lambda: _normal_mapped({"extensions": {"KHR_materials_clearcoat": {"clearcoatFactor": 1,
                                                                       "clearcoatNormalTexture": {"index": 0}}}},
                           ["KHR_materials_clearcoat"]))
case("valid_lines_odd_count.gltf", "a LINES primitive of three indices (the validator warns: not whole lines)")(
    edit(lambda d: d["meshes"][0]["primitives"][0].update({"mode": 1})))
case("valid_skinned_mesh_without_skin.gltf",
     "JOINTS_0 and WEIGHTS_0 on a node without a skin (the validator warns)")(
    lambda: _skinned_without_skin())


def _texcoord2_vec3():
    doc, blob = base()
    doc["accessors"] += [{"componentType": FLOAT, "count": 3, "type": "VEC2"}] * 2 + [
        {"componentType": FLOAT, "count": 3, "type": "VEC3"}]
    doc["meshes"][0]["primitives"][0]["attributes"].update({"TEXCOORD_0": 2, "TEXCOORD_1": 3, "TEXCOORD_2": 4})
    return gltf_bytes(doc, blob)


def _with_normals(build):
    doc = json.loads(build())
    doc["accessors"].append({"componentType": FLOAT, "count": 3, "type": "VEC3"})
    doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = len(doc["accessors"]) - 1
    return gltf_bytes(doc)


def _quantized_attributes():
    doc, blob = base()
    doc["accessors"] += [{"componentType": BYTE, "count": 3, "type": "VEC3", "normalized": True},
                         {"componentType": USHORT, "count": 3, "type": "VEC2"}]
    doc["meshes"][0]["primitives"][0]["attributes"].update({"NORMAL": 2, "TEXCOORD_0": 3})
    doc["extensionsUsed"] = ["KHR_mesh_quantization"]
    doc["extensionsRequired"] = ["KHR_mesh_quantization"]
    return gltf_bytes(doc, blob)


def _quantized_morph_target(packed=False):
    doc, blob = base()
    blob = pad4(blob)
    if packed:
        deltas = struct.pack("<9h", 0, 0, 0, 0, 0, 0, 0, 1, 0) + b"\0\0"
        doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": 18})
    else:
        deltas = struct.pack("<12h", 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0)  # each padded to 8 bytes
        doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": 24, "byteStride": 8,
                                   "target": ARRAY_BUFFER})
    doc["accessors"].append({"bufferView": 2, "componentType": SHORT, "count": 3, "type": "VEC3",
                             "min": [0, 0, 0], "max": [0, 1, 0]})
    doc["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 2}]
    doc["meshes"][0]["weights"] = [0.5]
    doc["buffers"][0]["byteLength"] = len(blob + deltas)
    doc["extensionsUsed"] = ["KHR_mesh_quantization"]
    doc["extensionsRequired"] = ["KHR_mesh_quantization"]
    return gltf_bytes(doc, blob + deltas)


def _normal_mapped(material, extensions=None):
    doc, blob = base()
    doc["accessors"] += [{"componentType": FLOAT, "count": 3, "type": "VEC2"}]
    doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
    doc["meshes"][0]["primitives"][0]["material"] = 0
    doc["materials"] = [material]
    doc["textures"] = [{"source": 0}]
    doc["images"] = [{"uri": data_uri(png_1x1(), "image/png")}]
    if extensions:
        doc["extensionsUsed"] = extensions
    return gltf_bytes(doc, blob)


def _skinned_without_skin():
    doc, blob = skinned([0, 0, 0, 0], [1, 0, 0, 0], joint_count=1)
    del doc["nodes"][0]["skin"]
    del doc["skins"]
    return gltf_bytes(doc, blob)


# --------------------------------------------------------------------------------------------
# Output


def build_all():
    """{file name: bytes} for every case, in CASES order."""
    out = {}
    for name, _point, _where, fn in CASES:
        data = fn()
        if name in out:
            raise SystemExit("duplicate case name " + name)
        out[name] = data
    return out


def verdict_text(entry, pointers=False):
    """'valid' or the error codes (and warnings) of one expected.json entry, for the tables.

    With pointers, each error code is followed by the validator's pointer(s) for it."""
    if entry is None:
        return "(not recorded)"
    if not pointers:
        errors = sorted({m["code"] for m in entry["messages"] if m["severity"] == 0})
    else:
        where = {}
        for m in entry["messages"]:
            if m["severity"] == 0:
                where.setdefault(m["code"], set()).add(m["pointer"] or '""')
        errors = ["%s at `%s`" % (code, "`, `".join(sorted(ps))) for code, ps in sorted(where.items())]
    warnings = sorted({m["code"] for m in entry["messages"] if m["severity"] == 1})
    text = "**error**: " + "; ".join(errors) if errors else "valid"
    if warnings:
        text += " (warning: " + ", ".join(warnings) + ")"
    return text


def case_table(expected):
    rows = ["| file | the one point it makes | Khronos validator: errors at their JSON pointers |",
            "| ---- | ---------------------- | ------------------------------------------------ |"]
    for name, point, _where, _fn in CASES:
        entry = expected.get(name) if expected else None
        rows.append("| `%s` | %s | %s |" % (name, point.replace("|", "\\|"), verdict_text(entry, pointers=True)))
    return "\n".join(rows) + "\n"


BEGIN, END = "<!-- CASES BEGIN (generated by make_cases.py) -->", "<!-- CASES END -->"


def update_readme(expected, readme=README):
    if not os.path.exists(readme):
        return
    with open(readme, encoding="utf-8") as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        return
    new = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END),
                 lambda _m: BEGIN + "\n" + case_table(expected) + END, text, flags=re.S)
    if new != text:
        with open(readme, "w", encoding="utf-8") as f:
            f.write(new)


def load_expected(out_dir):
    path = os.path.join(out_dir, "expected.json")
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)["files"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=DEFAULT_OUT, help="output folder (default: tests/data/validation)")
    args = parser.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    files = build_all()
    for existing in sorted(os.listdir(args.out)):
        if existing.endswith((".gltf", ".glb", ".bin")) and existing not in files:
            os.remove(os.path.join(args.out, existing))
            print("removed stale", existing)
    for name, data in files.items():
        with open(os.path.join(args.out, name), "wb") as f:
            f.write(data)
    if os.path.abspath(args.out) == os.path.abspath(DEFAULT_OUT):
        update_readme(load_expected(args.out))
    print("wrote %d files to %s" % (len(files), os.path.relpath(args.out)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
