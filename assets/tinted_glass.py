#!/usr/bin/python3
"""Writes tinted_glass.gltf: a tumbler of amber liquid on a tiled table in front of a striped wall
(KHR_materials_transmission, _volume, _ior), self-contained (buffers and images as data URIs),
deterministic (no randomness: the same bytes on every run).

The tumbler is a lathe of 64 segments, 8.4 cm tall. Above the fill line its walls are thin-walled clear
glass (transmission 1, IOR 1.5, roughness 0.03, no volume); below it, the glass and the liquid behind it
are one volume boundary (IOR 1.4, thickness 6 cm: the liquid's depth through the middle) whose amber
attenuation (colour 0.95, 0.5, 0.12 at 3 cm) deepens towards the middle; the liquid's surface is the same
material. A real-time transmission pass sees only opaque things behind a transmissive one, so the
glass and the liquid are made so that no transmissive surface stands behind another from the camera.
The camera `table` looks down 12 degrees at the glass: `quatview render assets/tinted_glass.gltf
--camera 0`.

  python3 assets/tinted_glass.py assets/tinted_glass.gltf
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "pbr"))
import gltf  # noqa: E402  (tests/pbr's writer: data URIs, accessor bounds)
import images  # noqa: E402

SEGMENTS = 64


def lathe(profile, segments=SEGMENTS):
    """A surface of revolution about +Y: `profile` (r, y) points in order, each segment its own ring pair
    with the segment's normal (sharp where the profile turns). The normal points to the right of the
    direction of travel in the (r, y) plane turned about Y, so a profile going up the outside faces out."""
    positions, normals, indices = [], [], []
    angles = np.linspace(0, 2 * math.pi, segments + 1)
    for (r0, y0), (r1, y1) in zip(profile[:-1], profile[1:]):
        dr, dy = r1 - r0, y1 - y0
        length = math.hypot(dr, dy)
        nr, ny = dy / length, -dr / length
        base = len(positions)
        for a in angles:
            c, s = math.cos(a), math.sin(a)
            for r, y in ((r0, y0), (r1, y1)):
                positions.append((r * s, y, r * c))
                normals.append((nr * s, ny, nr * c))
        for k in range(segments):
            a0, a1, b0, b1 = base + 2 * k, base + 2 * k + 1, base + 2 * k + 2, base + 2 * k + 3
            indices += [(a0, b0, b1), (a0, b1, a1)]
    return np.array(positions), np.array(normals), np.array(indices, np.uint32)


def stripes_png():
    """The wall: soft vertical stripes of four colours, a thin dark line between."""
    x = np.arange(256)
    colours = np.array([[0.85, 0.82, 0.75], [0.25, 0.45, 0.7], [0.9, 0.6, 0.3], [0.3, 0.6, 0.4]])
    band = colours[(x // 32) % 4]
    band[(x % 32) < 3] = 0.05
    return images.encode_png(np.repeat(band[None], 8, axis=0))


def tiles_png():
    y, x = np.mgrid[0:64, 0:64]
    light = ((x // 16) + (y // 16)) % 2 == 0
    grout = (x % 16 < 1) | (y % 16 < 1)
    rgb = np.where(light[..., None], [0.8, 0.78, 0.72], [0.55, 0.35, 0.25])
    rgb[grout] = 0.2
    return images.encode_png(rgb)


def main(path):
    doc = gltf.Gltf()
    doc.doc["asset"]["generator"] = "quatview assets/tinted_glass.py"
    fill, rim = 0.055, 0.084
    clear = doc.material(name="clear glass", pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0,
                                                                  "roughnessFactor": 0.03},
                         extensions={"KHR_materials_transmission": {"transmissionFactor": 1.0},
                                     "KHR_materials_ior": {"ior": 1.5}})
    liquid = doc.material(name="amber liquid in glass",
                          pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0,
                                                "roughnessFactor": 0.02},
                          extensions={"KHR_materials_transmission": {"transmissionFactor": 1.0},
                                      "KHR_materials_ior": {"ior": 1.4},
                                      "KHR_materials_volume": {"thicknessFactor": 0.06, "attenuationDistance": 0.03,
                                                               "attenuationColor": [0.95, 0.5, 0.12]}})

    def radius(y):  # the outer wall flares from 3.0 to 3.5 cm
        return 0.030 + 0.005 * y / rim

    # Below the fill line: the bottom and the outer wall up to it; the liquid's surface.
    lower = [(0.0, 0.0), (radius(0.0), 0.0)] + [(radius(y), y) for y in np.linspace(0.0, fill, 6)[1:]]
    top = [(radius(fill) - 0.0025, fill), (0.0, fill)]
    # Above it: the outer wall up to the rim, the rim, the inner wall down to the liquid.
    upper = [(radius(y), y) for y in np.linspace(fill, rim, 5)] + [(radius(rim) - 0.0025, rim)] + \
            [(radius(y) - 0.0025, y) for y in np.linspace(rim, fill, 5)[1:]]
    for profile, material in ((lower, liquid), (top, liquid), (upper, clear)):
        positions, normals, indices = lathe(profile)
        doc.node(mesh=doc.mesh([doc.primitive(positions, indices, material=material, NORMAL=normals)]))

    wall = doc.texture(stripes_png())
    table = doc.texture(tiles_png())
    wall_material = doc.material(name="wall", pbrMetallicRoughness={"baseColorTexture": {"index": wall},
                                                                   "metallicFactor": 0.0, "roughnessFactor": 0.8})
    table_material = doc.material(name="table", pbrMetallicRoughness={"baseColorTexture": {"index": table},
                                                                     "metallicFactor": 0.0, "roughnessFactor": 0.5})
    back = gltf.quad(0.4, 0.24, (0, 0.12, -0.12))
    doc.node(mesh=doc.mesh([doc.primitive(back["POSITION"], back["indices"], material=wall_material,
                                          NORMAL=back["NORMAL"], TEXCOORD_0=back["TEXCOORD_0"])]))
    floor = np.array([[-0.2, 0.0, 0.18], [0.2, 0.0, 0.18], [0.2, 0.0, -0.12], [-0.2, 0.0, -0.12]])
    doc.node(mesh=doc.mesh([doc.primitive(floor, [[0, 1, 2], [0, 2, 3]], material=table_material,
                                          NORMAL=np.tile([0.0, 1.0, 0.0], (4, 1)),
                                          TEXCOORD_0=np.array([[0.0, 3.0], [4.0, 3.0], [4.0, 0.0], [0.0, 0.0]]))]))
    doc.doc["cameras"] = [{"name": "table", "type": "perspective",
                           "perspective": {"yfov": 0.6, "znear": 0.01, "zfar": 10.0}}]
    tilt = math.radians(12)
    doc.node(name="table", camera=0, translation=[0.0, 0.045 + 0.3 * math.sin(tilt), 0.3 * math.cos(tilt)],
             rotation=[-math.sin(tilt / 2), 0.0, 0.0, math.cos(tilt / 2)])
    doc.light("directional", direction=(-0.3, -0.8, -0.5), intensity=2.0)
    doc.save(path)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", default="tinted_glass.gltf",
                        help="the model to write (default: %(default)s in the current folder)")
    main(parser.parse_args().out)
