"""Picking and measuring in the window (issue 23, items 2, 3 and 12): real clicks (xdotool) on the
generated boxes of tests/picking/picking_model.py, checked against numpy's ray casts from the viewer's
own camera (tests/picking/picking_test.py: the framing camera written from its definition)."""
import json
import sys
from pathlib import Path

from window_test import *  # noqa: F401,F403 (Failure, Viewer, log)
from window_test import Failure, Viewer, log, read_png_rgb

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "picking"))
import picking_model  # noqa: E402
import picking_test  # noqa: E402

WINDOW = (200, 150)  # small, so that a pixel is more than the 0.5% tolerance across the model (the twin)
ORIENTATION = "0,1,0,160"  # shows every node, the three instances too


def window_pixels(tris, camera):
    """A pixel inside each part, away from the bottom-left corner (the selection panel opens there)."""
    chosen = picking_test.inner_pixels(tris, camera)
    return {part: p for part, p in chosen.items() if not (p[0] < 0.7 * camera.width and p[1] > 0.7 * camera.height)}


def click(v, x, y):
    v.s.xdotool("mousemove", "--window", v.wid, int(x), int(y))
    v.wait_idle()
    v.s.xdotool("click", "1")
    v.wait_idle()


def key(v, name):
    v.s.xdotool("key", "--window", v.wid, name)
    v.wait_idle()


def json_line(v, kind):
    return json.loads("{\"" + kind + "\":" + v.next_line("{\"" + kind + "\":"))


def orange_pixels(path):
    """How many pixels of a screenshot are the selection outline's orange (render/selection_outline.h)."""
    width, height, rgba = read_png_rgb(path)
    return sum(1 for i in range(0, len(rgba), 4) if rgba[i] == 255 and rgba[i + 2] == 0 and 130 <= rgba[i + 1] <= 150)


def case_picking(s):
    """Real clicks on each part of the boxes print the node, primitive, material, instance and triangle
    that part is and the surface point within 0.5% of the model's size of numpy's ray cast through the
    same pixel (twins: the ray a pixel off, the next triangle, must fail); the selection is outlined
    (orange pixels in S's screenshot, none after Esc); Shift+M and two clicks print numpy's distance;
    Esc clears, a second Esc quits; --record, then two --replay runs print the same lines."""
    model = s.workdir / "boxes.gltf"
    model.write_text(picking_model.scene())
    tris = picking_model.triangles()
    camera = picking_test.Camera(tris, picking_test.axis_angle(ORIENTATION), *WINDOW)
    pixels = window_pixels(tris, camera)
    if len(pixels) < 5:
        raise Failure(f"only {len(pixels)} parts to click: {pixels}")
    rec = s.workdir / "picks.json"
    v = Viewer(s, model, "--size", f"{WINDOW[0]}x{WINDOW[1]}", "--no-hud", "--hud-scale", "0.5", "--axis-angle", ORIENTATION,
               "--record", rec)
    lines = []
    for part, (x, y) in sorted(pixels.items(), key=str):
        click(v, x, y)
        got = json_line(v, "pick")
        lines.append(got)
        pick = got["pick"]
        want = picking_test.expected(tris, camera, x, y)
        if pick is None or (pick["x"], pick["y"]) != (x, y):
            raise Failure(f"a click at {x},{y} printed {got}")
        problems = picking_test.mismatch(pick, want, camera)
        if problems:
            raise Failure(f"click at {x},{y} on {part}: " + "; ".join(problems))
        off = picking_test.expected(tris, camera, x + 1, y)
        if off and not picking_test.mismatch(pick, off, camera):
            raise Failure(f"numpy's ray a pixel off from {x},{y} was not told apart")
        if not picking_test.mismatch(pick, dict(want, triangle=want["triangle"] ^ 1), camera):
            raise Failure("a wrong triangle was not told apart")
        log(f"ok: click at {x},{y}: node {pick['node']} primitive {pick['primitive']} material {pick['material']} "
            f"instance {pick['instance']} triangle {pick['triangle']}, as numpy casts it")
    outlined = orange_pixels(v.screenshot("selected"))
    if outlined < 10:
        raise Failure(f"the selection's outline has {outlined} orange pixels")
    log(f"ok: the selection is outlined ({outlined} orange pixels)")
    # Measure mode: two clicks, numpy's distance between numpy's points.
    (a, pa), (b, pb) = list(pixels.items())[:2]
    key(v, "shift+m")
    click(v, *pa)
    lines.append(json_line(v, "pick"))
    click(v, *pb)
    lines.append(json_line(v, "pick"))
    measured = json_line(v, "measure")
    lines.append(measured)
    wa, wb = (picking_test.expected(tris, camera, *p)["world"] for p in (pa, pb))
    distance = float(((wb - wa) ** 2).sum() ** 0.5)
    if abs(measured["measure"]["distance"] - distance) > 0.005 * camera.size:
        raise Failure(f"measured {measured}, numpy {distance}")
    log(f"ok: Shift+M and two clicks measure {measured['measure']['distance']:.5g}, numpy {distance:.5g}")
    key(v, "Escape")
    v.require_alive("after Esc with a selection (it clears it)")
    if orange_pixels(v.screenshot("cleared")) != 0:
        raise Failure("the outline stays after Esc")
    # The window is gone before a release could reach it: release Esc afterwards, in the X server.
    v.s.xdotool("keydown", "--window", v.wid, "Escape")
    try:
        v.wait_exit()
    finally:
        v.s.xdotool("keyup", "Escape", check=False)
    log("ok: Esc cleared the selection, then Esc quit")
    live = [json.loads(l) for l in v.stdout if l.startswith("{")]
    if live != lines:
        raise Failure(f"stdout's JSON lines {live} are not the ones read {lines}")
    for run in (1, 2):
        out = s.workdir / f"replay{run}"
        r = Viewer(s, model, "--size", f"{WINDOW[0]}x{WINDOW[1]}", "--no-hud", "--hud-scale", "0.5", "--axis-angle", ORIENTATION,
                   "--replay", rec, "--screenshot", out / "last.png", cwd=out, wait=False)
        r.wait_exit(60)
        replayed = [json.loads(l) for l in r.stdout if l.startswith("{")]
        if replayed != lines:
            raise Failure(f"replay {run} printed {replayed}, the live session {lines}")
        log(f"ok: replay {run} printed the live session's {len(lines)} JSON lines")
