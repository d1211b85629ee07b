"""Environments the proofs write: equirectangular Radiance .hdr files made from a function of direction,
and the mapping between a texel and its direction, as src/ibl/environment.h documents it:
  phi = 2 pi (u - 0.5), theta = pi v, d = (-sin(theta) sin(phi), cos(theta), sin(theta) cos(phi))
(row 0 at the top is +Y; the centre column +Z, u = 0.25 +X, u = 0.75 -X, u = 0 -Z), in environment space,
which quatview keeps equal to view space (+Y up, the viewer looking down -Z). Written here from that
text; every proof calls only `texel_directions` and `direction_uv`."""
import math

import numpy as np

import images


def texel_directions(width, height):
    """(H, W, 3) unit directions of the texel centres."""
    u = (np.arange(width) + 0.5) / width
    v = (np.arange(height) + 0.5) / height
    phi, theta = np.meshgrid(2 * math.pi * (u - 0.5), math.pi * v)
    return np.stack([-np.sin(theta) * np.sin(phi), np.cos(theta), np.sin(theta) * np.cos(phi)], axis=-1)


def direction_uv(d):
    """The inverse of texel_directions: (..., 3) unit directions -> (..., 2) u, v in [0, 1]."""
    d = np.asarray(d, float)
    u = np.mod(0.5 + np.arctan2(-d[..., 0], d[..., 2]) / (2 * math.pi), 1.0)
    theta = np.arccos(np.clip(d[..., 1], -1, 1))
    return np.stack([u, theta / math.pi], axis=-1)


def write(path, radiance_of_direction, width=256):
    """Writes the environment whose radiance in direction d is radiance_of_direction(d) ((..., 3) -> (..., 3)),
    and returns the radiance the file really holds (after RGBE rounding) as an (H, W, 3) array."""
    height = width // 2
    rgb = radiance_of_direction(texel_directions(width, height))
    images.write_hdr(path, rgb)
    return images.decode_rgbe(images.rgbe(rgb))


def uniform(value=1.0):
    return lambda d: np.full(d.shape[:-1] + (3,), float(value))


# Eight colours, one per octant (index = 4 [x > 0] + 2 [y > 0] + [z > 0]); each channel a multiple of 1/8
# so RGBE stores it exactly, and every pair differs by at least 0.25 in some channel.
OCTANT_COLOURS = np.array([[0.125, 0.125, 0.125], [0.125, 0.25, 1.0], [0.25, 1.0, 0.125], [0.125, 1.0, 1.0],
                           [1.0, 0.125, 0.25], [1.0, 0.25, 1.0], [1.0, 1.0, 0.25], [0.5, 0.5, 0.5]])


def octant_index(d):
    return 4 * (d[..., 0] > 0) + 2 * (d[..., 1] > 0) + (d[..., 2] > 0)


def octants(d):
    return OCTANT_COLOURS[octant_index(d)]
