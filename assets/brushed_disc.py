#!/usr/bin/env python3
"""A brushed-metal disc for KHR_materials_anisotropy (standard library only, deterministic):

  python3 assets/brushed_disc.py assets/brushed_disc.glb

A steel disc of radius 1 in its x/y plane (NORMAL +Z, TANGENT +X, TEXCOORD_0 the planar map u = (x + 1) / 2,
v = (1 - y) / 2), tilted 50 degrees back about X, lit by one directional light from the upper left. Its
anisotropy texture (128 x 128, linear) makes circular brushing: the grooves run round the centre, so the
direction in which highlights stretch (red, green: the extension's direction, perpendicular to the
grooves) is radial, (x, y) / r in tangent (+X), bitangent (+Y) space; blue, the strength, varies from ring
to ring of the brushing (0.75 to 1) as a lathe leaves it. anisotropyStrength 1, roughness 0.3."""
import argparse
import json
import math
import struct
import zlib

RINGS, SEGMENTS, TEXTURE = 24, 96, 128
FLOAT, UNSIGNED_SHORT = 5126, 5123


def png(width, height, rgb_of):
    """An 8-bit RGB PNG of rgb_of(column, row) -> three values in [0, 1]."""
    raw = bytearray()
    for row in range(height):
        raw.append(0)
        for column in range(width):
            raw.extend(max(0, min(255, int(c * 255 + 0.5))) for c in rgb_of(column, row))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def ring_strength(ring):
    """A lathe's rings: a fixed pseudo-random strength per ring (an integer hash), 0.75 to 1."""
    h = (ring * 2654435761) & 0xFFFFFFFF
    h ^= h >> 15
    return 0.75 + 0.25 * ((h * 2246822519) & 0xFFFF) / 0xFFFF


def direction_texel(column, row):
    x = (column + 0.5) / TEXTURE * 2 - 1
    y = 1 - (row + 0.5) / TEXTURE * 2
    r = math.hypot(x, y)  # texel centres never sit on the centre, so r > 0
    return 0.5 + 0.5 * x / r, 0.5 + 0.5 * y / r, ring_strength(int(r * 90))


def disc():
    """Rings x segments quads about the centre (a fan in the first ring), counter-clockwise seen from +Z."""
    positions, uvs, indices = [(0.0, 0.0, 0.0)], [(0.5, 0.5)], []
    for i in range(1, RINGS + 1):
        r = i / RINGS
        for j in range(SEGMENTS):
            a = 2 * math.pi * j / SEGMENTS
            x, y = r * math.cos(a), r * math.sin(a)
            positions.append((x, y, 0.0))
            uvs.append(((x + 1) / 2, (1 - y) / 2))
    for j in range(SEGMENTS):
        indices += [0, 1 + j, 1 + (j + 1) % SEGMENTS]
    for i in range(1, RINGS):
        inner, outer = 1 + (i - 1) * SEGMENTS, 1 + i * SEGMENTS
        for j in range(SEGMENTS):
            k = (j + 1) % SEGMENTS
            indices += [inner + j, outer + j, outer + k, inner + j, outer + k, inner + k]
    return positions, uvs, indices


def main(out):
    positions, uvs, indices = disc()
    count = len(positions)
    blobs = [b"".join(struct.pack("<3f", *p) for p in positions),
             struct.pack("<3f", 0.0, 0.0, 1.0) * count,
             struct.pack("<4f", 1.0, 0.0, 0.0, 1.0) * count,
             b"".join(struct.pack("<2f", *uv) for uv in uvs),
             struct.pack(f"<{len(indices)}H", *indices),
             png(TEXTURE, TEXTURE, direction_texel)]
    data, views = bytearray(), []
    for blob in blobs:
        while len(data) % 4:
            data.append(0)
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob)})
        data += blob
    while len(data) % 4:
        data.append(0)
    for view, target in zip(views, (34962, 34962, 34962, 34962, 34963)):
        view["target"] = target
    xs = [p[0] for p in positions]
    ys = [p[1] for p in positions]
    accessors = [
        {"bufferView": 0, "componentType": FLOAT, "count": count, "type": "VEC3",
         "min": [min(xs), min(ys), 0.0], "max": [max(xs), max(ys), 0.0]},
        {"bufferView": 1, "componentType": FLOAT, "count": count, "type": "VEC3"},
        {"bufferView": 2, "componentType": FLOAT, "count": count, "type": "VEC4"},
        {"bufferView": 3, "componentType": FLOAT, "count": count, "type": "VEC2"},
        {"bufferView": 4, "componentType": UNSIGNED_SHORT, "count": len(indices), "type": "SCALAR"}]
    tilt = math.radians(-50) / 2
    light_turn = [-0.3535534, 0.3535534, 0.1464466, 0.8535534]  # -Z turned 45 degrees left, 45 down
    doc = {
        "asset": {"version": "2.0", "generator": "quatview assets/brushed_disc.py"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_anisotropy"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 2.0}]}},
        "scene": 0, "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "brushed_disc", "mesh": 0, "rotation": [math.sin(tilt), 0.0, 0.0, math.cos(tilt)]},
                  {"name": "key_light", "rotation": light_turn, "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "meshes": [{"name": "brushed_disc", "primitives": [{"attributes": {
            "POSITION": 0, "NORMAL": 1, "TANGENT": 2, "TEXCOORD_0": 3}, "indices": 4, "material": 0}]}],
        "materials": [{"name": "brushed_steel", "pbrMetallicRoughness": {
            "baseColorFactor": [0.8, 0.8, 0.82, 1.0], "metallicFactor": 1.0, "roughnessFactor": 0.3},
            "extensions": {"KHR_materials_anisotropy": {"anisotropyStrength": 1.0, "anisotropyTexture": {"index": 0}}}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}],
        "images": [{"bufferView": 5, "mimeType": "image/png"}],
        "accessors": accessors, "bufferViews": views, "buffers": [{"byteLength": len(data)}]}
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    glb = (struct.pack("<I", len(text)) + b"JSON" + text + struct.pack("<I", len(data)) + b"BIN\x00" + bytes(data))
    with open(out, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 12 + len(glb)) + glb)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", help="the model to write")
    main(parser.parse_args().out)
