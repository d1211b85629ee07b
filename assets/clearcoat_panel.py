#!/usr/bin/python3
"""Writes clearcoat_panel.gltf: a curved car-door panel of metallic-flake paint under a clear coat
(KHR_materials_clearcoat), self-contained (buffers and images as data URIs), deterministic (a seeded
generator: the same bytes on every run).

The paint: a dark red, half-metallic base whose normal texture is a field of flakes (each texel a
random tilt of up to 18 degrees, tiled 6 x 4 times by KHR_texture_transform), so the base glitters;
over it a smooth coat (clearcoatFactor 1, roughness 0.04) with its own normal texture on TEXCOORD_1,
a faint orange peel tiled 6 x 6 times. The file has no TANGENT: the loader generates the tangent frame.

  python3 assets/clearcoat_panel.py assets/clearcoat_panel.gltf
"""
import argparse
import base64
import json
import math
import struct
import zlib

import numpy as np


def png(pixels):
    """8-bit RGB PNG bytes of (H, W, 3) values in [0, 1]."""
    height, width, _ = pixels.shape
    rows = np.round(np.clip(pixels, 0, 1) * 255).astype(np.uint8)
    raw = b"".join(b"\0" + rows[y].tobytes() for y in range(height))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def encoded_normals(n):
    return n / np.linalg.norm(n, axis=-1, keepdims=True) * 0.5 + 0.5


def flake_normals(rng, size=128, tilt_degrees=18.0):
    """Each texel one flake: a uniformly random direction within the cone of tilt_degrees about +Z."""
    cos_max = math.cos(math.radians(tilt_degrees))
    z = 1 - rng.random((size, size)) * (1 - cos_max)
    phi = rng.random((size, size)) * 2 * math.pi
    r = np.sqrt(1 - z * z)
    return encoded_normals(np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1))


def orange_peel(rng, size=64, waves=24):
    """A smooth, tileable height field (a sum of random integer-frequency waves) as a normal texture."""
    y, x = np.mgrid[0:size, 0:size] / size
    dx, dy = np.zeros((size, size)), np.zeros((size, size))
    for _ in range(waves):
        fx, fy = rng.integers(-6, 7, 2)
        phase, amplitude = rng.random() * 2 * math.pi, 0.004 / math.sqrt(1 + fx * fx + fy * fy)
        argument = 2 * math.pi * (fx * x + fy * y) + phase
        dx += amplitude * 2 * math.pi * fx * np.cos(argument)
        dy += amplitude * 2 * math.pi * fy * np.cos(argument)
    return encoded_normals(np.stack([-dx * 0.7, -dy * 0.7, np.ones_like(dx)], axis=-1))


def panel(columns=64, rows=40, width=2.0, height=1.3, bend=0.35):
    """A rectangle bent about +Y (the sag of a car door): positions, normals, uvs, triangles."""
    u, v = np.meshgrid(np.linspace(0, 1, columns + 1), np.linspace(0, 1, rows + 1))
    radius = width / (2 * bend)
    angle = (u - 0.5) * 2 * bend
    positions = np.stack([radius * np.sin(angle), (0.5 - v) * height, radius * (np.cos(angle) - 1)], axis=-1)
    normals = np.stack([np.sin(angle), np.zeros_like(angle), np.cos(angle)], axis=-1)
    uvs = np.stack([u, v], axis=-1)
    index = np.arange((rows + 1) * (columns + 1)).reshape(rows + 1, columns + 1)
    a, b, c, d = index[:-1, :-1], index[1:, :-1], index[1:, 1:], index[:-1, 1:]
    triangles = np.stack([np.stack([a, b, c], -1), np.stack([a, c, d], -1)], axis=2).reshape(-1, 3)
    return positions.reshape(-1, 3), normals.reshape(-1, 3), uvs.reshape(-1, 2), triangles


def rotation_from_to(a, b):
    """The unit quaternion (x, y, z, w) turning unit vector a onto b (not opposite)."""
    a, b = np.asarray(a, float) / np.linalg.norm(a), np.asarray(b, float) / np.linalg.norm(b)
    q = np.append(np.cross(a, b), 1 + a @ b)
    return [float(c) for c in q / np.linalg.norm(q)]


SUN_TRAVEL = (0.5, -0.45, -0.74)  # from the upper left, in front


def main(out):
    rng = np.random.default_rng(20)
    positions, normals, uvs, triangles = panel()
    arrays = [positions.astype("<f4"), normals.astype("<f4"), uvs.astype("<f4"), (uvs * 6.0).astype("<f4"),
              triangles.astype("<u2")]
    blob, views, accessors = b"", [], []
    for i, array in enumerate(arrays):
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": array.nbytes,
                      "target": 34963 if i == 4 else 34962})
        blob += array.tobytes()
        blob += b"\0" * (-len(blob) % 4)
        kind = "SCALAR" if i == 4 else f"VEC{array.shape[1]}"
        accessor = {"bufferView": i, "componentType": 5123 if i == 4 else 5126, "count": int(array.size if i == 4
                                                                                              else len(array)),
                    "type": kind}
        if i == 0:
            accessor["min"] = [float(c) for c in positions.min(axis=0).astype("<f4")]
            accessor["max"] = [float(c) for c in positions.max(axis=0).astype("<f4")]
        accessors.append(accessor)
    images = [flake_normals(rng), orange_peel(rng)]
    doc = {
        "asset": {"version": "2.0", "generator": "quatview assets/clearcoat_panel.py"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_clearcoat", "KHR_texture_transform"],
        "scene": 0, "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "panel", "mesh": 0},
                  {"name": "sun", "rotation": rotation_from_to((0, 0, -1), SUN_TRAVEL),
                   "extensions": {"KHR_lights_punctual": {"light": 0}}}],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 2.0}]}},
        "meshes": [{"name": "panel", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2,
                                                                    "TEXCOORD_1": 3},
                                                     "indices": 4, "material": 0}]}],
        "materials": [{"name": "candy red flake paint under clear coat",
                       "pbrMetallicRoughness": {"baseColorFactor": [0.42, 0.015, 0.02, 1.0], "metallicFactor": 0.6,
                                                "roughnessFactor": 0.38},
                       "normalTexture": {"index": 0, "scale": 1.0,
                                         "extensions": {"KHR_texture_transform": {"scale": [6.0, 4.0]}}},
                       "extensions": {"KHR_materials_clearcoat": {
                           "clearcoatFactor": 1.0, "clearcoatRoughnessFactor": 0.04,
                           "clearcoatNormalTexture": {"index": 1, "texCoord": 1, "scale": 1.0}}}}],
        "textures": [{"source": 0, "sampler": 0}, {"source": 1, "sampler": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
        "images": [{"name": name, "uri": "data:image/png;base64," + base64.b64encode(png(pixels)).decode()}
                   for name, pixels in zip(("flakes", "orange peel"), images)],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(blob).decode()}],
    }
    with open(out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", help="the model to write")
    main(parser.parse_args().out)
