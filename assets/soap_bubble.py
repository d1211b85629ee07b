#!/usr/bin/env python3
"""Write soap_bubble.gltf: a soap bubble drawn with KHR_materials_iridescence, for looking at the film
and comparing with other viewers. Standard library only, deterministic (the same bytes every run).

The bubble is a UV sphere of radius 1, a thin wall that transmits all light (KHR_materials_transmission 1,
no volume) with air on both sides of the film (KHR_materials_ior 1: the wall itself reflects nothing, the
film alone does), roughness 0.05, a film of IOR 1.33 (soapy water) between 80 and 900 nm. The thickness texture (G) makes the film drain downwards, thin at the top and
thick at the bottom, with swirls across it. Usage: soap_bubble.py [OUT.gltf] (default next to this
script)."""
import argparse
import base64
import json
import math
import os
import struct
import sys
import zlib

SEGMENTS, RINGS = 64, 32
TEXTURE_WIDTH, TEXTURE_HEIGHT = 128, 64


def png(width, height, rows):
    """8-bit RGB PNG bytes from rows of (r, g, b) tuples."""
    raw = b"".join(b"\x00" + bytes(c for pixel in row for c in pixel) for row in rows)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def thickness(u, v):
    """The film's thickness at texture coordinate (u around, v from the top) as the texture's G in [0, 1]:
    draining downwards, with swirls."""
    swirl = 0.09 * math.sin(2 * math.pi * (3 * u + 0.6 * math.sin(2 * math.pi * 2 * v)))
    ripple = 0.04 * math.sin(2 * math.pi * (7 * u - 5 * v) + 1.3)
    return min(1.0, max(0.0, 0.08 + 0.8 * v ** 1.2 + swirl + ripple))


def thickness_png():
    rows = []
    for j in range(TEXTURE_HEIGHT):
        row = []
        for i in range(TEXTURE_WIDTH):
            g = round(255 * thickness((i + 0.5) / TEXTURE_WIDTH, (j + 0.5) / TEXTURE_HEIGHT))
            row.append((0, g, 0))
        rows.append(row)
    return png(TEXTURE_WIDTH, TEXTURE_HEIGHT, rows)


def sphere():
    """Positions (= normals on the unit sphere), uvs and counter-clockwise uint16 triangles."""
    positions, uvs, indices = [], [], []
    for i in range(RINGS + 1):
        theta = math.pi * i / RINGS
        for j in range(SEGMENTS + 1):
            phi = 2 * math.pi * j / SEGMENTS
            positions.append((math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)))
            uvs.append((j / SEGMENTS, i / RINGS))
    for i in range(RINGS):
        for j in range(SEGMENTS):
            a, b = i * (SEGMENTS + 1) + j, (i + 1) * (SEGMENTS + 1) + j
            if i > 0:
                indices.append((a, b, a + 1))
            if i < RINGS - 1:
                indices.append((a + 1, b, b + 1))
    return positions, uvs, indices


def build():
    positions, uvs, indices = sphere()
    blobs, views, accessors = [], [], []

    def add(data, target=None, **accessor):
        offset = sum(len(b) for b in blobs)
        blobs.append(data + b"\x00" * (-len(data) % 4))
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(data)}
        if target:
            view["target"] = target
        views.append(view)
        if accessor:
            accessors.append(dict(bufferView=len(views) - 1, **accessor))
        return len(views) - 1

    flat = [c for p in positions for c in p]
    add(struct.pack(f"<{len(flat)}f", *flat), 34962, componentType=5126, count=len(positions), type="VEC3",
        min=[min(p[k] for p in positions) for k in range(3)], max=[max(p[k] for p in positions) for k in range(3)])
    add(struct.pack(f"<{len(flat)}f", *flat), 34962, componentType=5126, count=len(positions), type="VEC3")
    flat_uv = [c for t in uvs for c in t]
    add(struct.pack(f"<{len(flat_uv)}f", *flat_uv), 34962, componentType=5126, count=len(uvs), type="VEC2")
    flat_i = [k for t in indices for k in t]
    add(struct.pack(f"<{len(flat_i)}H", *flat_i), 34963, componentType=5123, count=len(flat_i), type="SCALAR")
    image_view = add(thickness_png())
    data = b"".join(blobs)
    film = {"iridescenceFactor": 1.0, "iridescenceIor": 1.33, "iridescenceThicknessMinimum": 80.0,
            "iridescenceThicknessMaximum": 900.0, "iridescenceThicknessTexture": {"index": 0}}
    return {
        "asset": {"version": "2.0", "generator": "quatview assets/soap_bubble.py"},
        "extensionsUsed": ["KHR_materials_ior", "KHR_materials_iridescence", "KHR_materials_transmission"],
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "soap_bubble", "mesh": 0}],
        "meshes": [{"name": "soap_bubble", "primitives": [
            {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}]}],
        "materials": [{"name": "soap film",
                       "pbrMetallicRoughness": {"baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.0,
                                                "roughnessFactor": 0.05},
                       "extensions": {"KHR_materials_iridescence": film, "KHR_materials_ior": {"ior": 1.0},
                                      "KHR_materials_transmission": {"transmissionFactor": 1.0}}}],
        "textures": [{"source": 0, "sampler": 0}],
        "images": [{"bufferView": image_view, "mimeType": "image/png"}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 33071}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", help="the model to write (default: %(default)s)",
                        default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "soap_bubble.gltf"))
    out = parser.parse_args().out
    with open(out, "w") as f:
        json.dump(build(), f, indent=1)
        f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
