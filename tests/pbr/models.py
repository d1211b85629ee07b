"""The generated test models of the PBR proofs, one point each (in the spirit of the Khronos glTF
Asset Generator). Every builder writes PATH and returns the geometry the proof rasterises in numpy
(world positions, triangles, per-vertex attributes) with what it needs to know about the materials.

`python3 models.py OUT_DIR` writes every model (for `gltf-validator`, a development check)."""
import argparse
import math
import os

import numpy as np

import gltf
import images

METALLIC = (0.0, 0.25, 0.5, 0.75, 1.0)
ROUGHNESS = (0.2, 0.4, 0.6, 0.8, 1.0)
BASE_COLOURS = {"grey": (0.9, 0.9, 0.9), "orange": (0.85, 0.4, 0.15)}
# Where the directional light travels (so it arrives from the upper left, in front): its node turns -Z onto it.
LIGHT_TRAVEL = (0.45, -0.5, -0.74)
LIGHT_ILLUMINANCE = 2.5  # lux: a white diffuse sphere peaks near 0.7, below the clamp of --tonemap none
SPACING = 2.25


class Geometry:
    """World-space triangles as drawn: positions (N, 3), triangles (T, 3), attributes (N, K) by name."""

    def __init__(self):
        self.positions, self.triangles, self.columns, self.parts = [], [], {}, []

    def add(self, positions, triangles, **attributes):
        offset = sum(len(p) for p in self.positions)
        self.positions.append(np.asarray(positions, float))
        self.triangles.append(np.asarray(triangles).reshape(-1, 3) + offset)
        self.parts.append({k: np.broadcast_to(np.asarray(v, float), (len(positions),) + np.shape(v)[1:])
                           if np.ndim(v) > 1 else np.broadcast_to(np.asarray(v, float), (len(positions), np.size(v)))
                           for k, v in attributes.items()})

    def arrays(self):
        """(positions, triangles, attributes (N, K), {name: slice of K})."""
        names = list(self.parts[0])
        widths = {name: self.parts[0][name].reshape(len(self.positions[0]), -1).shape[1] for name in names}
        columns, start = {}, 0
        for name in names:
            columns[name] = slice(start, start + widths[name])
            start += widths[name]
        attributes = np.concatenate([np.concatenate([part[n].reshape(len(p), -1) for n in names], axis=1)
                                     for part, p in zip(self.parts, self.positions)])
        return np.concatenate(self.positions), np.concatenate(self.triangles), attributes, columns


def sphere_grid(path, base, light=True, roughness_values=ROUGHNESS, metallic_values=METALLIC, segments=64, rings=32):
    """5 x 5 spheres of radius 1: metallic grows down the rows, roughness to the right along the columns;
    one mesh per material over the same accessors; one directional KHR_lights_punctual light."""
    doc = gltf.Gltf()
    sphere = gltf.uv_sphere(1.0, segments, rings)
    shared = doc.primitive(sphere["POSITION"], sphere["indices"], NORMAL=sphere["NORMAL"])
    geometry = Geometry()
    materials = []
    for row, metallic in enumerate(metallic_values):
        for column, roughness in enumerate(roughness_values):
            index = doc.material(name=f"metallic {metallic} roughness {roughness}", pbrMetallicRoughness={
                "baseColorFactor": [*map(float, base), 1.0], "metallicFactor": metallic, "roughnessFactor": roughness})
            mesh = doc.mesh([dict(shared, material=index)])
            centre = np.array([(column - 2) * SPACING, (2 - row) * SPACING, 0.0])
            doc.node(mesh=mesh, translation=centre)
            geometry.add(sphere["POSITION"] + centre, sphere["indices"], normal=sphere["NORMAL"],
                         material=np.full((1,), float(len(materials))))
            materials.append((metallic, roughness))
    if light:
        doc.light("directional", direction=LIGHT_TRAVEL, intensity=LIGHT_ILLUMINANCE)
    doc.save(path)
    return geometry, materials


