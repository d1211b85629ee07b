"""Hostile keyframe files and recordings (src/core/keyframe_file.*, recording.*): FIFOs never block,
parsing is linear, budgets refuse what is too large before it is read, frame numbers are checked.
Cases that need a window (replays that run, write failures of --record and Ctrl+S, the HUD) are in
tests/window/window_test.py."""
import json
import os

from hostile import Case

KEY = '{"time": %d, "orientation": [1, 0, 0, 0]}'


def keyframes(n):
    return '{"interpolation": "squad", "keyframes": [' + ",".join(KEY % i for i in range(n)) + "]}"


def fifo(name):
    return lambda root: os.mkfifo(root / name)


def sparse_keyframes(root):
    """A 10^7-key file's size (about 420 MB) without writing 420 MB: its first keys, then a hole. The
    budget is checked from the size before a byte is read, so what the hole holds does not matter."""
    path = root / "keys.json"
    path.write_text('{"keyframes": [' + ",".join(KEY % i for i in range(1000)))
    os.truncate(path, 10_000_000 * 42)


def recording(events, frames=None, window=(64, 48)):
    doc = {"quatview_events": 1, "window": list(window), "events": events}
    if frames is not None:
        doc["frames"] = frames
    return json.dumps(doc)


def scroll(frame):
    return {"frame": frame, "type": "scroll", "x": 0, "y": 1}


FRAMES = ["frame_%d.png" % k for k in range(2)]

CASES = [
    # FIFOs given as keyframes, recording or replay: refused before they are opened (no blocking).
    Case("keyframes_fifo_view", ["view", "--keyframes", "keys.json"], exit=2,
         stderr=r"^quatview: error: keys\.json: cannot open: a FIFO\n$", setup=fifo("keys.json")),
    Case("keyframes_fifo_render", ["render", "--keyframes", "keys.json", "--frames", "2", "-o", "frame_%d.png"],
         exit=2, stderr=r"^quatview: error: keys\.json: cannot open: a FIFO\n$", setup=fifo("keys.json")),
    Case("replay_fifo", ["view", "--replay", "events.json"], exit=2,
         stderr=r"^quatview: error: events\.json: cannot open: a FIFO\n$", setup=fifo("events.json")),
    # 2x10^5 keys: 12 s with nlohmann's callback parser (quadratic); now about a second.
    Case("keyframes_200k", ["render", "--keyframes", "keys.json", "--frames", "2", "--size", "16x16",
                            "-o", "frame_%d.png"],
         exit=0, files={"keys.json": keyframes(200_000)}, may_change=FRAMES, one_line=False,
         stdout=r"frame_1\.png 1,0,0,0"),
    # 10^7 keys (420 MB): refused by the size budget, before anything is read or allocated.
    Case("keyframes_10m", ["render", "--keyframes", "keys.json", "--frames", "2", "-o", "frame_%d.png"], exit=2,
         stderr=r"^quatview: error: keys\.json: has 420000000 bytes, more than the limit of 134217728 "
                r"\(the most a keyframe file may have\)\n$",
         setup=sparse_keyframes),
    # Valid JSON of the wrong types.
    Case("keyframes_wrong_types", ["render", "--keyframes", "keys.json", "--frames", "2", "-o", "frame_%d.png"],
         exit=2, files={"keys.json": '{"keyframes": [{"time": "0", "orientation": [1, 0, 0, 0]}]}'},
         stderr=r"^quatview: error: keys\.json: keyframes\[0\]\.time: must be a number \(found string\)\n$"),
    Case("keyframes_wrong_top", ["render", "--keyframes", "keys.json", "--frames", "2", "-o", "frame_%d.png"],
         exit=2, files={"keys.json": '[{"time": 0, "orientation": [1, 0, 0, 0]}]'},
         stderr=r'^quatview: error: keys\.json: a keyframe file is a JSON object with a "keyframes" array\n$'),
    Case("keyframes_wrong_keys", ["render", "--keyframes", "keys.json", "--frames", "2", "-o", "frame_%d.png"],
         exit=2, files={"keys.json": '{"keyframes": {"0": {"time": 0, "orientation": [1, 0, 0, 0]}}}'},
         stderr=r"^quatview: error: keys\.json: keyframes: must be an array \(found object\)\n$"),
    Case("keyframes_deep", ["render", "--keyframes", "keys.json", "--frames", "2", "-o", "frame_%d.png"],
         exit=2, files={"keys.json": '{"keyframes": ' + "[" * 100000 + "]" * 100000 + "}"},
         stderr=r"^quatview: error: keys\.json: keyframes(\[0\]){63}: JSON nested more than 64 levels deep\n$"),
    # Replay frame numbers: huge, negative, decreasing, beyond the recording's length. Each blocked
    # forever before (the replay waited for a frame that never came); now exit 2 before a window opens.
    Case("replay_huge_frame", ["view", "--replay", "events.json"], exit=2,
         files={"events.json": recording([scroll(0), scroll(18446744073709551615)])},
         stderr=r"^quatview: error: events\.json: events\[1\]\.frame: is 18446744073709551615, more than a "
                r"recording may have \(9007199254740992 frames\)\n$"),
    Case("replay_negative_frame", ["view", "--replay", "events.json"], exit=2,
         files={"events.json": recording([scroll(0), scroll(-1)])},
         stderr=r"^quatview: error: events\.json: events\[1\]\.frame: is -1, negative\n$"),
    Case("replay_decreasing_frame", ["view", "--replay", "events.json"], exit=2,
         files={"events.json": recording([scroll(0), scroll(5), scroll(5), scroll(4)])},
         stderr=r"^quatview: error: events\.json: events\[3\]\.frame: is 4, before the previous event's frame 5 "
                r"\(frames must not decrease\)\n$"),
    Case("replay_beyond_length", ["view", "--replay", "events.json"], exit=2,
         files={"events.json": recording([scroll(0)] * 12 + [scroll(101)], frames=100)},
         stderr=r"^quatview: error: events\.json: events\[12\]\.frame: is 101, beyond the recording's length "
                r"\(100 frames\)\n$"),
    Case("replay_wrong_types", ["view", "--replay", "events.json"], exit=2,
         files={"events.json": recording([{"frame": 0, "type": "key", "key": 75.5, "action": 1, "mods": 0}])},
         stderr=r"^quatview: error: events\.json: events\[0\]\.key: must be an integer\n$"),
    # A valid recording gets as far as the window (here: no display), so its reading is not the problem.
    Case("replay_valid_needs_display", ["view", "--replay", "events.json"], exit=2,
         files={"events.json": recording([scroll(0), scroll(9007199254740992)], frames=9007199254740992)},
         stderr=r"^quatview: error: view: no display"),
]
