"""A whole inspection session in the window (issue 23, item 12): pick, measure, hide a part in the
outline, turn to a view preset. Recorded, it replays to the same JSON lines and the same screenshots
every time."""
import json

from window_test import *  # noqa: F401,F403 (Failure, Viewer, log, helpers)
from cases_outline import OUTLINE_LOOK, OUTLINE_SIZE, click_outline, outline_model


def json_lines(viewer):
    return [json.loads(line) for line in viewer.stdout if line.startswith("{")]


def case_session_replay(s):
    """On the outline's model: a click picks a part, Shift+M and two clicks measure, I and a click hide
    wheel_r, 7 turns to the top view, S after each step; --record, then two --replay runs print the
    live session's JSON lines (3 picks, 1 measurement) and save its four screenshots byte for byte (the
    twin: the hidden part's and the top view's screenshots each differ from the one before)."""
    model = s.workdir / "outline.gltf"
    model.write_text(outline_model())
    rec = s.workdir / "session.json"
    flags = ["--size", f"{OUTLINE_SIZE[0]}x{OUTLINE_SIZE[1]}", "--hud-scale", "1", *OUTLINE_LOOK]
    v = Viewer(s, model, *flags, "--hud-layout", "--record", rec, wait=False)
    v.find_window()
    wait_drawn_busy(v)  # the file's animation plays on open: N goes on to none, the rest pose
    v.s.xdotool("key", "--window", v.wid, "n")
    v.wait_idle()
    centre = (OUTLINE_SIZE[0] // 2, OUTLINE_SIZE[1] // 2)
    shots = []

    def click(x, y):
        v.move(x, y)
        v.s.xdotool("click", "1")
        v.wait_idle()

    click(*centre)
    shots.append(v.screenshot("picked"))
    v.s.xdotool("key", "--window", v.wid, "shift+m")
    v.wait_idle()
    click(480, 440)  # the body's front, left and right
    click(700, 480)
    shots.append(v.screenshot("measured"))
    v.s.xdotool("key", "--window", v.wid, "i")
    v.wait_idle()
    click_outline(v, 4, "shown")
    v.move(640, 700)  # off the panel
    v.wait_idle()
    shots.append(v.screenshot("hidden"))
    v.s.xdotool("key", "--window", v.wid, "7")
    v.wait_idle()
    shots.append(v.screenshot("top"))
    v.quit()
    lines = json_lines(v)
    picks = [line for line in lines if "pick" in line]
    measures = [line for line in lines if "measure" in line]
    if len(picks) != 3 or len(measures) != 1 or picks[0]["pick"] is None:
        raise Failure(f"the session printed {lines}: expected 3 picks (the first on the model) and 1 measurement")
    log(f"ok: the live session printed {len(lines)} JSON lines")
    for before, after in zip(shots[1:], shots[2:]):  # the hidden part, the top view (a measurement is the HUD's)
        require_different(s, after, before, f"{after.name} against the step before (the twin)")
    for run in (1, 2):
        again, _ = replay_screenshots(s, model, rec, flags, len(shots), f"replay{run}")
        for shot, replayed in zip(shots, again):
            require_same(shot, replayed, f"replay {run}'s {replayed.name} against the live {shot.name}")
        r_lines = json_lines(s.viewers[-1])
        if r_lines != lines:
            raise Failure(f"replay {run} printed {r_lines}, the live session {lines}")
        log(f"ok: replay {run} printed the same {len(lines)} lines and saved the same {len(shots)} screenshots")