def mirror_sphere(path, segments=128, rings=64):
    """One sphere, metallic 1, roughness 0, white: a mirror."""
    doc = gltf.Gltf()
    sphere = gltf.uv_sphere(1.0, segments, rings)
    material = doc.material(name="mirror", pbrMetallicRoughness={"baseColorFactor": [1, 1, 1, 1],
                                                                  "metallicFactor": 1.0, "roughnessFactor": 0.0})
    doc.node(mesh=doc.mesh([doc.primitive(sphere["POSITION"], sphere["indices"], material, NORMAL=sphere["NORMAL"])]))
    doc.save(path)
    geometry = Geometry()
    geometry.add(sphere["POSITION"], sphere["indices"], normal=sphere["NORMAL"])
    return geometry


def checker_png(size=8, a=(0.9, 0.2, 0.1), b=(0.1, 0.5, 0.9)):
    i, j = np.meshgrid(np.arange(size), np.arange(size))
    pixels = np.where(((i + j) % 2 == 0)[..., None], np.array(a), np.array(b))
    return images.encode_png(pixels)


def textured_lit_sphere(path, light_travel=LIGHT_TRAVEL):
    """A checker-textured, half-metallic sphere with one directional light: a picture whose every
    feature (texture, highlight, environment reflection) turns with the model."""
    doc = gltf.Gltf()
    sphere = gltf.uv_sphere(1.0, 192, 96)  # fine facets: turned, the flat-facet shading differs less
    texture = doc.texture(checker_png())
    material = doc.material(name="checker", pbrMetallicRoughness={
        "baseColorTexture": {"index": texture}, "metallicFactor": 0.5, "roughnessFactor": 0.45})
    doc.node(mesh=doc.mesh([doc.primitive(sphere["POSITION"], sphere["indices"], material, NORMAL=sphere["NORMAL"],
                                          TEXCOORD_0=sphere["TEXCOORD_0"])]))
    doc.light("directional", direction=light_travel, intensity=2.0)
    doc.save(path)


def _sphere_node(doc, material, sphere, **attributes):
    prim = doc.primitive(sphere["POSITION"], sphere["indices"], material, NORMAL=sphere["NORMAL"], **attributes)
    return doc.node(mesh=doc.mesh([prim]))


def unlit_sphere(path, base=(0.2, 0.5, 0.8)):
    """KHR_materials_unlit: the pixel is the base colour factor (linear), whatever the light."""
    doc = gltf.Gltf()
    material = doc.material(name="unlit", pbrMetallicRoughness={"baseColorFactor": [*base, 1.0]},
                            extensions={"KHR_materials_unlit": {}})
    _sphere_node(doc, material, gltf.uv_sphere(1.0, 48, 24))
    doc.light("directional", direction=LIGHT_TRAVEL, intensity=3.0)
    doc.save(path)


