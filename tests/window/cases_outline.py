"""The scene outline in the window (issue 23, items 1 and 12): I opens the panel; real clicks (xdotool)
on a node's visibility toggle, "isolate" and "frame" give screenshots equal, byte for byte, to
`quatview render --hide`, `--isolate` and `--frame-node` of the same nodes (and not to the render
without them: the twin); the clicks are recorded as control events, and the recording replays to the
same screenshots."""
import json
import sys
from pathlib import Path

from window_test import *  # noqa: F401,F403 (Session, Viewer, Failure, log, helpers)

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "outline"))
from outline_model import model as outline_model  # noqa: E402

# The outline panel at --hud-scale 1 in a 1280x720 window (top right, in the strip beside the framed
# disc), on outline_model.py's tree with every node open: a row per node in depth-first order
# (0 body, 1 wheels, 3 wheel_l, 4 wheel_r, 2 rig, 5 lamp, 6 arm_root, 7 arm_joint, 8 arm, 9 crowd).
# Offsets from the panel's top-left corner (its place printed by --hud-layout).
OUTLINE_ROWS = [0, 1, 3, 4, 2, 5, 6, 7, 8, 9]
OUTLINE_FIRST_ROW_Y, OUTLINE_ROW_HEIGHT = 55, 23  # the first row's centre, and the rows' pitch
OUTLINE_SHOWN_X, OUTLINE_ISOLATE_X, OUTLINE_FRAME_X = 126, 173, 230  # the columns' widgets' centres
OUTLINE_LOOK = ["--axis-angle", "1,-1.2,0,40"]
OUTLINE_SIZE = (1280, 720)


def outline_panel(v):
    """The outline panel's (x, y, w, h) from the last hud-layout line."""
    panel = hud_layouts(v)[-1]["panels"].get("outline")
    if not panel or panel[4]:
        raise Failure(f"no open outline panel after I: {hud_layouts(v)[-1]['line']}")
    return panel[:4]


def click_outline(v, node, column):
    x0, y0, _, _ = outline_panel(v)
    row = OUTLINE_ROWS.index(node)
    x = x0 + {"shown": OUTLINE_SHOWN_X, "isolate": OUTLINE_ISOLATE_X, "frame": OUTLINE_FRAME_X}[column]
    v.move(x, y0 + OUTLINE_FIRST_ROW_Y + row * OUTLINE_ROW_HEIGHT)
    v.s.xdotool("click", "1")
    v.wait_idle()
    log(f"ok: clicked {column} of node {node}")


def case_outline_hide_isolate(s):
    """I, then a click on wheel_r's visibility toggle: the screenshot is `render --hide 4`; a click on
    isolate of body: `render --hide 4 --isolate 0`; frame on wheels: `render --hide 4 --isolate 0
    --frame-node 1`; each differs from the step before (the twins); the toggle clicked again shows
    wheel_r again. The recording replays to the same four screenshots."""
    model = s.workdir / "outline.gltf"
    model.write_text(outline_model())
    rec = s.workdir / "outline.json"
    size = OUTLINE_SIZE
    flags = ["--size", f"{size[0]}x{size[1]}", "--hud-scale", "1", *OUTLINE_LOOK]
    v = Viewer(s, model, *flags, "--hud-layout", "--record", rec, wait=False)
    v.find_window()
    wait_drawn_busy(v)  # the file's animation plays on open: N goes on to none, the rest pose render draws
    v.s.xdotool("key", "--window", v.wid, "n")
    v.wait_idle()
    v.s.xdotool("key", "--window", v.wid, "i")
    v.wait_idle()
    v.save_capture("outline_panel")
    steps = []
    click_outline(v, 4, "shown")
    v.move(640, 700)  # off the panel
    steps.append((v.screenshot("hidden_4"), ["--hide", "4"]))
    click_outline(v, 0, "isolate")
    v.move(640, 700)
    steps.append((v.screenshot("isolated_0"), ["--hide", "4", "--isolate", "0"]))
    click_outline(v, 1, "frame")
    v.move(640, 700)
    steps.append((v.screenshot("framed_1"), ["--hide", "4", "--isolate", "0", "--frame-node", "1"]))
    click_outline(v, 4, "shown")
    v.move(640, 700)
    steps.append((v.screenshot("shown_4_again"), ["--isolate", "0", "--frame-node", "1"]))
    v.quit()
    previous = s.run([s.quatview, "render", model, "--size", f"{size[0]}x{size[1]}", *OUTLINE_LOOK,
                      "-o", s.workdir / "whole.png"]) and s.workdir / "whole.png"
    for shot, extra in steps:
        out = s.name("render_" + "_".join(extra).replace("-", "") + ".png")
        s.run([s.quatview, "render", model, "--size", f"{size[0]}x{size[1]}", *OUTLINE_LOOK, *extra, "-o", out])
        s.images.append(out)
        require_same(shot, out, f"the outline's clicks vs render {' '.join(extra)}")
        require_different(s, shot, previous, f"render {' '.join(extra)} vs the step before (the twin)")
        previous = shot
    controls = [(e["control"], e["values"]) for e in json.loads(rec.read_text())["events"] if e["type"] == "control"]
    expected = [("node-hidden", [4, 1]), ("isolated-node", [0]), ("framed-node", [1]), ("node-hidden", [4, 0])]
    if controls != expected:
        raise Failure(f"the recording's control events are {controls}, expected {expected}")
    log(f"ok: the clicks were recorded as {controls}")
    shots, _ = replay_screenshots(s, model, rec, flags, len(steps), "replay")
    for (shot, extra), again in zip(steps, shots):
        require_same(shot, again, f"replay of render {' '.join(extra)}")
