"""Hostile models: containment of every URI, budgets checked before allocating, bad JSON and containers.

Every model lives in the sandbox's `model/` folder; `secret.bin` / `secret.png` beside that folder stand
for any file the model must never reach (their bytes must never be printed, and strace proves they are
never opened or even examined)."""
import base64
import json
import os
import struct
import zlib

from hostile import Case

SECRET = b"root:x:0:0:root:/root:/bin/bash\n" * 4   # what /etc/passwd would give away
SECRET_TEXT = "root:x:0:0"

TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def gltf(buffers=None, images=None, extra=None, mesh=True):
    """A one-triangle glTF whose buffer 0 is `buffers[0]` (dict), plus anything in `extra`."""
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}] if mesh else [{}]}
    if mesh:
        doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0}}]}]
        doc["accessors"] = [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                             "min": [0, 0, 0], "max": [1, 1, 0]}]
        doc["bufferViews"] = [{"buffer": 0, "byteLength": 36}]
    doc["buffers"] = buffers if buffers is not None else [{"byteLength": 36, "uri": data_uri(TRIANGLE)}]
    if images is not None:
        doc["images"] = images
        doc["textures"] = [{"source": 0}]
        doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        doc["meshes"][0]["primitives"][0]["material"] = 0
    if extra:
        doc.update(extra)
    return json.dumps(doc)


def data_uri(data, mime="application/octet-stream"):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode())


def png(width, height, rows=None):
    """An RGBA8 PNG; rows default to all zeros (compressing ~1000:1: a decompression bomb)."""
    raw = rows if rows is not None else b"\0" * ((width * 4 + 1) * height)
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def outside(name):
    return {name: SECRET}


def uri_case(name, uri, reason, **kwargs):
    files = {"model/m.gltf": gltf([{"byteLength": 36, "uri": uri}]), "secret.bin": SECRET}
    files.update(kwargs.pop("files", {}))
    return Case(name, ["info", "model/m.gltf"], exit=2, files=files, forbidden=["secret.bin"],
                not_in_output=[SECRET_TEXT], stderr=r"^quatview: error: model/m\.gltf: buffers\[0\]\.uri: " + reason,
                **kwargs)


def absolute_uri(root):
    (root / "model" / "m.gltf").write_text(gltf([{"byteLength": 36, "uri": str(root / "secret.bin")}]))


def file_scheme(root):
    (root / "model" / "m.gltf").write_text(gltf([{"byteLength": 36, "uri": "file://" + str(root / "secret.bin")}]))


def symlink_inside(root):
    os.symlink("../secret.bin", root / "model" / "link.bin")


def symlink_to_device(root):
    os.symlink("/dev/zero", root / "model" / "zero.bin")


def fifo_buffer(root):
    os.mkfifo(root / "model" / "fifo.bin")


def fifo_model(root):
    os.mkfifo(root / "model.gltf")


def strip_shared_accessor():
    """146 KB: 2,000 primitives share one 10,000-index strip accessor (20 million triangles drawn)."""
    count = 10000
    indices = struct.pack("<%dI" % count, *[i % 3 for i in range(count)])
    doc = json.loads(gltf([{"byteLength": 36 + len(indices), "uri": "m.bin"}]))
    doc["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": len(indices)})
    doc["accessors"].append({"bufferView": 1, "componentType": 5125, "count": count, "type": "SCALAR"})
    doc["meshes"][0]["primitives"] = [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 5}] * 2000
    return json.dumps(doc), TRIANGLE + indices


STRIP_JSON, STRIP_BIN = strip_shared_accessor()


def glb(json_text, bin_chunk=None, declared=None, extra=b"", extra_chunks=()):
    body = json_text.encode()
    body += b" " * (-len(body) % 4)
    chunks = struct.pack("<II", len(body), 0x4E4F534A) + body
    if bin_chunk is not None:
        chunks += struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk
    for kind, data in extra_chunks:
        chunks += struct.pack("<II", len(data), kind) + data
    length = declared if declared is not None else 12 + len(chunks)
    return struct.pack("<III", 0x46546C67, 2, length) + chunks + extra


