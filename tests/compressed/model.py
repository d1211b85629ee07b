"""The model tests/compressed compresses (stdlib + numpy, with tests/pbr's glTF writer): a lit, textured
ellipsoid with normals, UVs and a base colour PNG, fine enough (8,000 triangles) that the codecs'
prediction and quantisation matter. An ellipsoid, not a sphere, so that its positions and normals differ
(a wrong attribute mapping shows) and its outline turns with it.

`python3 model.py OUT.gltf` writes it; `python3 model.py --describe` prints what the tolerances need."""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pbr"))
import gltf  # noqa: E402
import images  # noqa: E402

RADII = np.array([1.0, 0.7, 0.55])
SEGMENTS, RINGS = 80, 50
TEXTURE_SIZE, CELLS = 64, 8
LIGHT_TRAVEL = (0.45, -0.5, -0.74)
METALLIC, ROUGHNESS = 0.3, 0.5


def texture_pixels():
    """A checker of CELLS x CELLS cells, each shaded by a gentle ramp, so both sharp and smooth texels."""
    i, j = np.meshgrid(np.arange(TEXTURE_SIZE), np.arange(TEXTURE_SIZE), indexing="ij")
    cell = TEXTURE_SIZE // CELLS
    ramp = (j % cell) / (cell - 1)
    flat = np.ones_like(ramp)
    dark = np.stack([0.1 + 0.2 * ramp, 0.35 * flat, 0.8 - 0.2 * ramp], axis=-1)
    light = np.stack([0.9 * flat, 0.3 + 0.4 * ramp, 0.15 * flat], axis=-1)
    return np.where((((i // cell) + (j // cell)) % 2 == 0)[..., None], light, dark)


def ellipsoid():
    sphere = gltf.uv_sphere(1.0, SEGMENTS, RINGS)
    unit = sphere["POSITION"]
    normals = unit / RADII
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return unit * RADII, normals, sphere["TEXCOORD_0"], sphere["indices"]


def write(path):
    doc = gltf.Gltf()
    positions, normals, uvs, indices = ellipsoid()
    texture = doc.texture(images.encode_png(texture_pixels()))
    material = doc.material(name="checker", pbrMetallicRoughness={
        "baseColorTexture": {"index": texture}, "metallicFactor": METALLIC, "roughnessFactor": ROUGHNESS})
    doc.node(mesh=doc.mesh([doc.primitive(positions, indices, material, NORMAL=normals, TEXCOORD_0=uvs)]))
    doc.light("directional", direction=LIGHT_TRAVEL, intensity=2.0)
    doc.save(path)


def describe():
    """What the tolerance derivation needs: the extent, and the largest step between neighbouring texels."""
    positions, _, _, indices = ellipsoid()
    texels = texture_pixels()
    step = max(np.abs(np.diff(texels, axis=0)).max(), np.abs(np.diff(texels, axis=1)).max())
    return {"extent": float((positions.max(axis=0) - positions.min(axis=0)).max()), "radii": RADII.tolist(),
            "triangles": int(len(indices)), "texture_size": TEXTURE_SIZE, "texel_step": float(step),
            "roughness": ROUGHNESS}


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out", nargs="?", help="the .gltf to write")
    parser.add_argument("--describe", action="store_true", help="print the model's facts as JSON instead")
    args = parser.parse_args()
    if args.describe == bool(args.out):
        parser.error("give OUT or --describe")
    if args.describe:
        print(json.dumps(describe()))
    else:
        write(args.out)
