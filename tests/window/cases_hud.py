"""The HUD that tells the truth and stays out of the way, and the open and recent files (issue 23,
items 6 and 7): window cases, found by window_test.py. Each check runs once more on a deliberate error
(its twin), which it must report."""
from window_test import *

HUD_TEXT = "hud-text: "


def hud_texts(v):
    return [l[len(HUD_TEXT):] for l in v.stdout if l.startswith(HUD_TEXT)]


def wait_for(what, condition, timeout=10):
    deadline = time.monotonic() + timeout
    while True:
        found = condition()
        if found:
            return found
        if time.monotonic() > deadline:
            raise Failure(f"timed out waiting for {what}")
        time.sleep(0.05)


def wait_layout(v, size):
    """The last hud-layout line printed for a display of `size`."""
    def last():
        layouts = [l for l in hud_layouts(v) if l["display"] == tuple(size)]
        return layouts[-1] if layouts else None
    return wait_for(f"a hud-layout line at {size[0]}x{size[1]}", last)


def must_fail(what, check):
    """The twin: `check` must raise Failure."""
    try:
        check()
    except Failure as e:
        log(f"ok: twin: {what} is reported ({e})")
        return
    raise Failure(f"twin: {what} was not reported (the check cannot fail)")


def far(a, b, levels):
    return max(abs(p - q) for p, q in zip(a, b)) > levels


def model_pixels(rgba, w, h, step):
    """The pixels of a render that are not its background (the corner's colour), every `step`th."""
    bg = pixel(rgba, w, 0, 0)
    return [(x, y) for y in range(0, h, step) for x in range(0, w, step) if far(pixel(rgba, w, x, y), bg, 12)]


def check_model_uncovered(shown, expected, w, pixels, what, share=0.002):
    """The window's pixels where the model is equal the render's (nothing of the HUD over them)."""
    bad = sum(1 for x, y in pixels if far(pixel(shown, w, x, y), pixel(expected, w, x, y), 24))
    if not pixels:
        raise Failure(f"{what}: the render has no model pixels (a black or empty picture)")
    if bad > share * len(pixels):
        raise Failure(f"{what}: {bad} of {len(pixels)} model pixels are covered")
    log(f"ok: {what}: {bad} of {len(pixels)} model pixels differ from render")


def resize(v, size):
    v.s.xdotool("windowsize", "--sync", v.wid, *size)
    v.wait_idle()
    if v.geometry() != tuple(size):
        raise Failure(f"the window is {v.geometry()} after windowsize {size}")


def case_hud_resize(s):
    """From 1600x1000 down to 400x300 in five resizes, the HUD on: after each the model's pixels (those
    of `quatview render` at that size) are not covered by the HUD on the screen, every panel without room
    beside the model is collapsed (the main panel, open at 1600x1000, does not stay open over it) and
    the text is as tall at 800x600 as at 1600x1000. Twin: at 400x300 the main panel opened by a click
    covers the model, and the same check reports it."""
    model = s.model("letter_f.glb")
    sizes = [(1600, 1000), (1280, 720), (1000, 700), (800, 600), (640, 480), (400, 300)]
    v = Viewer(s, model, "--size", "1600x1000", "--hud-layout")
    title_rows = {}
    for size in sizes:
        if size != sizes[0]:
            resize(v, size)
        layout = wait_layout(v, size)
        w, h, shown = v.capture()  # (no PNG round trip: Python decodes a 1600x1000 PNG in seconds)
        _, _, expected = read_png_rgb(s.render(model, IDENTITY, size, f"render_{size[0]}x{size[1]}"))
        check_model_uncovered(shown, expected, w, model_pixels(expected, w, h, 3), f"{w}x{h}")
        main = layout["panels"]["quatview"]
        strip = (w - min(w, h)) / 2 - 20
        if strip < 260 and not main[4]:
            raise Failure(f"{w}x{h}: no room beside the model, yet the main panel is open: {layout['line']}")
        check_layouts([layout], lambda display: False)
        title_rows[size] = text_rows(shown, w, (main[0], main[1], main[2], 19))[:1]
    if title_rows[(800, 600)] > title_rows[(1600, 1000)]:
        raise Failure(f"the title's text is taller at 800x600 {title_rows[(800, 600)]} than at 1600x1000 "
                      f"{title_rows[(1600, 1000)]}")
    log(f"ok: the title's text rows: {title_rows[(1600, 1000)]} px at 1600x1000, {title_rows[(800, 600)]} at 800x600")
    # Twin: a click on the collapsed main panel's title opens it over the model.
    main = wait_layout(v, (400, 300))["panels"]["quatview"]
    v.s.xdotool("mousemove", "--window", v.wid, int(main[0] + 8), int(main[1] + 9), "click", "1")
    v.wait_idle()
    v.s.xdotool("mousemove", "--window", v.wid, 399, 299)  # off the panel, so hover changes nothing
    v.wait_idle()
    wait_for("the main panel opened", lambda: not wait_layout(v, (400, 300))["panels"]["quatview"][4])
    w, h, shown = read_png_rgb(v.save_capture("window_400x300_opened"))
    _, _, expected = read_png_rgb(s.render(model, IDENTITY, (400, 300), "render_400x300_twin"))
    must_fail("the main panel opened over the model at 400x300",
              lambda: check_model_uncovered(shown, expected, w, model_pixels(expected, w, h, 2), "opened"))
    v.quit()


