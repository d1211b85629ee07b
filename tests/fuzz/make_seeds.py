#!/usr/bin/env python3
"""Write the seed corpus of one fuzz harness into OUTDIR (outside the repository).

  python3 tests/fuzz/make_seeds.py keyframes|recording|png|pfm|command_line OUTDIR

(fuzz_gltf_loader's seeds come from make_corpus.py.) Seeds are small valid files of every form the
reader accepts, plus the regression inputs of that harness (tests/fuzz/regressions/KIND/), so each run
starts from what was once a bug.
"""
import argparse
import glob
import json
import os
import shutil
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def keyframes():
    yield "keys_three.json", open(os.path.join(ROOT, "tests", "data", "keys_three.json"), "rb").read()
    yield "example.json", json.dumps({"interpolation": "slerp", "keyframes": [
        {"time": 0, "orientation": [1, 0, 0, 0]}, {"time": 2, "axis_angle": [0, 0, 1, 90]}]}).encode()
    yield "squad_loop.json", json.dumps({"interpolation": "squad", "loop": True, "keyframes": [
        {"time": -1.5, "axis_angle": [0, 2, 0, -30]}, {"time": 0.25, "axis_angle": [1, 1, 0, 810]},
        {"time": 3, "orientation": [0.70710677, 0, 0.70710677, 0]},
        {"time": 4.5, "orientation": [0, 3, 0, 4]}]}).encode()
    yield "written.json", (b'{\n  "interpolation": "squad",\n  "loop": true,\n  "keyframes": [\n'
                           b'    {"time": 0.0, "orientation": [1.0, 0.0, 0.0, 0.0]},\n'
                           b'    {"time": 2.5, "orientation": [0.70710677, 0.0, 0.0, 0.70710677]}\n  ]\n}\n')


def recording():
    events = [
        {"frame": 0, "type": "resize", "width": 320, "height": 200},
        {"frame": 0, "type": "cursor", "x": 10.5, "y": 20.25},
        {"frame": 1, "type": "button", "x": 10.5, "y": 20.25, "button": 0, "action": 1, "mods": 1},
        {"frame": 2, "type": "cursor", "x": 40, "y": 30},
        {"frame": 3, "type": "button", "x": 40, "y": 30, "button": 0, "action": 0, "mods": 0},
        {"frame": 4, "type": "key", "key": 75, "action": 1, "mods": 0},
        {"frame": 4, "type": "key", "key": 32, "action": 1, "mods": 0},
        {"frame": 5, "type": "tick", "seconds": 0.016},
        {"frame": 6, "type": "scroll", "x": 0, "y": -2},
        {"frame": 7, "type": "drop", "paths": ["/tmp/x y.glb", "b.gltf"]},
    ]
    yield "every_type.json", json.dumps({"quatview_events": 1, "window": [640, 480], "frames": 8,
                                         "events": events}, indent=1).encode()
    yield "no_frames.json", json.dumps({"window": [10, 10], "events": events[:3]}).encode()
    yield "empty.json", b'{"quatview_events": 1, "window": [64, 48], "frames": 0, "events": []}'


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(width, height, bit_depth, color_type, rows, extra=b"", interlace=0):
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, interlace)
    raw = b"".join(b"\0" + row for row in rows)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + extra + png_chunk(b"IDAT", zlib.compress(raw)) +
            png_chunk(b"IEND", b""))


def pngs():
    w, h = 4, 3
    yield "rgba8.png", png(w, h, 8, 6, [bytes(sum(([x * 60, y * 80, 200, 255 - x * 50] for x in range(w)), []))
                                          for y in range(h)])
    yield "rgb8.png", png(w, h, 8, 2, [bytes(sum(([x * 60, y * 80, 9] for x in range(w)), [])) for y in range(h)])
    yield "gray1.png", png(8, 2, 1, 0, [b"\xa5", b"\x5a"])
    yield "gray16.png", png(w, h, 16, 0, [b"".join(struct.pack(">H", x * 9000 + y) for x in range(w)) for y in range(h)])
    yield "rgba16.png", png(2, 2, 16, 6, [b"\x12\x34" * 8, b"\xff\xff" * 8])
    yield "gray_alpha.png", png(w, h, 8, 4, [bytes(sum(([x * 60, 128] for x in range(w)), [])) for y in range(h)])
    palette = png_chunk(b"PLTE", bytes([255, 0, 0, 0, 255, 0, 0, 0, 255])) + png_chunk(b"tRNS", b"\x80")
    yield "palette2.png", png(w, h, 2, 3, [bytes([0b00011000]) for y in range(h)], palette)
    yield "gamma.png", png(w, h, 8, 2, [bytes(sum(([x * 60, y * 80, 9] for x in range(w)), [])) for y in range(h)],
                           png_chunk(b"gAMA", struct.pack(">I", 100000)))
    # Adam7 interlaced 2x2 gray: passes 1 (1 pixel), 6 (1 pixel), 7 (1 row of 2 pixels).
    yield "interlaced.png", png(2, 2, 8, 0, [b"\x10", b"\x20", b"\x30\x40"], interlace=1)


