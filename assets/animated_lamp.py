#!/usr/bin/env python3
"""Write animated_lamp.gltf: a table lamp whose bulb pulses, drawn with KHR_animation_pointer, for looking
at an animated light. Standard library only, deterministic (the same bytes every run).

A round base, a stem and an open conical shade (double-sided, warm fabric) over a bulb, standing on a
square floor. A KHR_lights_punctual point light sits in the bulb; one 2-second animation pulses its
intensity (CUBICSPLINE, 2 to 14 candela and back, flat tangents at the keys) and, in step, the bulb's
KHR_materials_emissive_strength (1 to 6), both through KHR_animation_pointer. Usage:
animated_lamp.py [OUT.gltf] (default next to this script)."""
import argparse
import base64
import json
import math
import os
import struct

SEGMENTS = 48


def lathe(profile, segments=SEGMENTS):
    """A surface of revolution about +Y of (radius, y) points, top to bottom: positions, normals, indices."""
    positions, normals, indices = [], [], []
    rows = len(profile)
    for i, (r, y) in enumerate(profile):
        # The profile's normal from its neighbours (outwards), turned round the axis.
        r0, y0 = profile[max(i - 1, 0)]
        r1, y1 = profile[min(i + 1, rows - 1)]
        dr, dy = r1 - r0, y1 - y0
        nr, ny = -dy, dr
        length = math.hypot(nr, ny) or 1.0
        nr, ny = nr / length, ny / length
        if dy > 0:  # a profile drawn upwards: flip to point away from the axis
            nr, ny = -nr, -ny
        for j in range(segments + 1):
            phi = 2 * math.pi * j / segments
            s, c = math.sin(phi), math.cos(phi)
            positions.append((r * s, y, r * c))
            normals.append((nr * s, ny, nr * c))
    for i in range(rows - 1):
        for j in range(segments):
            a, b = i * (segments + 1) + j, (i + 1) * (segments + 1) + j
            indices += [a, b, a + 1, a + 1, b, b + 1]
    return positions, normals, indices


def sphere(radius, centre_y, rings=16):
    profile = [(radius * math.sin(math.pi * i / rings), centre_y + radius * math.cos(math.pi * i / rings))
               for i in range(rings + 1)]
    positions, _, indices = lathe(profile)
    normals = []
    for x, y, z in positions:
        n = math.sqrt(x * x + (y - centre_y) ** 2 + z * z) or 1.0
        normals.append((x / n, (y - centre_y) / n, z / n))
    return positions, normals, indices


class Buffer:
    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, values, kind, fmt, component, target=None, bounds=False):
        while len(self.data) % 4:
            self.data.append(0)
        flat = [v for item in values for v in (item if isinstance(item, tuple) else (item,))]
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(flat) * struct.calcsize("<" + fmt)}
        if target:
            view["target"] = target
        self.data += struct.pack("<%d%s" % (len(flat), fmt), *flat)
        self.views.append(view)
        accessor = {"bufferView": len(self.views) - 1, "componentType": component, "count": len(values),
                    "type": kind}
        if bounds:
            rows = [v if isinstance(v, tuple) else (v,) for v in values]
            accessor["min"] = [min(v[k] for v in rows) for k in range(len(rows[0]))]
            accessor["max"] = [max(v[k] for v in rows) for k in range(len(rows[0]))]
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", nargs="?", help="the model to write (default: %(default)s)",
                        default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "animated_lamp.gltf"))
    out = parser.parse_args().out
    buffer = Buffer()

    def mesh(name, part, material):
        positions, normals, indices = part
        positions = [tuple(round(c, 6) for c in p) for p in positions]
        normals = [tuple(round(c, 6) for c in n) for n in normals]
        attributes = {"POSITION": buffer.add(positions, "VEC3", "f", 5126, 34962, bounds=True),
                      "NORMAL": buffer.add(normals, "VEC3", "f", 5126, 34962)}
        return {"name": name, "primitives": [{"attributes": attributes, "material": material,
                                               "indices": buffer.add(indices, "SCALAR", "H", 5123, 34963)}]}

    base = lathe([(0.0, 0.06), (0.34, 0.06), (0.38, 0.03), (0.38, 0.0)])
    stem = lathe([(0.035, 0.62), (0.035, 0.06)])
    shade = lathe([(0.2, 0.98), (0.42, 0.6)])
    bulb = sphere(0.085, 0.68)
    floor = ([(-0.9, 0, -0.9), (0.9, 0, -0.9), (0.9, 0, 0.9), (-0.9, 0, 0.9)], [(0, 1, 0)] * 4, [0, 2, 1, 0, 3, 2])
    meshes = [mesh("base", base, 0), mesh("stem", stem, 0), mesh("shade", shade, 1), mesh("bulb", bulb, 2),
              mesh("floor", floor, 3)]

    # The pulse: intensity and emissive strength, CUBICSPLINE with flat tangents (in, value, out per key).
    times = [0.0, 1.0, 2.0]
    intensity = [0.0, 2.0, 0.0, 0.0, 14.0, 0.0, 0.0, 2.0, 0.0]
    strength = [0.0, 1.0, 0.0, 0.0, 6.0, 0.0, 0.0, 1.0, 0.0]
    time_accessor = buffer.add(times, "SCALAR", "f", 5126, bounds=True)
    samplers = [{"input": time_accessor, "output": buffer.add(values, "SCALAR", "f", 5126),
                 "interpolation": "CUBICSPLINE"} for values in (intensity, strength)]

    def pointer(sampler, path):
        return {"sampler": sampler,
                "target": {"path": "pointer", "extensions": {"KHR_animation_pointer": {"pointer": path}}}}

    doc = {
        "asset": {"version": "2.0", "generator": "quatview assets/animated_lamp.py"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_animation_pointer"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "bulb", "type": "point", "color": [1.0, 0.78, 0.52], "intensity": 2.0}]}},
        "scene": 0,
        "scenes": [{"name": "lamp", "nodes": [0, 1, 2, 3, 4, 5]}],
        "nodes": [{"name": "base", "mesh": 0}, {"name": "stem", "mesh": 1}, {"name": "shade", "mesh": 2},
                  {"name": "bulb", "mesh": 3}, {"name": "floor", "mesh": 4},
                  {"name": "bulb light", "translation": [0, 0.68, 0], "extensions": {"KHR_lights_punctual": {
                      "light": 0}}}],
        "meshes": meshes,
        "materials": [
            {"name": "brass", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.3, 1],
                                                       "metallicFactor": 1.0, "roughnessFactor": 0.35}},
            {"name": "shade fabric", "doubleSided": True,
             "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.82, 0.66, 1], "metallicFactor": 0.0,
                                      "roughnessFactor": 0.9}},
            {"name": "bulb glass", "emissiveFactor": [1.0, 0.8, 0.55],
             "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 1.0}},
             "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0.0,
                                      "roughnessFactor": 0.2}},
            {"name": "floor", "pbrMetallicRoughness": {"baseColorFactor": [0.35, 0.3, 0.28, 1],
                                                       "metallicFactor": 0.0, "roughnessFactor": 0.8}},
        ],
        "animations": [{"name": "Pulse", "samplers": samplers, "channels": [
            pointer(0, "/extensions/KHR_lights_punctual/lights/0/intensity"),
            pointer(1, "/materials/2/extensions/KHR_materials_emissive_strength/emissiveStrength")]}],
        "accessors": buffer.accessors,
        "bufferViews": buffer.views,
        "buffers": [{"byteLength": len(buffer.data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(buffer.data)).decode()}],
    }
    with open(out, "w") as f:
        json.dump(doc, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
