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


def case_idle_trim(s):
    """The idle window gives its free heap pages back (window/heap_policy.h): malloc_trim once the first
    frame is up, again when the window goes idle after a burst of keys, never twice within 0.5 s (30 keys
    in about a second trim at most three times), and a trim skipped comes at the next idle once its time
    has come. malloc_trim is preloaded with one that logs each call (tests/window/trim_counter.cpp)."""
    if not s.trim_counter:
        raise Failure("this case needs --trim-counter LIB (the target quatview_test_trim_counter)")
    calls = s.workdir / "trims.txt"

    def trims():
        return [float(t) for t in calls.read_text().split()] if calls.exists() else []
    v = Viewer(s, s.model("letter_f.glb"), "--size", "640x480",
               env={"LD_PRELOAD": s.trim_counter, "QUATVIEW_TRIM_LOG": str(calls)})
    v.wait_idle()
    if not trims():
        raise Failure("no malloc_trim once the first frame was up and the window waited for input")
    log(f"ok: trimmed once the window was up ({len(trims())} call)")
    time.sleep(0.6)
    before = len(trims())
    burst = time.monotonic()
    s.xdotool("key", "--window", v.wid, "--delay", "30", *["g"] * 30)
    v.wait_idle()
    burst = time.monotonic() - burst
    during = len(trims()) - before
    if during < 1:
        raise Failure("no malloc_trim during or after 30 keys (the window went idle between them)")
    if during > burst / 0.5 + 1:
        raise Failure(f"{during} trims in {burst:.2f} s of keys: more than one per 0.5 s")
    log(f"ok: {during} trims over 30 keys in {burst:.2f} s")
    time.sleep(0.6)  # the interval over: the next idle trims again
    count = len(trims())
    press_key(v, "g")
    if len(trims()) <= count:
        raise Failure("a key 0.6 s after the last trim drew a frame, and the idle window did not trim")
    times = trims()
    gaps = [b - a for a, b in zip(times, times[1:])]
    if min(gaps) < 0.49:
        raise Failure(f"two trims {min(gaps):.3f} s apart (the interval is 0.5 s): {times}")
    log(f"ok: {len(times)} trims, the closest {min(gaps):.2f} s apart")
    v.quit()