def pfms():
    yield "rgb_le.pfm", b"PF\n2 2\n-1.0\n" + struct.pack("<12f", *[i / 12 for i in range(12)])
    yield "gray_be.pfm", b"Pf\n3 1\n1.0\n" + struct.pack(">3f", 0.5, -1.0, 1e30)
    yield "gray_le_inf.pfm", b"Pf\n2 1\n-1\n" + struct.pack("<2f", float("inf"), float("nan"))


def command_lines():
    """argv of every command, one word a line (fuzz_command_line), with most of each one's flags."""
    lines = {
        "view": ["view", "m.glb", "--size", "800x600", "--orientation", "1,0,0,0", "--axis-angle", "0,1,0,30",
                 "--projection", "ortho", "--fov", "60", "--zoom", "2", "--up", "+Z", "--shading", "normals",
                 "--background", "0.1,0.2,0.3", "--tonemap", "aces", "--exposure", "1", "--grid", "--wireframe",
                 "--energy-compensation", "off", "--camera", "0", "--animation", "walk", "--no-hud",
                 "--hud-scale", "2", "--watch", "--record", "e.json", "--keyframes", "k.json", "--limit",
                 "vertices=10", "--resource-dir", ".", "--strict", "--scene", "1", "--verbose"],
        "render": ["render", "m.gltf", "-o", "frame_%04d.png", "--turntable", "8", "--axis", "1,1,0", "--size",
                   "64x64", "--background", "none", "--environment", "none", "--bits", "8", "--backend", "osmesa",
                   "--max-frame-bytes", "100000000", "--point-size", "3", "--quiet"],
        "render_animation": ["render", "m.glb", "--animation", "0", "--fps", "24", "-o", "a_%d.png"],
        "render_keyframes": ["render", "--keyframes", "k.json", "--frames", "5", "-o", "k_%03d.png"],
        "render_depth": ["render", "--shading", "coordinates", "-o", "c.pfm", "--depth", "d.pfm", "--time", "0.5",
                         "--animation", "1"],
        "render_stdout": ["render", "-o", "-", "--shading", "normals", "--bits", "16"],
        "batch": ["render", "--batch", "jobs.jsonl", "--size", "32x32", "--axis-angle", "0,0,1,45"],
        "compare": ["compare", "a.png", "b.png", "--diff", "d.png", "--tolerance", "3", "--max-fraction", "0.01",
                    "--max-image-bytes", "1000", "--json"],
        "verify": ["verify", "m.glb", "--axis-angle", "1,0,0,90", "--max-error-deg", "0.1", "--image", "c.png",
                   "--depth", "d.pfm", "--camera", "cam", "--json"],
        "info": ["info", "a.glb", "b.gltf", "--json", "--limit=image-bytes=5"],
        "animate": ["animate", "m.glb", "--times", "0,0.5,1", "--animation", "0", "--json"],
        "thumbnail": ["thumbnail", "m.glb", "t.png", "128", "--time-limit", "5"],
        "validate": ["validate", "a.glb", "b.glb", "--strict", "--json"],
        "help": ["help", "render"],
        "version": ["--version"],
    }
    for name, words in lines.items():
        yield name + ".txt", "\n".join(words).encode()


SEEDS = {"keyframes": keyframes, "recording": recording, "png": pngs, "pfm": pfms, "command_line": command_lines}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("kind", choices=sorted(SEEDS))
    parser.add_argument("out", help="the seed folder")
    args = parser.parse_args()
    kind, out = args.kind, args.out
    os.makedirs(out, exist_ok=True)
    for name, data in SEEDS[kind]():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
    for path in glob.glob(os.path.join(HERE, "regressions", kind, "*")):
        shutil.copy(path, os.path.join(out, "regression_" + os.path.basename(path)))


if __name__ == "__main__":
    main()