FIGURE = re.compile(r"^frame ([0-9.]+) ms \(([0-9]+) fps\)(?:   draft ([0-9.]+) ms \(([0-9]+) fps\))?")


def figures(text):
    m = FIGURE.match(text)
    if not m:
        raise Failure(f"no frame time in the HUD's text: {text!r}")
    full = (float(m.group(1)), int(m.group(2)))
    draft = (float(m.group(3)), int(m.group(4))) if m.group(3) else None
    return full, draft


def check_figure(what, figure, reference):
    """A frame time the HUD shows: not 0, its rate 1000 / time, within a factor 4 of `reference` (the
    benchmark's own mean for the same frames)."""
    ms, fps = figure
    if not ms > 0:
        raise Failure(f"{what}: the HUD shows {ms} ms")
    if abs(fps - 1000 / ms) > max(1.0, 0.05 * fps):
        raise Failure(f"{what}: {ms} ms shown with {fps} fps")
    if not reference / 4 <= ms <= reference * 4:
        raise Failure(f"{what}: the HUD shows {ms} ms, the benchmark measured {reference:.2f} ms")


def benchmark_means(out):
    """The benchmark's full frames' and drafts' mean times, from its two summary lines."""
    total = re.search(r"frames: (\d+), mean frame time: ([0-9.]+) ms, .*max: ([0-9.]+) ms", out)
    drafts = re.search(r"draft frames: (\d+) .*mean ([0-9.]+) ms", out)
    n, mean, d, dmean = int(total.group(1)), float(total.group(2)), int(drafts.group(1)), float(drafts.group(2))
    return (mean * n - dmean * d) / (n - d), dmean, float(total.group(3))


def case_hud_frame_times(s):
    """The HUD's frame time: on the first frame not 0 but the first frame's own time
    (within a factor 4 of the benchmark's slowest frame, its first, which compiles the shaders), then the last full
    frame's and the last draft's apart, each with its rate, within a factor 4 of what `view --benchmark`
    measures for the same frames (20 K presses, a drag); over 20 presses it does not climb (it used to,
    from 36 to 120 ms, as the HUD's self-check and drafts were averaged in). Twins: a 0 figure, and one
    10 times the benchmark's, are reported."""
    model = s.model("letter_f.glb")
    moves = line((320, 170), (200, 360), 12)
    drag = [{"frame": 0, "type": "cursor", "x": 320, "y": 170},
            {"frame": 0, "type": "button", "x": 320, "y": 170, "button": 0, "action": 1, "mods": 0}]
    drag += [{"frame": i, "type": "cursor", "x": x, "y": y} for i, (x, y) in enumerate(moves[1:], start=1)]
    drag += [{"frame": len(moves), "type": "button", "x": moves[-1][0], "y": moves[-1][1], "button": 0,
              "action": 0, "mods": 0}]
    rec = s.workdir / "bench.json"
    keys_recording(rec, SIZE, 20, drag)
    out = s.run([s.quatview, "view", model, "--replay", rec, "--benchmark"], timeout=60).stdout
    full_ref, draft_ref, slowest = benchmark_means(out)
    log(f"ok: the benchmark: full frames {full_ref:.2f} ms, drafts {draft_ref:.2f} ms, the slowest {slowest:.2f} ms")
    v = Viewer(s, model, "--size", "512x512", "--hud-layout")
    first = hud_texts(v)[0]
    first_full, _ = figures(first)
    # The first frame makes the shaders: the benchmark's slowest frame is its first.
    check_figure("the first frame", first_full, slowest)
    log(f"ok: the first frame shows {first}")
    shown = []
    for _ in range(20):
        v.s.xdotool("key", "--window", v.wid, "k")
        v.wait_idle()
        shown.append(figures(hud_texts(v)[-1])[0])
    for i, f in enumerate(shown):
        check_figure(f"after press {i + 1}", f, full_ref)
    early, late = sorted(f[0] for f in shown[:5])[2], sorted(f[0] for f in shown[-5:])[2]
    if late > 2 * early + 2:
        raise Failure(f"the frame time climbed over 20 presses: median {early} ms, then {late} ms")
    log(f"ok: 20 presses: median {early} ms at first, {late} ms at the end (benchmark {full_ref:.2f})")
    v.drag(moves)
    full, draft = figures(hud_texts(v)[-1])
    if draft is None:
        raise Failure(f"no draft time after a drag: {hud_texts(v)[-1]}")
    check_figure("the last full frame after the drag", full, full_ref)
    check_figure("the last draft", draft, draft_ref)
    log(f"ok: after the drag: {hud_texts(v)[-1]}")
    must_fail("a 0 ms first frame", lambda: check_figure("twin", (0.0, 0), full_ref))
    must_fail("a figure 10 times the benchmark's", lambda: check_figure("twin", (full[0] * 10, round(100 / full[0])), full_ref))
    v.quit()