def emissive_sphere(path, emissive=(0.3, 0.5, 0.1), strength=2.5):
    """A black, fully rough dielectric that only emits; its one light has intensity 0, so no default
    lights are added and nothing but the emission reaches the camera."""
    doc = gltf.Gltf()
    material = doc.material(name="emissive", emissiveFactor=list(emissive), pbrMetallicRoughness={
        "baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0.0, "roughnessFactor": 1.0},
        extensions={"KHR_materials_emissive_strength": {"emissiveStrength": strength}})
    _sphere_node(doc, material, gltf.uv_sphere(1.0, 48, 24))
    doc.light("directional", direction=LIGHT_TRAVEL, intensity=0.0)
    doc.save(path)


# COLOR_0 variants: (name, components, component type, normalised, scale of the stored integers)
COLOR_VARIANTS = [("vec3_float", 3, gltf.FLOAT, False, 1), ("vec4_float", 4, gltf.FLOAT, False, 1),
                  ("vec3_u8", 3, gltf.UNSIGNED_BYTE, True, 255), ("vec4_u8", 4, gltf.UNSIGNED_BYTE, True, 255),
                  ("vec3_u16", 3, gltf.UNSIGNED_SHORT, True, 65535), ("vec4_u16", 4, gltf.UNSIGNED_SHORT, True, 65535)]
VERTEX_COLOUR = (0.6, 0.8, 0.4, 1.0)


def vertex_colour_sphere(path, variant, base=(0.9, 0.7, 0.5)):
    """A lit sphere whose COLOR_0 is one constant colour (stored as the variant says; the value is a
    multiple of 1/scale so every variant decodes to the same number). Returns that decoded colour."""
    name, components, component, normalized, scale = variant
    colour = np.round(np.array(VERTEX_COLOUR[:components]) * scale) / scale
    doc = gltf.Gltf()
    material = doc.material(name="colour", pbrMetallicRoughness={"baseColorFactor": [*base, 1.0],
                                                                 "metallicFactor": 0.0, "roughnessFactor": 0.6})
    sphere = gltf.uv_sphere(1.0, 48, 24)
    stored = np.tile(np.round(colour * scale) if scale > 1 else colour, (len(sphere["POSITION"]), 1))
    _sphere_node(doc, material, sphere, COLOR_0=(stored, component, normalized))
    doc.light("directional", direction=LIGHT_TRAVEL, intensity=LIGHT_ILLUMINANCE)
    doc.save(path)
    return colour[:3]


def plain_lit_sphere(path, base, metallic=0.0, roughness=0.6):
    doc = gltf.Gltf()
    material = doc.material(name="plain", pbrMetallicRoughness={"baseColorFactor": [*map(float, base), 1.0],
                                                                "metallicFactor": metallic, "roughnessFactor": roughness})
    _sphere_node(doc, material, gltf.uv_sphere(1.0, 48, 24))
    doc.light("directional", direction=LIGHT_TRAVEL, intensity=LIGHT_ILLUMINANCE)
    doc.save(path)


def transform_matrix(offset, rotation, scale):
    """KHR_texture_transform: translation * rotation * scale, the rotation "counter-clockwise around the
    origin" in uv space, where v points down: (1, 0) turns towards (0, -1), so
    u' = cos r (sx u) + sin r (sy v) + ox, v' = -sin r (sx u) + cos r (sy v) + oy.
    The extension's GLSL listing reads as the opposite turn; that listing is the known erratum
    (KhronosGroup/glTF issue #1563), and its prose, the sample model TextureTransformTest and the
    implementations agree with the matrix here. The `rotation-transposed` twin uses the listing."""
    c, s = math.cos(rotation), math.sin(rotation)
    return np.array([[c, s, offset[0]], [-s, c, offset[1]], [0, 0, 1]]) @ np.diag([scale[0], scale[1], 1.0])


TEXTURE_TRANSFORM = {"offset": [0.1, 0.2], "rotation": 0.3, "scale": [1.5, 0.75]}


def texture_transform_quad(path, baked):
    """An unlit quad with a checker base colour texture: with KHR_texture_transform, or (baked) with the
    transform applied to its TEXCOORD_0 instead."""
    doc = gltf.Gltf()
    texture = doc.texture(checker_png(8), mag=9729, min_filter=9729)
    info = {"index": texture}
    shape = gltf.quad(2.0, 2.0)
    uvs = shape["TEXCOORD_0"]
    if baked:
        m = transform_matrix(TEXTURE_TRANSFORM["offset"], TEXTURE_TRANSFORM["rotation"], TEXTURE_TRANSFORM["scale"])
        uvs = (np.c_[uvs, np.ones(len(uvs))] @ m.T)[:, :2]
    else:
        info["extensions"] = {"KHR_texture_transform": TEXTURE_TRANSFORM}
        doc.used.add("KHR_texture_transform")
    material = doc.material(name="transformed", pbrMetallicRoughness={"baseColorTexture": info},
                            extensions={"KHR_materials_unlit": {}})
    prim = doc.primitive(shape["POSITION"], shape["indices"], material, NORMAL=shape["NORMAL"], TEXCOORD_0=uvs)
    doc.node(mesh=doc.mesh([prim]))
    doc.save(path)


def quantized_sphere(path, quantized):
    """KHR_mesh_quantization: POSITION as normalised SHORT (value / 32767), or (not quantized) the same
    decoded values as float. Both files describe the same positions."""
    doc = gltf.Gltf()
    sphere = gltf.uv_sphere(1.0, 48, 24)
    stored = np.round(sphere["POSITION"] * 32767)
    material = doc.material(name="q", pbrMetallicRoughness={"baseColorFactor": [0.8, 0.6, 0.3, 1.0],
                                                            "metallicFactor": 0.3, "roughnessFactor": 0.5})
    if quantized:
        doc.used.add("KHR_mesh_quantization")
        doc.doc["extensionsRequired"] = ["KHR_mesh_quantization"]
        prim = {"attributes": {"POSITION": doc.accessor(stored, gltf.SHORT, normalized=True, bounds=True),
                               "NORMAL": doc.accessor(sphere["NORMAL"])},
                "indices": doc.accessor(sphere["indices"].reshape(-1), gltf.UNSIGNED_INT,
                                        target=gltf.ELEMENT_ARRAY_BUFFER), "material": material}
        # min/max of a normalised accessor are its stored integers
    else:
        prim = doc.primitive((stored / 32767).astype(np.float32), sphere["indices"], material, NORMAL=sphere["NORMAL"])
    doc.node(mesh=doc.mesh([prim]))
    doc.light("directional", direction=LIGHT_TRAVEL, intensity=LIGHT_ILLUMINANCE)
    doc.save(path)


def normal_tilt(angle):
    """The tangent-space normal (0, sin a, cos a) as an 8-bit normal texture stores it, and the unit
    normal that texel decodes to (2 c / 255 - 1, normalised): the tilt the geometry must match."""
    n = np.array([0.0, math.sin(angle), math.cos(angle)])
    texel = np.round((n + 1) / 2 * 255)
    decoded = texel / 255 * 2 - 1
    return texel, decoded / np.linalg.norm(decoded)


def tilted_quad(path, angle, normal_map):
    """A lit quad facing the camera with a normal map of one constant tilt about its tangent (+X), or
    (not normal_map) the plain quad turned so its geometric normal is that decoded normal."""
    doc = gltf.Gltf()
    texel, normal = normal_tilt(angle)
    shape = gltf.quad(2.0, 2.0)
    fields = {"name": "tilt", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1.0],
                                                        "metallicFactor": 0.0, "roughnessFactor": 0.5}}
    if normal_map:
        fields["normalTexture"] = {"index": doc.texture(images.encode_png(np.tile(texel / 255, (4, 4, 1))))}
    material = doc.material(**fields)
    prim = doc.primitive(shape["POSITION"], shape["indices"], material, NORMAL=shape["NORMAL"],
                         TEXCOORD_0=shape["TEXCOORD_0"], TANGENT=shape["TANGENT"])
    rotation = [0, 0, 0, 1] if normal_map else gltf.rotation_from_to((0, 0, 1), normal)
    doc.node(mesh=doc.mesh([prim]), rotation=rotation)
    doc.light("directional", direction=(0.2, -0.6, -0.77), intensity=2.0)
    doc.save(path)
    return normal


