"""--bits 16: honoured for the float-valued modes (coordinates, normals), refused by name for the rest.

usage: bits_test.py QUATVIEW MODEL OUTPUT_DIR   (MODEL: a smooth one, the torus knot, so normals vary)
The 16-bit PNG must say 16 bits in its IHDR, and its values must be the 8-bit render's: v16 >> 8 within 1
of v8 (coordinates: both from the one float pass, so everywhere; normals: the 8-bit image is the 4x MSAA
render over the background, so inside the model, away from its edges and folds: where a pixel and its 8
neighbours are covered and the field is locally linear (second differences within 4 levels of 8 bits),
so the mean of the samples a pixel averages is its centre value).
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
from png_samples import read_png  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("quatview", help="the quatview binary")
parser.add_argument("model", help="the model to render")
parser.add_argument("out", help="the folder to write into")
args = parser.parse_args()
quatview, model, out = args.quatview, args.model, os.path.join(args.out, "bits")
os.makedirs(out, exist_ok=True)
failures = []
VIEW = [model, "--size", "192x192", "--axis-angle", "1,1,0,35"]


def check(name, condition, detail=""):
    if not condition:
        failures.append(f"{name}: {detail}")
    print(("ok   " if condition else "FAIL ") + name)


def render(name, *args):
    path = os.path.join(out, name)
    done = subprocess.run([quatview, "render", "-o", path, *VIEW, *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"render {name} failed: {done.stderr}")
    return read_png(path)


for shading in ("coordinates", "normals"):
    w8, h8, d8, c8, rows8 = render(f"{shading}8.png", "--shading", shading)
    w16, h16, d16, c16, rows16 = render(f"{shading}16.png", "--shading", shading, "--bits", "16")
    check(f"{shading}: IHDR says 8 and 16 bits, RGBA", (d8, c8, d16, c16) == (8, 6, 16, 6), f"{d8} {c8} {d16} {c16}")

    def inside(x, y):
        if not (0 < x < w16 - 1 and 0 < y < h16 - 1):
            return False
        around = [rows16[y + dy][x + dx] for dx in (-1, 0, 1) for dy in (-1, 0, 1)]
        if any(p[3] != 65535 for p in around):
            return False
        centre, left, right, up, down = rows16[y][x], rows16[y][x - 1], rows16[y][x + 1], rows16[y - 1][x], rows16[y + 1][x]
        return all(abs(left[c] + right[c] - 2 * centre[c]) <= 1024 and abs(up[c] + down[c] - 2 * centre[c]) <= 1024
                   for c in range(3))

    compared, worst, colours = 0, 0, set()
    for y in range(h16):
        for x in range(w16):
            if shading == "normals" and not inside(x, y):
                continue
            p16, p8 = rows16[y][x], rows8[y][x]
            channels = range(4) if shading == "coordinates" else range(3)
            worst = max(worst, max(abs((p16[c] >> 8) - p8[c]) for c in channels))
            compared += 1
            if p16[3]:
                colours.add(p16[:3])
    # Not a vacuous pass: a good part of the image is compared, and it holds many different values.
    print(f"  {shading}: largest difference {worst} over {compared} pixels, {len(colours)} distinct colours")
    check(f"{shading}: 16-bit >> 8 within 1 of 8-bit", worst <= 1 and compared >= 0.1 * w16 * h16 and len(colours) > 50,
          f"largest difference {worst} over {compared} pixels, {len(colours)} distinct colours")

# Refused by name where 16 bits mean nothing (or the image is not the float pass).
for args, text in [
    (["--shading", "silhouette"], "--shading silhouette is 0 or 1 per pixel, exact in 8 bits"),
    ([], "--shading lit is drawn as 8-bit sRGB colour"),
    (["--shading", "roughness"], "--shading roughness is drawn as 8-bit sRGB colour"),
    (["--shading", "coordinates", "--turntable", "2"], "16 is for single renders; a sequence writes 8-bit PNG frames"),
]:
    path = os.path.join(out, "never_%d.png" if "--turntable" in args else "never.png")
    done = subprocess.run([quatview, "render", "-o", path, "--bits", "16", *args], capture_output=True, text=True)
    check(f"refused: {' '.join(args) or 'lit'}",
          done.returncode == 2 and done.stderr.startswith("quatview: error: --bits: ") and text in done.stderr,
          done.stderr)
done = subprocess.run([quatview, "render", "-o", os.path.join(out, "c.pfm"), "--shading", "coordinates", "--bits",
                       "16"], capture_output=True, text=True)
check("refused: a PFM", done.returncode == 2 and "writes 32-bit floats" in done.stderr, done.stderr)

print("\n".join(failures) if failures else "all passed")
sys.exit(1 if failures else 0)