def differing(a, b, w, rect, levels=10):
    return differing_fraction(a, b, w, rect, levels)


def case_hud_modes(s):
    """M twice (lit -> base-color -> metallic, which turns the letter black) and T: while not the default
    each is named on screen (the HUD's text and its 'modes' panel, whose pixels differ from S's there),
    a change shows a notice that goes by itself after 2 s, and M back to lit says 'lit (default)' and
    names no mode. Twin: before any switch the same rectangle is the scene's."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "1280x720", "--hud-layout")
    if "modes:" in hud_texts(v)[-1]:
        raise Failure(f"a mode is named at the start: {hud_texts(v)[-1]}")
    _, _, before = read_png_rgb(v.save_capture("before_modes"))
    for _ in range(2):
        press_key(v, "m")
    text = hud_texts(v)[-1]
    if "modes: shading: metallic (M)" not in text or "notice: shading: metallic" not in text:
        raise Failure(f"metallic shading is not named, or no notice: {text}")
    log(f"ok: named: {text}")
    layout = wait_layout(v, (1280, 720))
    panel = layout["panels"].get("modes")
    if not panel:
        raise Failure(f"no modes panel in the layout: {layout['line']}")
    w, _, on_screen = read_png_rgb(v.save_capture("metallic_on_screen"))
    _, _, scene = read_png_rgb(v.screenshot("metallic_scene"))

    def check_on_screen(shown, what):
        share = differing(shown, scene, w, panel)
        if share < 0.2:
            raise Failure(f"{what}: the modes panel is not on the screen ({share:.1%} of it differs from S)")
        log(f"ok: {what}: the modes panel is on the screen ({share:.0%} of its rectangle differs from S)")
    check_on_screen(on_screen, "metallic")
    must_fail("a modes panel before any switch", lambda: check_on_screen(before, "before"))
    wait_for("the notice to go", lambda: "notice:" not in hud_texts(v)[-1], timeout=6)
    text = hud_texts(v)[-1]
    if "modes: shading: metallic (M)" not in text:
        raise Failure(f"the mode is no longer named once the notice went: {text}")
    log(f"ok: the notice went by itself; still named: {text}")
    press_key(v, "t")
    text = hud_texts(v)[-1]
    if "tone map: aces (T)" not in text or "notice: tone map: aces" not in text:
        raise Failure(f"the tone mapper is not named: {text}")
    for _ in range(8):  # metallic -> ... -> alpha -> lit
        press_key(v, "m")
    press_key(v, "t")
    press_key(v, "t")  # aces -> none -> pbr-neutral
    text = hud_texts(v)[-1]
    if "modes:" in text or "tone map: pbr-neutral (default)" not in text:
        raise Failure(f"back at the defaults, yet: {text}")
    log(f"ok: back at the defaults: {text}")
    v.quit()


def case_hud_help(s):
    """H: the help takes the window's right and the scene is shown whole, scaled, beside it: every model
    pixel of `quatview render` lands, scaled, on a model-coloured pixel of the window outside every HUD
    panel. Twin: at the old place (unscaled, under the help) the same check fails."""
    model = s.model("letter_f.glb")
    size = (1280, 720)
    v = Viewer(s, model, "--size", f"{size[0]}x{size[1]}", "--hud-layout")
    press_key(v, "h")
    layout = wait_for("the help's layout", lambda: next((l for l in reversed(hud_layouts(v)) if "controls" in l["panels"]), None))
    w, h, shown = read_png_rgb(v.save_capture("help_on_screen"))
    _, _, expected = read_png_rgb(s.render(model, IDENTITY, size, "render"))
    pixels = model_pixels(expected, w, h, 3)
    bg = pixel(expected, w, 0, 0)
    help_width = math.floor(max(1, min(46 * 13, w / 2 - 10)))
    scale = (w - help_width - 20) / w
    top = math.floor((h - math.floor(h * scale)) / 2)

    def check(scale, top, what):
        bad = 0
        for x, y in pixels:
            sx, sy = int(x * scale), int(top + y * scale)
            inside = any(r[0] <= sx < r[0] + r[2] and r[1] <= sy < r[1] + r[3] for r in layout["panels"].values())
            if inside or not far(pixel(shown, w, sx, sy), bg, 12):
                bad += 1
        if bad > 0.05 * len(pixels):
            raise Failure(f"{what}: {bad} of {len(pixels)} model pixels are hidden or missing")
        log(f"ok: {what}: {len(pixels) - bad} of {len(pixels)} model pixels shown beside the help")
    check(scale, top, f"help at {w - help_width - 10}..{w - 10}, the scene scaled by {scale:.3f}")
    must_fail("the model under the help (unscaled)", lambda: check(1.0, 0, "unscaled"))
    v.quit()


def case_hud_warnings(s):
    """A file that uses an extension quatview does not draw: its warning is on standard error and in the
    HUD (its text counts it, and the main panel lists it). Twin: the same file without the extension has
    no warning in either."""
    doc = json.loads(gltf_square((0.8, 0.3, 0.2)))
    plain = s.workdir / "plain.gltf"
    plain.write_text(json.dumps(doc))
    doc["extensionsUsed"] = ["EXT_quatview_not_drawn"]
    odd = s.workdir / "odd.gltf"
    odd.write_text(json.dumps(doc))

    def warnings_of(model):
        v = Viewer(s, model, "--size", "1280x720", "--hud-layout")
        text = hud_texts(v)[-1]
        v.quit()
        printed = [l for l in v.stderr if "warning" in l]
        shown = int(re.search(r"warnings: (\d+)", text).group(1)) if "warnings:" in text else 0
        if shown != len(printed):
            raise Failure(f"{model.name}: {len(printed)} warnings on stderr, the HUD counts {shown}: {text}")
        return printed
    printed = warnings_of(odd)
    if len(printed) != 1 or "EXT_quatview_not_drawn" not in printed[0]:
        raise Failure(f"expected one warning naming EXT_quatview_not_drawn, got {printed}")
    log(f"ok: the HUD lists the warning stderr has: {printed[0]}")
    if warnings_of(plain):
        raise Failure("the file without the extension has a warning")
    log("ok: twin: without the extension, no warning anywhere")


def hud_rects(layout):
    rects = [tuple(r[:4]) for r in layout["panels"].values()]
    if layout["gizmo"]:
        cx, cy, _, extent = layout["gizmo"]
        rects.append((cx - extent - 1, cy - extent - 1, 2 * extent + 2, 2 * extent + 2))
    return rects


def check_differs_where_hud(a, b, w, h, rects, what):
    """Images a and b differ only inside `rects`, and in most of the main panel's."""
    outside = 0
    for y in range(0, h, 2):
        for x in range(0, w, 2):
            if far(pixel(a, w, x, y), pixel(b, w, x, y), 2) and not any(
                    r[0] - 1 <= x < r[0] + r[2] + 1 and r[1] - 1 <= y < r[1] + r[3] + 1 for r in rects):
                outside += 1
    if outside:
        raise Failure(f"{what}: {outside} sampled pixels differ outside the HUD")
    share = differing_fraction(a, b, w, rects[0], 10)
    if share < 0.3:
        raise Failure(f"{what}: only {share:.1%} of the main panel differs")
    log(f"ok: {what}: the images differ inside the HUD only ({share:.0%} of the main panel)")