POINT_LIGHT = {"position": (0.3, 0.2, 0.9), "intensity": 1.5, "range": 1.6}
SPOT_LIGHT = {"position": (-0.1, 0.1, 1.2), "travel": (0.25, -0.15, -1.0), "intensity": 3.0, "inner": 0.25,
              "outer": 0.55}


def punctual_quad(path, kind):
    """A rough white quad of side 2 at z = 0 lit by one point light with a range, or one spot light."""
    doc = gltf.Gltf()
    shape = gltf.quad(2.0, 2.0)
    material = doc.material(name="white", pbrMetallicRoughness={"baseColorFactor": [0.9, 0.9, 0.9, 1.0],
                                                                "metallicFactor": 0.0, "roughnessFactor": 0.7})
    doc.node(mesh=doc.mesh([doc.primitive(shape["POSITION"], shape["indices"], material, NORMAL=shape["NORMAL"])]))
    if kind == "point":
        doc.light("point", position=POINT_LIGHT["position"], intensity=POINT_LIGHT["intensity"],
                  range_=POINT_LIGHT["range"])
    else:
        doc.light("spot", position=SPOT_LIGHT["position"], direction=SPOT_LIGHT["travel"],
                  intensity=SPOT_LIGHT["intensity"], inner=SPOT_LIGHT["inner"], outer=SPOT_LIGHT["outer"])
    doc.save(path)
    return shape


