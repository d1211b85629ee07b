"""What every proof shares: the command line, the renderer under test (quatview, or the Khronos Sample
Viewer through ../shared/refviewer/render.sh while developing a reference), and the verdict.

A proof is a function (context) -> list of Check; each Check says what was compared and whether it
held. The process exits 0 when the outcome is the expected one (--expect match: every check holds;
--expect differ: at least one check fails, the run with a deliberate error), 1 when it is not, and
2 when something could not be done at all (a render failed), which never counts as a difference."""
import argparse
import json
import os
import subprocess
import sys
from dataclasses import dataclass

import numpy as np

import brdf
import images


@dataclass
class Check:
    name: str
    holds: bool
    detail: str


class RenderError(Exception):
    pass


class Quatview:
    """`quatview render` with the flags of docs/CLI.md."""

    def __init__(self, binary):
        self.binary = binary

    def render(self, model, out, size, environment="none", tonemap="none", shading=None, orientation=None,
               background=(0, 0, 0), extra=()):
        args = [self.binary, "render", model, "-o", out, "--size", f"{size[0]}x{size[1]}", "--projection", "ortho",
                "--environment", environment, "--tonemap", tonemap, "--background", ",".join(map(str, background))]
        if shading:
            args += ["--shading", shading]
        if orientation is not None:
            args += ["--orientation", ",".join(f"{c:.9f}" for c in orientation)]
        args += list(extra)
        if os.environ.get("QUATVIEW_TEST_BACKEND"):  # docs/TESTING.md: the proofs on one backend
            args += ["--backend", os.environ["QUATVIEW_TEST_BACKEND"]]
        result = subprocess.run(args, capture_output=True, text=True)
        if result.returncode != 0:
            raise RenderError(f"{' '.join(args)}: exit {result.returncode}: {result.stderr.strip()}")
        return images.read_png(out)[0]


class RefViewer:
    """The Khronos Sample Viewer's engine (dev only, ~15 s a frame), framed as quatview frames: the
    sphere's centre and radius given, margin 1.05."""

    def __init__(self, script):
        self.script = script

    def render(self, model, out, size, environment="none", tonemap="none", shading=None, orientation=None,
               background=(0, 0, 0), extra=(), camera=None):
        if size[0] != size[1] or orientation is not None or shading or extra:
            raise RenderError("refviewer: square images at the rest orientation, lit only, no extra flags")
        args = [self.script, model, out, "--size", str(size[0]), "--projection", "ortho", "--tonemap", tonemap,
                "--margin", "1.05", "--quiet", "--background", ",".join(str(int(c * 255)) for c in background)]
        args += ["--no-ibl"] if environment == "none" else ["--hdr", environment]
        if camera is not None:
            args += ["--center", ",".join(map(str, camera.centre)), "--radius", str(camera.radius)]
        result = subprocess.run(args, capture_output=True, text=True)
        if result.returncode != 0:
            raise RenderError(f"{' '.join(args)}: exit {result.returncode}: {result.stderr.strip()[-2000:]}")
        # The Sample Viewer shades with v = normalize(eye - position) even in its orthographic mode.
        self.eye = np.array(json.loads(result.stdout.strip().splitlines()[-1])["camera"]["eye"], float)
        return images.read_png(out)[0]


@dataclass
class Context:
    renderer: object
    work: str
    inject: brdf.Inject
    inject_name: str

    def path(self, name):
        return os.path.join(self.work, name)

    def view_vectors(self, camera, surface):
        """The direction to the eye at each view-space surface point: +Z for quatview's orthographic
        camera; towards the eye for the Sample Viewer (so its pictures can check a reference)."""
        if isinstance(self.renderer, RefViewer):
            eye = camera.to_view(self.renderer.eye[None, :])[0]
            return brdf.normalize(eye - surface)
        return np.broadcast_to(np.array([0.0, 0.0, 1.0]), surface.shape)

    def levels(self, radiance):
        """The 8-bit levels the renderer should store for linear radiance under --tonemap none: the sRGB
        transfer function for quatview; the Sample Viewer encodes with a 1/2.2 power instead."""
        if isinstance(self.renderer, RefViewer):
            return np.floor(np.clip(radiance, 0, 1) ** (1 / 2.2) * 255 + 0.5)
        return images.to_levels(radiance)

    def render(self, model, name, size, camera=None, **options):
        """Renders `model` into WORK/name.png; returns (H, W, C) values in [0, 1]."""
        out = self.path(name + ".png")
        if isinstance(self.renderer, RefViewer):
            options["camera"] = camera
        return self.renderer.render(model, out, size, **options)


def save_difference(path, actual, expected, mask, tolerance):
    """A picture for a person: the render grey, pixels within tolerance dim, over it magenta."""
    grey = actual[..., :3].mean(axis=-1, keepdims=True) * 0.35
    picture = np.repeat(grey, 3, axis=-1)
    over = mask & (np.abs(actual[..., :3] - expected[..., :3]).max(axis=-1) > tolerance)
    picture[over] = (1.0, 0.0, 1.0)
    images.write_png(path, picture)


def main(proofs, injections, description):
    """proofs: name -> function(context); injections: deliberate-error name -> what it changes."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("proof", choices=sorted(proofs))
    parser.add_argument("--quatview", help="the quatview binary")
    parser.add_argument("--refviewer", help="render with ../shared/refviewer/render.sh instead (development)")
    parser.add_argument("--work", required=True, help="folder for the models and images")
    parser.add_argument("--inject", default="", choices=[""] + sorted(injections),
                        help="a deliberate error in the reference: " + "; ".join(f"{k}: {v}" for k, v in
                                                                              sorted(injections.items())))
    parser.add_argument("--expect", choices=("match", "differ"), default="match")
    args = parser.parse_args()
    if not args.quatview and not args.refviewer:
        parser.error("--quatview or --refviewer is required")
    os.makedirs(args.work, exist_ok=True)
    renderer = RefViewer(args.refviewer) if args.refviewer else Quatview(args.quatview)
    context = Context(renderer, args.work, brdf.Inject.parse(args.inject), args.inject)
    try:
        checks = proofs[args.proof](context)
    except RenderError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    for check in checks:
        print(f"{'holds' if check.holds else 'FAILS'}  {check.name}: {check.detail}")
    failed = [c for c in checks if not c.holds]
    if not checks:
        print("error: the proof made no check", file=sys.stderr)
        return 2
    outcome = "differ" if failed else "match"
    print(f"result: {outcome} ({len(checks) - len(failed)}/{len(checks)} checks hold; expected {args.expect}"
          f"{', reference with ' + args.inject if args.inject else ''})")
    return 0 if outcome == args.expect else 1