CASES = [
    # Containment: a URI never leads outside the model's folder, whatever its spelling.
    uri_case("uri_parent_dir", "../secret.bin", r"\"\.\./secret\.bin\" leads outside the model's folder"),
    uri_case("uri_percent_encoded_parent", "%2e%2e/secret.bin", r"\"%2e%2e/secret\.bin\" leads outside"),
    uri_case("uri_percent_encoded_slash", "..%2fsecret.bin", r"\"\.\.%2fsecret\.bin\" leads outside"),
    uri_case("uri_symlink_inside_folder", "link.bin", r"\"link\.bin\" leads outside", setup=symlink_inside),
    uri_case("uri_symlink_to_device", "zero.bin", r"\"zero\.bin\" leads outside", setup=symlink_to_device),
    uri_case("uri_absolute_path", "placeholder", r"\"/[^\"]*\" is an absolute path", setup=absolute_uri),
    uri_case("uri_file_scheme", "placeholder", r"\"file://[^\"]*\" has the scheme \"file:\"", setup=file_scheme),
    uri_case("uri_http_scheme", "http://127.0.0.1:9/secret.bin", r"\"http://[^\"]*\" has the scheme \"http:\""),
    uri_case("uri_no_cwd_fallback", "secret.bin", r"\"secret\.bin\" names no file in the model's folder"),
    uri_case("uri_fifo_never_blocks", "fifo.bin", r"cannot read \"fifo\.bin\": cannot open: a FIFO", setup=fifo_buffer),
    uri_case("uri_bad_percent_encoding", "a%zz.bin", r"\"a%zz\.bin\" is not a valid URI"),
    uri_case("uri_very_long", "../" + "a" * 5000 + ".bin", r"\"\.\./a+\.\.\.a+\.bin\" leads outside"),
    # --resource-dir: the named folders are allowed too, and searched, but nothing else is.
    Case("resource_dir_allows_parent", ["info", "model/m.gltf", "--resource-dir", "res"], exit=0, one_line=False,
         files={"model/m.gltf": gltf([{"byteLength": 36, "uri": "../res/tri.bin"}]), "res/tri.bin": TRIANGLE}),
    Case("resource_dir_is_searched", ["info", "model/m.gltf", "--resource-dir", "res"], exit=0, one_line=False,
         files={"model/m.gltf": gltf([{"byteLength": 36, "uri": "tri.bin"}]), "res/tri.bin": TRIANGLE}),
    Case("resource_dir_keeps_others_out", ["info", "model/m.gltf", "--resource-dir", "res"], exit=2,
         files={"model/m.gltf": gltf([{"byteLength": 36, "uri": "../secret.bin"}]), "res/tri.bin": TRIANGLE,
                "secret.bin": SECRET},
         forbidden=["secret.bin"], not_in_output=[SECRET_TEXT],
         stderr=r"\"\.\./secret\.bin\" leads outside the model's folder \(and every --resource-dir\)"),
    Case("image_uri_parent_dir", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": gltf(images=[{"uri": "../secret.png"}]), "secret.png": SECRET},
         forbidden=["secret.png"], not_in_output=[SECRET_TEXT],
         stderr=r"images\[0\]\.uri: \"\.\./secret\.png\" leads outside the model's folder"),
    Case("model_is_fifo", ["render", "model.gltf", "-o", "out.png"], exit=2,
         stderr=r"^quatview: error: model\.gltf: cannot open: a FIFO\n$", setup=fifo_model),
    Case("model_is_directory", ["info", "model"], exit=2, files={"model/x": ""},
         stderr=r"^quatview: error: model: cannot open: a directory\n$"),
    Case("model_is_device", ["info", "/dev/zero"], exit=2,
         stderr=r"^quatview: error: /dev/zero: cannot open: a character device\n$"),
    # Budgets, checked before anything is allocated.
    Case("strip_shared_accessor", ["render", "model/m.gltf", "-o", "out.png"], exit=2,
         files={"model/m.gltf": STRIP_JSON, "model/m.bin": STRIP_BIN},
         stderr=r"meshes\[0\]\.primitives\[\d+\]: its 9998 triangles \(drawn by nodes\[0\]\) would take the model "
                r"past the limit of \d+ triangles \(--limit triangles=N raises it\)"),
    Case("zero_filled_accessor_huge", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": gltf(extra={"accessors": [{"componentType": 5126, "count": 2147483648,
                                                             "type": "VEC3"}]})},
         stderr=r"meshes\[0\]\.primitives\[0\]: its 715827882 triangles \(drawn by nodes\[0\]\) would take the "
                r"model past the limit"),
    Case("png_zlib_bomb_within_budget", ["render", "model/m.gltf", "-o", "out.png", "--size", "64x64"], exit=0,
         files={"model/m.gltf": gltf(images=[{"uri": "bomb.png"}]), "model/bomb.png": lambda: png(8192, 8192)},
         may_change=["out.png"], one_line=False),
    Case("png_zlib_bombs_past_budget", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": gltf(images=[{"uri": "bomb.png"}, {"uri": "bomb.png"}],
                                     extra={"textures": [{"source": 0}, {"source": 1}]}),
                "model/bomb.png": lambda: png(8192, 8192)},
         stderr=r"images\[1\]: decoding it \(8192x8192\) would take the file's images to 536870912 bytes, more "
                r"than the limit of 268435456"),
    Case("png_side_too_large", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": gltf(images=[{"uri": "big.png"}]), "model/big.png": lambda: png(100000, 1, b"\0" * 400001)},
         stderr=r"images\[0\]: 100000x1 pixels is larger than the limit of 8192 pixels a side"),
    Case("extras_too_large", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": lambda: gltf(extra={"extras": {"blob": "x" * (2 << 20)}})},
         stderr=r"extras: the file's \"extras\" reach \d+ bytes, more than the limit of 1048576"),
    Case("json_too_large", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": lambda: "{" + " " * (65 << 20) + "}"},
         stderr=r"has 68157442 bytes of JSON, more than the limit of 67108864 \(--limit json-bytes=N\)"),
    Case("json_deep_nesting", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": lambda: '{"asset":{"version":"2.0"},"extras":' + "[" * 100000 + "]" * 100000 + "}"},
         stderr=r"JSON nested more than 128 levels deep"),
    Case("glb_chunk_claims_4gib", ["info", "model/m.glb"], exit=2,
         files={"model/m.glb": struct.pack("<IIIII", 0x46546C67, 2, 28, 0xFFFFFFF0, 0x4E4F534A) + b"{}      "},
         stderr=r"glb chunk 0: 4294967280 bytes run past the end of the file"),
    Case("glb_duplicate_json_chunk", ["info", "model/m.glb"], exit=2,
         files={"model/m.glb": glb(gltf(mesh=False), extra_chunks=[(0x4E4F534A, b"{}  ")])},
         stderr=r"glb chunk 1: a second JSON chunk\n$"),
    # Numbers as the file wrote them, never wrapped or rounded.
    Case("number_past_int32", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": gltf(extra={"scene": 2147483648})},
         stderr=r"scene: refers to scenes\[2147483648\], but the file has 1 scenes"),
    Case("negative_index", ["info", "model/m.gltf"], exit=2,
         files={"model/m.gltf": gltf(extra={"nodes": [{"mesh": -1}]})},
         stderr=r"nodes\[0\]\.mesh: -1 is not a valid index"),
    Case("glb_extra_bytes_after_length_load", ["info", "model/m.glb"], exit=0, one_line=False,
         files={"model/m.glb": glb(gltf(mesh=False), extra=b"trailing")},
         stderr=r"warning: model/m\.glb: 8 bytes after the end of the GLB stream are ignored"),
]