DEBUG_FACTORS = {"metallic": 0.8, "roughness": 0.6, "alpha": 0.4, "base": (0.3, 0.6, 0.9)}


def second_uv(uv):
    """The TEXCOORD_1 of the debug quad: another affine map of the quad, so no set can pass for the other."""
    return np.stack([0.15 + 0.7 * uv[:, 1], 0.9 - 0.55 * uv[:, 0]], axis=-1)


def ramp_texture(size=8):
    """An RGBA texture of size x size texels, each channel a distinct function of the texel (i column,
    j row from the top): R = (i + j) / (2 size - 2) (occlusion), G = j / (size - 1) (roughness),
    B = i / (size - 1) (metallic), A = 1."""
    i, j = np.meshgrid(np.arange(size), np.arange(size))
    return np.stack([(i + j) / (2 * size - 2), j / (size - 1), i / (size - 1), np.ones_like(i, float)], axis=-1)


def debug_quad(path):
    """A quad whose metallic-roughness texture reads TEXCOORD_0 and whose occlusion texture reads
    TEXCOORD_1, both the ramp texture with NEAREST filtering (each pixel shows one texel's value)."""
    doc = gltf.Gltf()
    shape = gltf.quad(2.0, 2.0)
    texture = doc.texture(images.encode_png(ramp_texture()), mag=9728, min_filter=9728, wrap=33071)
    material = doc.material(name="debug", pbrMetallicRoughness={
        "baseColorFactor": [*DEBUG_FACTORS["base"], DEBUG_FACTORS["alpha"]], "metallicFactor": DEBUG_FACTORS["metallic"],
        "roughnessFactor": DEBUG_FACTORS["roughness"], "metallicRoughnessTexture": {"index": texture}},
        occlusionTexture={"index": texture, "texCoord": 1})
    prim = doc.primitive(shape["POSITION"], shape["indices"], material, NORMAL=shape["NORMAL"],
                         TEXCOORD_0=shape["TEXCOORD_0"], TEXCOORD_1=second_uv(shape["TEXCOORD_0"]))
    doc.node(mesh=doc.mesh([prim]))
    doc.save(path)
    return shape


def _unlit(doc, name, colour, alpha=1.0, **fields):
    return doc.material(name=name, pbrMetallicRoughness={"baseColorFactor": [*colour, alpha], **fields.pop("pbr", {})},
                        extensions={"KHR_materials_unlit": {}}, **fields)


def mask_quad(path, cutoff=0.5):
    """MASK: an unlit white quad whose base colour alpha steps by texel column, (i + 0.5) / 8 (NEAREST)."""
    doc = gltf.Gltf()
    i = np.tile(np.arange(8), (8, 1))
    texels = np.stack([np.ones((8, 8)), np.ones((8, 8)), np.ones((8, 8)), (i + 0.5) / 8], axis=-1)
    texture = doc.texture(images.encode_png(texels), mag=9728, min_filter=9728, wrap=33071)
    material = _unlit(doc, "mask", (1.0, 1.0, 1.0), alphaMode="MASK", alphaCutoff=cutoff,
                      pbr={"baseColorTexture": {"index": texture}})
    shape = gltf.quad(2.0, 2.0)
    doc.node(mesh=doc.mesh([doc.primitive(shape["POSITION"], shape["indices"], material, NORMAL=shape["NORMAL"],
                                          TEXCOORD_0=shape["TEXCOORD_0"])]))
    doc.save(path)
    return shape, texels[..., 3]