def case_hud_screenshot_with_hud(s):
    """S saves the scene alone (render's picture); Shift+S the window as shown, the HUD over it: the two
    differ exactly where the HUD's panels and gizmo are, and Shift+S's image is the window's pixels.
    Twin: with the HUD's rectangles moved away the difference is reported."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "1280x720", "--hud-layout")
    layout = wait_layout(v, (1280, 720))
    scene = v.screenshot("s")
    s.compare(scene, s.render(model, IDENTITY, (1280, 720), "render"), True, "S vs render")
    v.s.xdotool("key", "--window", v.wid, "shift+s")
    with_hud = v.cwd / v.next_line("screenshot:")
    v.wait_idle()
    s.images.append(with_hud)
    w, h, a = read_png_rgb(scene)
    _, _, b = read_png_rgb(with_hud)
    main = tuple(layout["panels"]["quatview"][:4])
    rects = [main] + [r for r in hud_rects(layout) if r != main]
    check_differs_where_hud(a, b, w, h, rects, "S vs Shift+S")
    _, _, window = read_png_rgb(v.save_capture("window"))
    share = differing_fraction(b, window, w, (0, 0, w, h), 24)
    if share > 0.001:
        raise Failure(f"Shift+S's image is not the window's: {share:.2%} differs")
    log(f"ok: Shift+S's image is the window's ({share:.3%} differs)")
    moved = [(x + 300, y + 200, rw, rh) for x, y, rw, rh in rects]
    must_fail("differences outside the HUD", lambda: check_differs_where_hud(a, b, w, h, moved, "moved"))
    v.quit()


def case_hud_open_file(s):
    """Ctrl+O opens the file browser on the model's folder; typing a filter and Enter opens the file it
    selects (the title names it, S equals render of it); a broken file chosen so keeps the model and
    shows why (stderr's error, the HUD's error, S unchanged). The recent file ($XDG_STATE_HOME/quatview/
    recent) then lists the opened files newest first, at most ten, the broken one not, no temporary
    beside it; a recent file full of garbage is harmless. Twins: the screenshot against the other model's
    render differs; the recent list without the opened file is reported."""
    folder = s.workdir / "models"
    folder.mkdir()
    start, letter = folder / "axes.gltf", folder / "letter_f.glb"
    shutil.copyfile(AXES, start)
    shutil.copyfile(s.model("letter_f.glb"), letter)
    (folder / "broken.gltf").write_text("{ not json")
    (folder / "notes.txt").write_text("not a model")
    state = s.workdir / "state" / "quatview"
    state.mkdir(parents=True)
    recent = state / "recent"
    recent.write_bytes(b"relative.glb\n\x00\xff garbage\n" + b"".join(b"/nowhere/m%d.glb\n" % i for i in range(12)))
    rec = s.workdir / "open.json"
    v = Viewer(s, start, "--size", "800x600", "--hud-layout", "--record", rec)
    press_key(v, "ctrl+o")
    text = wait_for("the browser", lambda: next((t for t in reversed(hud_texts(v)) if "| files " in t), None))
    if str(folder) not in text:
        raise Failure(f"the browser is not on the model's folder: {text}")
    for c in "lett":
        v.s.xdotool("key", "--window", v.wid, c)
        v.wait_idle()
    text = hud_texts(v)[-1]
    if "filter 'lett' 1 of" not in text or "selected letter_f.glb" not in text:
        raise Failure(f"typing 'lett' does not select letter_f.glb: {text}")
    log(f"ok: filtered: {text}")
    v.s.xdotool("key", "--window", v.wid, "Return")
    wait_title(v, "quatview - letter_f.glb")
    v.wait_idle()
    shot = v.screenshot("opened")
    s.compare(shot, s.render(letter, IDENTITY, (800, 600), "render_letter"), True, "S after opening letter_f.glb vs its render")
    s.compare(shot, s.render(start, IDENTITY, (800, 600), "render_axes"), False, "twin: S vs the axes' render")
    errors_before = len(v.stderr)
    press_key(v, "ctrl+o")
    for c in "brok":
        v.s.xdotool("key", "--window", v.wid, c)
        v.wait_idle()
    v.s.xdotool("key", "--window", v.wid, "Return")
    wait_for("the load error", lambda: len(v.stderr) > errors_before)
    v.wait_idle()
    if not re.match(r"^quatview: error: .*broken\.gltf", v.stderr[-1]):
        raise Failure(f"expected an error line naming broken.gltf, got {v.stderr[-1]!r}")
    text = hud_texts(v)[-1]
    if "error: " not in text or "broken.gltf" not in text:
        raise Failure(f"the HUD does not show the error: {text}")
    log(f"ok: the broken file: {v.stderr[-1]}")
    wait_title(v, "quatview - letter_f.glb")
    s.compare(v.screenshot("after_broken"), shot, True, "S after the broken file vs before (the model stays)")
    v.quit()
    # The replay opens the same file: the keys typed into the browser are recorded as the drop they made,
    # not as commands (L, E, T would loop, switch the light, the tone mapper).
    out = s.workdir / "replay" / "replay.png"
    r = Viewer(s, start, "--replay", rec, "--screenshot", out, cwd=out.parent, wait=False)
    r.wait_exit(60)
    s.images.append(out)
    s.compare(out, shot, True, "the replay's screenshot vs the live one after opening letter_f.glb")
    typed = [e for e in json.loads(rec.read_text())["events"] if e["type"] == "key" and e.get("action") == 1
             and e.get("key") in (ord("L"), ord("E"), ord("T"))]
    if typed:
        raise Failure(f"keys typed into the browser were recorded as commands: {typed}")

    def check_recent(lines, newest):
        if len(lines) > 10:
            raise Failure(f"the recent file has {len(lines)} lines")
        if lines[:len(newest)] != newest:
            raise Failure(f"the recent file starts {lines[:3]}, not {newest}")
        if any(not l.startswith("/") for l in lines) or any("broken" in l for l in lines):
            raise Failure(f"the recent file lists a bad path: {lines}")
    lines = recent.read_text().splitlines()
    check_recent(lines, [str(letter), str(start)])
    leftovers = [p.name for p in state.iterdir() if p.name != "recent"]
    if leftovers:
        raise Failure(f"temporaries beside the recent file: {leftovers}")
    log(f"ok: the recent file: {len(lines)} lines, newest {lines[0]}")
    must_fail("a recent list without the file opened", lambda: check_recent(lines[1:], [str(letter)]))
    # The browser lists them: Ctrl+O then Esc leaves the model (and Esc does not quit).
    recent.unlink()
    recent.mkdir()  # a folder in the way: the viewer warns and goes on, the folder stays
    v = Viewer(s, letter, "--size", "800x600", "--hud-layout")
    press_key(v, "ctrl+o")
    wait_for("the browser", lambda: "| files " in hud_texts(v)[-1])
    press_key(v, "Escape")
    v.require_alive("after Esc in the browser")
    if "| files " in hud_texts(v)[-1]:
        raise Failure(f"Esc did not close the browser: {hud_texts(v)[-1]}")
    v.quit()
    if not recent.is_dir() or not any("recent" in l and "warning" in l for l in v.stderr):
        raise Failure(f"a folder as the recent file: expected one warning and the folder kept, stderr {v.stderr}")
    log(f"ok: a folder in the recent file's place: {v.stderr[-1]}")


def case_reset_display(s):
    """Shift+R after a drag and M, T, [, G, D, W, E, B, O, A, H, I: the scene (S) is the same bytes as when
    the window opened and the HUD names no mode. Twin: before Shift+R the scene differs."""
    model = s.model("letter_f.glb")
    v = Viewer(s, model, "--size", "800x600", "--hud-layout")
    opened = v.screenshot("opened").read_bytes()
    v.drag([(400, 300), (450, 320), (500, 340)])  # before H and I, whose panels would take the pointer
    for key in ["m", "t", "bracketleft", "g", "d", "w", "e", "b", "o", "a", "h", "i"]:
        press_key(v, key)

    def same_as_opened(shown, when):
        if shown != opened:
            raise Failure(f"{when}, the scene is not the one the window opened with")
    must_fail("the scene with the modes switched", lambda: same_as_opened(v.screenshot("switched").read_bytes(), "switched"))
    press_key(v, "shift+r")
    same_as_opened(v.screenshot("reset").read_bytes(), "after Shift+R")
    text = hud_texts(v)[-1]
    if "modes:" in text:
        raise Failure(f"after Shift+R a mode is still named: {text}")
    log("ok: Shift+R: the opened scene byte for byte, no mode named")
    v.quit()
