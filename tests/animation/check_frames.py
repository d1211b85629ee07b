#!/usr/bin/env python3
"""Proof 3: frame k of `render --animation A --frames K` is byte-identical to `render --animation A --time t_k`.

  check_frames.py QUATVIEW OUTDIR

t_k = start + (end - start) * (k / (K - 1)) in double, start and end the animation's first and last key
times (float32, as the file stores them): scene/animation.h's animationFrameTime, printed with repr so
that quatview reads back the same double. Checked on the interpolation model (every path and mode) and
on the three-joint skin. The check can fail: a render 0.05 s after t_k must differ from frame k.
"""
import argparse
import filecmp
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import appendix_c  # noqa: E402
import make_models  # noqa: E402
from gltf_file import Gltf  # noqa: E402

FRAMES = 4
SIZE = "96x96"
CASES = [("interpolation.gltf", "InterpolationTest"), ("skin3.gltf", "Bend")]


def render(quatview, *args):
    command = [quatview, "render", *args, "--size", SIZE]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit("%s failed (exit %d): %s" % (" ".join(command), result.returncode, result.stderr.strip()))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("out", help="the folder to write into")
    args = parser.parse_args()
    quatview, out = args.quatview, args.out
    os.makedirs(out, exist_ok=True)
    failures = 0
    for model, animation in CASES:
        path = os.path.join(out, model)
        make_models.write(model, path)
        gltf = Gltf(path)
        index = [a.get("name") for a in gltf.doc["animations"]].index(animation)
        start, end = appendix_c.animation_range(gltf, index)
        stem = os.path.join(out, model.split(".")[0])
        render(quatview, path, "--animation", animation, "--frames", str(FRAMES), "-o", stem + ".frame_%02d.png")
        for k in range(FRAMES):
            t = start + (end - start) * (k / (FRAMES - 1))
            frame = "%s.frame_%02d.png" % (stem, k)
            single = "%s.time_%02d.png" % (stem, k)
            render(quatview, path, "--animation", animation, "--time", repr(t), "-o", single)
            same = filecmp.cmp(frame, single, shallow=False)
            failures += not same
            print("%s %s frame %d = --time %r: %s" % ("ok" if same else "FAILED", model, k, t,
                                                      "identical" if same else "the bytes differ"))
        # The check can fail: 0.05 s later is another picture.
        later = stem + ".later.png"
        render(quatview, path, "--animation", animation, "--time", repr(start + (end - start) / 3 + 0.05), "-o", later)
        differs = not filecmp.cmp(stem + ".frame_01.png", later, shallow=False)
        failures += not differs
        print("%s %s frame 1 != 0.05 s later: %s" % ("ok" if differs else "FAILED", model,
                                                    "differs" if differs else "IDENTICAL (the check cannot fail)"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