def back_facing_quad(path, double_sided, colour=(0.2, 0.7, 0.4)):
    """An unlit quad turned 180 degrees about +Y, so the camera sees its back face."""
    doc = gltf.Gltf()
    material = _unlit(doc, "back", colour, doubleSided=double_sided)
    shape = gltf.quad(2.0, 2.0)
    doc.node(mesh=doc.mesh([doc.primitive(shape["POSITION"], shape["indices"], material, NORMAL=shape["NORMAL"])]),
             rotation=[0, 1, 0, 0])
    doc.save(path)
    return shape


BLEND_NEAR, BLEND_FAR = (0.9, 0.2, 0.1), (0.1, 0.3, 0.9)


def blend_pair(path, alpha=0.5):
    """BLEND: two unlit half-transparent quads overlapping in x/y, the near one (z = 0.5) first in the file,
    so drawing in file order (not far to near) gives a different picture."""
    doc = gltf.Gltf()
    near, far = gltf.quad(1.2, 1.2, (0.3, 0.3, 0.5)), gltf.quad(1.2, 1.2, (-0.3, -0.3, 0.0))
    for name, shape, colour in (("near", near, BLEND_NEAR), ("far", far, BLEND_FAR)):
        material = _unlit(doc, name, colour, alpha, alphaMode="BLEND")
        doc.node(mesh=doc.mesh([doc.primitive(shape["POSITION"], shape["indices"], material, NORMAL=shape["NORMAL"])]))
    doc.save(path)
    return near, far


def all_models(folder):
    os.makedirs(folder, exist_ok=True)
    for name, base in BASE_COLOURS.items():
        sphere_grid(os.path.join(folder, f"grid_{name}.gltf"), base)
        sphere_grid(os.path.join(folder, f"furnace_{name}.gltf"), base, light=False)
    mirror_sphere(os.path.join(folder, "mirror_sphere.gltf"))
    textured_lit_sphere(os.path.join(folder, "textured_lit_sphere.gltf"))
    unlit_sphere(os.path.join(folder, "unlit_sphere.gltf"))
    emissive_sphere(os.path.join(folder, "emissive_sphere.gltf"))
    for variant in COLOR_VARIANTS:
        vertex_colour_sphere(os.path.join(folder, f"colour_{variant[0]}.gltf"), variant)
    for baked in (False, True):
        texture_transform_quad(os.path.join(folder, f"texture_transform_{'baked' if baked else 'ext'}.gltf"), baked)
    for quantized in (False, True):
        quantized_sphere(os.path.join(folder, f"positions_{'short' if quantized else 'float'}.gltf"), quantized)
    for normal_map in (False, True):
        tilted_quad(os.path.join(folder, f"tilt_{'normal_map' if normal_map else 'geometry'}.gltf"), 0.5, normal_map)
    debug_quad(os.path.join(folder, "debug_quad.gltf"))
    mask_quad(os.path.join(folder, "mask_quad.gltf"))
    for double_sided in (False, True):
        back_facing_quad(os.path.join(folder, f"back_facing_{'double' if double_sided else 'single'}.gltf"),
                         double_sided)
    blend_pair(os.path.join(folder, "blend_pair.gltf"))
    for kind in ("point", "spot"):
        punctual_quad(os.path.join(folder, f"{kind}_light_quad.gltf"), kind)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out", help="the folder the models are written to")
    all_models(parser.parse_args().out)
