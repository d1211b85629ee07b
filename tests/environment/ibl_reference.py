#!/usr/bin/env python3
"""quatview's image-based-light conventions in numpy, written from src/ibl/environment.h's text (not
from its code), for tests that check pixels against them.

Library: equirect_direction, equirect_uv, cube_texel_direction, sh_basis, sh_irradiance, read_hdr (flat
RGBE, as ../shared/refviewer/make_hdr.py writes), lookup (nearest pixel of a map in a direction),
mirror_sphere (what an orthographic mirror sphere shows), read_png (8-bit RGB/RGBA, non-interlaced).

Command line:
  ibl_reference.py mirror IMAGE.png ENV.hdr [--half-height H] [--eye-distance D] [--mirrored]
      compares a render of tests/environment/make_sphere.py's mirror sphere (radius 1 at the origin, camera
      on +Z looking down -Z, orthographic, half-height H; the refviewer's default is sqrt(3), the half
      diagonal of the sphere's box) with the colour of ENV in direction reflect(-v, n) at every pixel of
      the inner 90% of the disc (--eye-distance D: v towards an eye at (0, 0, D), as the refviewer's
      shaders compute v even for orthographic cameras: D = 3 sqrt(3) for its default ortho framing); prints the share of pixels whose colour is nearest the predicted one of
      the map's distinct colours (an octant map has 8). --mirrored predicts with x negated (a deliberately
      wrong mapping, to show the check fails). Exit 1 below 97%.
"""
import argparse
import struct
import sys
import zlib

import numpy as np


def equirect_direction(u, v):
    """Unit direction of equirect coordinates (u, v) in [0,1]^2 (rows top first): environment.h."""
    phi, theta = 2 * np.pi * (np.asarray(u) - 0.5), np.pi * np.asarray(v)
    return np.stack([-np.sin(theta) * np.sin(phi), np.cos(theta), np.sin(theta) * np.cos(phi)], axis=-1)


def equirect_uv(d):
    d = np.asarray(d, dtype=float)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    u = np.mod(0.5 + np.arctan2(-d[..., 0], d[..., 2]) / (2 * np.pi), 1.0)
    return u, np.arccos(np.clip(d[..., 1], -1, 1)) / np.pi


def cube_texel_direction(face, s, t):
    """GL table 8.19, faces +X -X +Y -Y +Z -Z; t = 0 is the first row in memory."""
    sc, tc = 2 * np.asarray(s, dtype=float) - 1, 2 * np.asarray(t, dtype=float) - 1
    one = np.ones_like(sc)
    d = [np.stack([one, -tc, -sc], -1), np.stack([-one, -tc, sc], -1), np.stack([sc, one, tc], -1),
         np.stack([sc, -one, -tc], -1), np.stack([sc, -tc, one], -1), np.stack([-sc, -tc, -one], -1)][face]
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def sh_basis(d):
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    return np.stack([0.282095 * np.ones_like(x), 0.488603 * y, 0.488603 * z, 0.488603 * x, 1.092548 * x * y,
                     1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z, 0.546274 * (x * x - y * y)], -1)


def sh_irradiance(coefficients, n):
    """E(n) / pi from PrefilteredEnvironment::irradiance (9 x 3)."""
    return sh_basis(np.asarray(n, dtype=float)) @ np.asarray(coefficients)


def read_hdr(path):
    """A flat (not run-length encoded) Radiance file as an H x W x 3 float array, rows top first."""
    data = open(path, "rb").read()
    end = data.index(b"\n\n") + 2
    line_end = data.index(b"\n", end)
    parts = data[end:line_end].split()
    assert parts[0] == b"-Y" and parts[2] == b"+X", parts
    h, w = int(parts[1]), int(parts[3])
    px = np.frombuffer(data[line_end + 1:line_end + 1 + w * h * 4], dtype=np.uint8).reshape(h, w, 4).astype(float)
    scale = np.where(px[..., 3] > 0, np.ldexp(1.0, px[..., 3].astype(int) - 136), 0.0)
    return px[..., :3] * scale[..., None]


def lookup(env, d):
    """The map's pixel (nearest) in direction d."""
    u, v = equirect_uv(d)
    h, w = env.shape[:2]
    return env[np.clip((v * h).astype(int), 0, h - 1), np.clip((u * w).astype(int), 0, w - 1)]


def mirror_sphere(env, size, half_height, mirrored=False, eye_distance=None):
    """Colour (linear) an orthographic mirror sphere of radius 1 shows at each pixel centre, and the mask
    of pixels inside 0.9 of its radius (edges and grazing reflections left out). v = +Z, as an orthographic
    camera sees; with eye_distance, v points from the surface to an eye at (0, 0, eye_distance), as the
    Sample Viewer computes it even for orthographic cameras."""
    c = (np.arange(size) + 0.5) / size * 2 - 1
    x, y = np.meshgrid(c * half_height, -c * half_height)  # image rows top first: +y up
    r2 = x * x + y * y
    inside = r2 < 0.81
    n = np.stack([x, y, np.sqrt(np.clip(1 - r2, 0, 1))], -1)
    v = np.broadcast_to(np.array([0.0, 0.0, 1.0]), n.shape)
    if eye_distance is not None:
        v = np.array([0.0, 0.0, eye_distance]) - n  # the surface point is n (radius 1)
        v = v / np.linalg.norm(v, axis=-1, keepdims=True)
    r = 2 * (n * v).sum(-1)[..., None] * n - v  # reflect(-v, n)
    if mirrored:
        r[..., 0] *= -1
    return lookup(env, r), inside


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, (depth, colour, interlace)
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = w * channels
    out = np.zeros((h, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for j in range(h):
        f, line = raw[j * (stride + 1)], np.frombuffer(raw[j * (stride + 1) + 1:(j + 1) * (stride + 1)], np.uint8)
        cur = line.astype(np.int32).copy()
        if f == 1:
            for i in range(channels, stride):
                cur[i] = (cur[i] + cur[i - channels]) & 255
        elif f == 2:
            cur = (cur + prev) & 255
        elif f == 3:
            for i in range(stride):
                left = cur[i - channels] if i >= channels else 0
                cur[i] = (cur[i] + ((left + prev[i]) >> 1)) & 255
        elif f == 4:
            for i in range(stride):
                a = cur[i - channels] if i >= channels else 0
                b, c = prev[i], prev[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                cur[i] = (cur[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out[j], prev = cur, cur
    return out.reshape(h, w, channels)[..., :3].astype(float) / 255


def srgb(linear):
    linear = np.clip(linear, 0, 1)
    return np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    m = sub.add_parser("mirror")
    m.add_argument("image")
    m.add_argument("env")
    m.add_argument("--half-height", type=float, default=np.sqrt(3))
    m.add_argument("--mirrored", action="store_true")
    m.add_argument("--eye-distance", type=float, help="v towards an eye at (0, 0, D), as the refviewer")
    a = ap.parse_args()
    env = read_hdr(a.env)
    image = read_png(a.image)
    predicted, inside = mirror_sphere(env, image.shape[0], a.half_height, a.mirrored, a.eye_distance)
    palette = np.unique(srgb(env.reshape(-1, 3)).round(3), axis=0)
    nearest = lambda c: np.argmin(((c[..., None, :] - palette) ** 2).sum(-1), axis=-1)
    match = (nearest(image) == nearest(srgb(predicted)))[inside]
    share = match.mean()
    print(f"{share * 100:.1f}% of {match.size} pixels show the predicted colour")
    sys.exit(0 if share >= 0.97 else 1)


if __name__ == "__main__":
    main()
