#!/usr/bin/env python3
"""Write backlit_leaf.gltf: a leaf with the sun behind it, drawn with KHR_materials_diffuse_transmission,
for looking at light through a thin surface and comparing with other viewers. Standard library only,
deterministic (the same bytes every run).

The leaf is a curved blade 2 m long (along y, the node turned 29 degrees clockwise about z) folded along its midrib and arched back, its outline pointed at
the tip, a grid of 16 x 48 cells on both sides of the midrib, double-sided. Generated textures
(96 x 192, across x along): the base colour a dark green with paler veins; the diffuse transmission
colour a bright yellow-green in the blade with the veins darker (they are thicker, less light passes);
the diffuse transmission factor (alpha) 0.85 in the blade and 0.35 on the veins, mottled. A directional
sun travels from behind the leaf towards the camera, so the front is lit through the leaf only: without
the extension the blade is dark, with it it glows. Usage: backlit_leaf.py [OUT.gltf] (default next to
this script)."""
import argparse
import base64
import json
import math
import os
import struct
import zlib

ACROSS, ALONG = 16, 48  # grid cells across the blade and along it
TEXTURE_WIDTH, TEXTURE_HEIGHT = 96, 192
LENGTH, WIDTH = 2.0, 0.46  # the blade's length and half its widest width (m)
SUN_TRAVEL = (0.25, -0.35, 0.9)  # from behind the leaf (-z), above, towards the camera on +z


def png(width, height, rows, channels):
    """8-bit RGB or RGBA PNG bytes from rows of pixel tuples."""
    raw = b"".join(b"\x00" + bytes(c for pixel in row for c in pixel) for row in rows)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2 if channels == 3 else 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def half_width(t):
    """Half the blade's width at t (0 at the stalk, 1 at the tip): rounded at the base, pointed at the tip."""
    return WIDTH * math.sin(math.pi * min(1.0, t) ** 0.85) ** 0.9 * (1.0 - 0.25 * t)


def surface(s, t):
    """The point at s (-1 at the left edge, 0 the midrib, 1 the right edge) and t along the blade."""
    x = s * half_width(t)
    y = LENGTH * (t - 0.5)
    z = 0.35 * abs(x) - 0.25 * (2 * t - 1) ** 2 + 0.04 * math.sin(5 * math.pi * t) * s * s
    return (x, y, z)


def normal(s, t):
    """The front (+z side) normal: the cross product of the surface's derivatives along x and y (at the
    stalk and the tip, where the width is 0, taken just inside)."""
    t = min(max(t, 0.01), 0.99)
    e = 1e-4
    left, right = surface(max(-1.0, s - e), t), surface(min(1.0, s + e), t)
    low, high = surface(s, max(0.0, t - e)), surface(s, min(1.0, t + e))
    a = [right[i] - left[i] for i in range(3)]
    b = [high[i] - low[i] for i in range(3)]
    n = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    length = math.sqrt(sum(c * c for c in n)) or 1.0
    return tuple(c / length for c in n)


def vein(s, t):
    """1 on the midrib and the side veins (leaving it towards the tip), 0 in the blade between."""
    midrib = max(0.0, 1.0 - abs(s) / 0.05)
    phase = (t - 0.3 * abs(s)) * 11.0
    distance = abs(phase - math.floor(phase) - 0.5)
    side = max(0.0, 1.0 - (0.5 - distance) / 0.06) * (1.0 - 0.7 * abs(s)) * (t > 0.06)
    return min(1.0, max(midrib, side))


def mottle(s, t):
    return 0.5 + 0.25 * math.sin(23 * s + 7 * t) * math.sin(31 * t - 5 * s) + 0.25 * math.sin(57 * s * t + 3)


def textures():
    """The base colour (sRGB RGB), the transmission colour (sRGB RGB) and the factor (alpha) images."""
    base, colour, factor = [], [], []
    for j in range(TEXTURE_HEIGHT):
        t = 1.0 - (j + 0.5) / TEXTURE_HEIGHT  # the image's top row is the tip
        rows = ([], [], [])
        for i in range(TEXTURE_WIDTH):
            s = 2 * (i + 0.5) / TEXTURE_WIDTH - 1
            w, m = vein(s, t), mottle(s, t)
            rows[0].append(tuple(round(255 * c) for c in (0.16 + 0.3 * w + 0.03 * m, 0.33 + 0.3 * w + 0.05 * m,
                                                          0.08 + 0.12 * w)))
            rows[1].append(tuple(round(255 * c) for c in (0.62 - 0.3 * w + 0.08 * m, 0.86 - 0.25 * w + 0.06 * m,
                                                          0.18 - 0.08 * w)))
            rows[2].append((255, 255, 255, round(255 * (0.85 - 0.5 * w - 0.08 * m))))
        base.append(rows[0])
        colour.append(rows[1])
        factor.append(rows[2])
    return (png(TEXTURE_WIDTH, TEXTURE_HEIGHT, base, 3), png(TEXTURE_WIDTH, TEXTURE_HEIGHT, colour, 3),
            png(TEXTURE_WIDTH, TEXTURE_HEIGHT, factor, 4))


