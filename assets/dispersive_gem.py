#!/usr/bin/python3
"""Writes dispersive_gem.gltf: a round brilliant-cut gem in front of a card of fine coloured lines
(KHR_materials_transmission, _volume, _ior, _dispersion), self-contained (buffers and images as data
URIs), deterministic (no randomness: the same bytes on every run).

The gem: 24 crown facets round an octagonal table, 16 pavilion facets down to the culet, flat-shaded,
1 cm across the girdle, its table tilted 25 degrees towards the camera. The material is a clear
dielectric of IOR 2.42 (diamond) with a volume of 0.6 cm and dispersion 1.0 (an Abbe number of 20,
about three times diamond's, so the colour fringes show at this size); a faint blue attenuation. The
card behind it is opaque and unlit, white with thin dark lines, so each line seen through the gem splits
into red, green and blue copies. Framed from +Z by default: `quatview render assets/dispersive_gem.gltf`.

  python3 assets/dispersive_gem.py assets/dispersive_gem.gltf
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "pbr"))
import gltf  # noqa: E402  (tests/pbr's writer: data URIs, accessor bounds)
import images  # noqa: E402


def brilliant(radius=0.005, table=0.55, crown=0.16, pavilion=0.43, sides=8):
    """Flat-shaded triangles of a simplified round brilliant (ratios of the girdle's radius)."""
    r = radius
    girdle = [(r * math.cos(2 * math.pi * (k + 0.5) / (2 * sides)), r * math.sin(2 * math.pi * (k + 0.5) / (2 * sides)))
              for k in range(2 * sides)]
    table_ring = [(table * r * math.cos(2 * math.pi * k / sides), table * r * math.sin(2 * math.pi * k / sides))
                  for k in range(sides)]
    top, bottom = crown * 2 * r, -pavilion * 2 * r
    triangles = []
    centre_top = (0.0, top, 0.0)
    for k in range(sides):  # the table: a fan
        a, b = table_ring[k], table_ring[(k + 1) % sides]
        triangles.append((centre_top, (a[0], top, a[1]), (b[0], top, b[1])))
    for k in range(2 * sides):  # the crown: girdle edge up to the table ring
        g0, g1 = girdle[k], girdle[(k + 1) % (2 * sides)]
        t = table_ring[((k + 1) // 2) % sides]
        triangles.append(((g0[0], 0.0, g0[1]), (g1[0], 0.0, g1[1]), (t[0], top, t[1])))
    for k in range(sides):  # the crown between: table edge down to the girdle
        a, b = table_ring[k], table_ring[(k + 1) % sides]
        g = girdle[(2 * k + 1) % (2 * sides)]
        triangles.append(((a[0], top, a[1]), (g[0], 0.0, g[1]), (b[0], top, b[1])))
    for k in range(2 * sides):  # the pavilion down to the culet
        g0, g1 = girdle[k], girdle[(k + 1) % (2 * sides)]
        triangles.append(((g1[0], 0.0, g1[1]), (g0[0], 0.0, g0[1]), (0.0, bottom, 0.0)))
    positions, normals = [], []
    centre = np.array([0.0, (top + bottom) / 2, 0.0])
    for tri in triangles:
        p = np.array(tri, float)
        n = np.cross(p[1] - p[0], p[2] - p[0])
        if np.dot(n, p.mean(axis=0) - centre) < 0:  # every face outward, counter-clockwise from outside
            p = p[[0, 2, 1]]
            n = -n
        positions += list(p)
        normals += [n / np.linalg.norm(n)] * 3
    return np.array(positions), np.array(normals), np.arange(len(positions), dtype=np.uint32).reshape(-1, 3)


def lines_png(size=256):
    """White with dark lines every 16 texels, both ways, and a colour wash so the card is not grey."""
    y, x = np.mgrid[0:size, 0:size]
    rgb = np.stack([0.95 - 0.25 * y / size, 0.92 - 0.1 * x / size, 0.85 + 0.1 * x / size], axis=-1)
    rgb[((x % 16) < 2) | ((y % 16) < 2)] = 0.06
    return images.encode_png(np.clip(rgb, 0, 1))


def main(path):
    doc = gltf.Gltf()
    doc.doc["asset"]["generator"] = "quatview assets/dispersive_gem.py"
    gem = doc.material(name="diamond, dispersion 1",
                       pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0,
                                             "roughnessFactor": 0.0},
                       extensions={"KHR_materials_transmission": {"transmissionFactor": 1.0},
                                   "KHR_materials_ior": {"ior": 2.42},
                                   "KHR_materials_volume": {"thicknessFactor": 0.006, "attenuationDistance": 0.05,
                                                            "attenuationColor": [0.85, 0.92, 1.0]},
                                   "KHR_materials_dispersion": {"dispersion": 1.0}})
    positions, normals, indices = brilliant()
    tilt = math.radians(25)
    doc.node(name="gem", mesh=doc.mesh([doc.primitive(positions, indices, material=gem, NORMAL=normals)]),
             rotation=[math.sin(tilt / 2), 0.0, 0.0, math.cos(tilt / 2)])
    card = doc.texture(lines_png())
    card_material = doc.material(name="card", pbrMetallicRoughness={"baseColorTexture": {"index": card}},
                                 extensions={"KHR_materials_unlit": {}})
    quad = gltf.quad(0.016, 0.016, (0, 0, -0.008))
    doc.node(name="card", mesh=doc.mesh([doc.primitive(quad["POSITION"], quad["indices"], material=card_material,
                                                       TEXCOORD_0=quad["TEXCOORD_0"])]))
    doc.light("directional", direction=(-0.3, -0.5, -0.8), intensity=3.0)
    doc.save(path)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", default="dispersive_gem.gltf",
                        help="the model to write (default: %(default)s in the current folder)")
    main(parser.parse_args().out)