def blade():
    """Positions, normals, uvs (u across, v from the tip at 0) and counter-clockwise uint16 triangles."""
    positions, normals, uvs, indices = [], [], [], []
    for j in range(ALONG + 1):
        t = j / ALONG
        for i in range(ACROSS + 1):
            s = 2 * i / ACROSS - 1
            positions.append(surface(s, t))
            normals.append(normal(s, t))
            uvs.append(((s + 1) / 2, 1.0 - t))
    for j in range(ALONG):
        for i in range(ACROSS):
            a = j * (ACROSS + 1) + i
            b, c, d = a + 1, a + ACROSS + 1, a + ACROSS + 2
            indices += [a, b, d, a, d, c]
    return positions, normals, uvs, indices


def rotation_from_minus_z(direction):
    """The unit quaternion (x, y, z, w) turning -Z onto `direction` (a light node's orientation)."""
    length = math.sqrt(sum(c * c for c in direction))
    d = [c / length for c in direction]
    axis = (0 * d[2] - (-1) * d[1], (-1) * d[0] - 0 * d[2], 0.0)  # (-z) x d
    w = 1.0 + (-d[2])
    q = (axis[0], axis[1], axis[2], w)
    norm = math.sqrt(sum(c * c for c in q))
    return [c / norm for c in q]


def build():
    positions, normals, uvs, indices = blade()
    base_png, colour_png, factor_png = textures()
    blobs = [b"".join(struct.pack("<3f", *p) for p in positions), b"".join(struct.pack("<3f", *n) for n in normals),
             b"".join(struct.pack("<2f", *uv) for uv in uvs), b"".join(struct.pack("<H", k) for k in indices),
             base_png, colour_png, factor_png]
    data, views = b"", []
    for blob in blobs:
        data += b"\x00" * (-len(data) % 4)
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob)})
        data += blob
    for k in range(3):
        views[k]["target"] = 34962
    views[3]["target"] = 34963
    stored = [struct.unpack("<3f", struct.pack("<3f", *p)) for p in positions]  # min and max as float32
    lo = [min(p[i] for p in stored) for i in range(3)]
    hi = [max(p[i] for p in stored) for i in range(3)]
    count = len(positions)
    ext = "KHR_materials_diffuse_transmission"
    return {
        "asset": {"version": "2.0", "generator": "quatview assets/backlit_leaf.py"},
        "extensionsUsed": ["KHR_lights_punctual", ext],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "sun", "type": "directional", "color": [1.0, 0.96, 0.88], "intensity": 3.0}]}},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "leaf", "mesh": 0, "rotation": [0.0, 0.0, -math.sin(0.25), math.cos(0.25)]},
                  {"name": "sun", "rotation": rotation_from_minus_z(SUN_TRAVEL),
                   "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "meshes": [{"name": "leaf", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                                    "indices": 3, "material": 0}]}],
        "materials": [{
            "name": "leaf", "doubleSided": True,
            "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.0,
                                     "roughnessFactor": 0.55},
            "extensions": {ext: {"diffuseTransmissionFactor": 1.0, "diffuseTransmissionTexture": {"index": 2},
                                 "diffuseTransmissionColorFactor": [1.0, 1.0, 1.0],
                                 "diffuseTransmissionColorTexture": {"index": 1}}}}],
        "textures": [{"source": k, "sampler": 0} for k in range(3)],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}],
        "images": [{"bufferView": 4 + k, "mimeType": "image/png"} for k in range(3)],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": count, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": len(indices), "type": "SCALAR"}],
        "bufferViews": views,
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", help="the model to write (default: %(default)s)",
                        default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "backlit_leaf.gltf"))
    out = parser.parse_args().out
    with open(out, "w") as f:
        json.dump(build(), f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
