"""The report page in real headless Chromium (issue 22, item 10): python3 report_browser_test.py TOOL OUT.
Chromium is driven over the DevTools protocol (--remote-debugging-pipe: JSON messages on fds 3 and 4, so
no network port and no websocket library). The page opened from file:// must: load every case's images
(naturalWidth > 0), show the failed case first, move between cases with j and k, and show the slider (the
actual left of the line, the expected right, the line dragged with the mouse) and the flicker view (the
two alternating) when keys 2 and 3 are pressed: checked in the screenshot's pixels, not only in the DOM.
Twins: a report with an image deleted, and one whose script is removed, must fail those checks. The
screenshot stays in OUT/report.png. Exit 77 (CTest's skip) when chromium is not installed."""
import argparse
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import suite_documents as sd  # noqa: E402

SKIP = 77


class CheckFailed(Exception):
    pass


def expect(condition, what):
    if not condition:
        raise CheckFailed(what)


class Browser:
    """Headless Chromium with one page, spoken to over --remote-debugging-pipe."""

    def __init__(self, profile):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def plumb():  # the browser reads commands on fd 3 and writes answers on fd 4
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.proc = subprocess.Popen(
            ["chromium", "--headless=new", "--no-sandbox", "--remote-debugging-pipe", "--user-data-dir=" + profile,
             "--no-first-run", "--no-default-browser-check", "--disable-extensions", "--hide-scrollbars",
             "--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "about:blank"],
            preexec_fn=plumb, pass_fds=(3, 4), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer, self._next, self.session, self.events = b"", 0, None, []
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        self.session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        for domain in ("Page", "Runtime"):
            self.call(domain + ".enable")
        self.call("Emulation.setDeviceMetricsOverride", width=1100, height=900, deviceScaleFactor=1, mobile=False)

    def _read(self, timeout):
        while b"\0" not in self._buffer:
            ready, _, _ = select.select([self._from_browser], [], [], timeout)
            if not ready:
                raise CheckFailed("chromium did not answer within %g s" % timeout)
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise CheckFailed("chromium closed the DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, timeout=20, **params):
        self._next += 1
        message = {"id": self._next, "method": method, "params": params}
        if self.session and not method.startswith("Target."):
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        while True:
            answer = self._read(timeout)
            if answer.get("id") == self._next:
                if "error" in answer:
                    raise CheckFailed("%s: %s" % (method, answer["error"]))
                return answer.get("result", {})
            self.events.append(answer)

    def wait_for(self, method, timeout=20):
        while True:
            for i, e in enumerate(self.events):
                if e.get("method") == method:
                    return self.events.pop(i)
            self.events.append(self._read(timeout))

    def js(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise CheckFailed("page script failed: %s" % r["exceptionDetails"])
        return r["result"].get("value")

    def open(self, path):
        self.events.clear()
        self.call("Page.navigate", url="file://" + os.path.abspath(path))
        self.wait_for("Page.loadEventFired")

    def key(self, key):
        code = {"ArrowDown": 40, "ArrowUp": 38, ".": 190, ",": 188}.get(key) or ord(key.upper())
        for kind in ("keyDown", "keyUp"):
            extra = {"text": key} if kind == "keyDown" and len(key) == 1 else {}
            self.call("Input.dispatchKeyEvent", type=kind, key=key, windowsVirtualKeyCode=code, **extra)

    def drag(self, x0, x1, y):
        self.call("Input.dispatchMouseEvent", type="mousePressed", x=x0, y=y, button="left", clickCount=1)
        for x in (x0 + (x1 - x0) * t / 4 for t in range(1, 5)):
            self.call("Input.dispatchMouseEvent", type="mouseMoved", x=x, y=y, button="left", buttons=1)
        self.call("Input.dispatchMouseEvent", type="mouseReleased", x=x1, y=y, button="left", clickCount=1)

    def pixel(self, x, y):
        """The colour shown at page pixel (x, y), from a 1x1 screenshot."""
        import base64
        x, y = x + self.js("scrollX"), y + self.js("scrollY")  # a clip is in page coordinates
        shot = self.call("Page.captureScreenshot", format="png",
                         clip={"x": x, "y": y, "width": 1, "height": 1, "scale": 1})
        _, _, _, rows = sd.read_png(base64.b64decode(shot["data"]))
        return tuple(rows[0][:3])

    def errors(self):
        return [e for e in self.events if e.get("method") == "Runtime.exceptionThrown" or
                (e.get("method") == "Runtime.consoleAPICalled" and e["params"]["type"] == "error")]

    def close(self):
        try:
            os.killpg(self.proc.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        self.proc.wait(timeout=10)


def near(colour, name):
    return all(abs(a - b) <= 8 for a, b in zip(colour, sd.COLOURS[name]))


def check_images(b, cases):
    images = b.js("Array.from(document.images, i => [i.getAttribute('src'), i.complete, i.naturalWidth])")
    # Side by side shows each image once; the slider and flicker views show expected and actual again.
    both = [("expected" in c["images"] and "actual" in c["images"]) for c in cases]
    want = sum(3 if two and k in ("expected", "actual") else 1 for c, two in zip(cases, both) for k in c["images"])
    expect(len(images) == want, "%d images on the page, not %d" % (len(images), want))
    broken = [src for src, complete, width in images if not complete or width == 0]
    expect(not broken, "broken images: %s" % broken)
    return len(images)


def check_order(b):
    order = b.js("Array.from(document.querySelectorAll('section.case'), s => s.dataset.verdict)")
    expect(order[:1] == ["fail"] and order == sorted(order, key=["fail", "error", "new", "pass"].index),
           "case order %s" % order)


def stage_box(b, view):
    """The view's stage in the viewport (where mouse events and screenshots of the visible page point)."""
    return b.js("(() => { const r = document.querySelector('section.case.current .%s .stage').getBoundingClientRect();"
                " return [r.left, r.top, r.width, r.height]; })()" % view)


def check_views(b):
    """j/k move between cases, 2 shows the slider (line dragged), 3 the flicker; all seen in pixels."""
    b.key("j")
    b.key("j")
    b.key("k")
    current = b.js("document.activeElement.id + ' ' + document.querySelector('section.case.current')?.id")
    expect(current == "case-z_fail case-z_fail", "after j j k the current case is %r" % current)
    b.key("ArrowDown")
    expect(b.js("document.activeElement.id") != "case-z_fail", "ArrowDown did not move on")
    b.key("ArrowUp")
    b.key("2")
    shown = b.js("Array.from(document.querySelectorAll('section.case.current .view'), v => v.hidden)")
    expect(shown == [True, False, True], "after 2, the side/slider/flicker views hidden: %s" % shown)
    x, y, w, h = stage_box(b, "slider")
    expect(w > 10 and h > 10, "the slider has no size: %s" % [w, h])
    mid = y + h / 2
    left, right = b.pixel(x + 0.3 * w, mid), b.pixel(x + 0.7 * w, mid)
    expect(near(left, "actual") and near(right, "expected"),
           "slider at 50%%: left %s right %s, not actual (red) and expected (blue)" % (left, right))
    b.drag(x + 0.8 * w, x + 0.15 * w, mid)
    after = b.pixel(x + 0.3 * w, mid)
    value = b.js("document.querySelector('section.case.current .slider input').value")
    expect(near(after, "expected") and abs(int(value) - 15) <= 1,
           "after dragging the line to 15%%: %s at 30%% (not expected, blue), range %s" % (after, value))
    b.key("3")
    x, y, w, h = stage_box(b, "flicker")
    # The two alternate twice a second; a loaded machine may take a while to show both.
    seen, texts, start = set(), set(), time.time()
    while (len(seen) < 2 or len(texts) < 2) and time.time() - start < 10:
        p = b.pixel(x + w / 2, y + h / 2)
        seen.update(n for n in ("expected", "actual") if near(p, n))
        texts.add(b.js("document.querySelector('section.case.current .showing').textContent"))
        time.sleep(0.1)
    expect(seen == {"expected", "actual"} and texts == {"expected", "actual"},
           "flicker over %.1f s showed %s, said %s" % (time.time() - start, sorted(seen), sorted(texts)))


def check_frames(b):
    """A sequence case opens on its first failing frame (2); . and , step the frames: the index, the
    images' files and the pixels shown change; a frame equal to its baseline has no diff shown."""
    section = "document.getElementById('case-zz_sequence')"
    b.js(section + ".focus(); " + section + ".scrollIntoView({block: 'start'}); 0")
    b.key("1")

    def shown():
        index = b.js(section + ".querySelector('.frame-index').textContent")
        src = b.js(section + ".querySelector('.side img[data-image=actual]').getAttribute('src')")
        diff = b.js(section + ".querySelector('.side img[data-image=diff]').closest('figure').hidden")
        x, y, w, h = b.js("(() => { const r = " + section + ".querySelector('.side img[data-image=actual]')"
                          ".getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()")
        return index, src, diff, b.pixel(x + w / 2, y + h / 2)

    def expect_frame(k, step):
        index, src, diff_hidden, colour = shown()
        expect(index == str(k) and src.endswith("%04d-actual.png" % k),
               "after %s: frame %s (%s), not %d" % (step, index, src, k))
        expect(all(abs(a - c) <= 8 for a, c in zip(colour, sd.FRAME_ACTUAL[k])),
               "after %s: the actual image shows %s, not frame %d's %s" % (step, colour, k, sd.FRAME_ACTUAL[k]))
        expect(diff_hidden == (k < 2), "after %s: frame %d's diff %s" % (step, k, "hidden" if diff_hidden else "shown"))

    expect_frame(2, "opening")
    b.key(".")
    expect_frame(3, ".")
    b.key(".")
    expect_frame(3, ". at the last frame")
    b.key(",")
    b.key(",")
    expect_frame(1, ", ,")
    b.js(section + ".querySelector('.frames button[data-step=\"1\"]').click(); 0")
    expect_frame(2, "the next frame button")


def main(tool, out):
    if not shutil.which("chromium"):
        print("chromium is not installed: skipped")
        return SKIP
    out = os.path.join(out, "browser")
    shutil.rmtree(out, ignore_errors=True)
    cases = sd.standard_cases() + [sd.sequence_case("zz_sequence")]
    folder = os.path.join(out, "run")
    sd.write_document(folder, cases, image_size=(240, 160))
    subprocess.run([tool, "report", os.path.join(folder, "results.json"), folder], check=True, timeout=60)
    # The twins' reports: one image gone, and the page without its script.
    broken_images, no_script = os.path.join(out, "broken-images"), os.path.join(out, "no-script")
    for twin in (broken_images, no_script):
        shutil.copytree(folder, twin)
    os.remove(os.path.join(broken_images, "cases/z_fail/expected.png"))
    page = open(os.path.join(no_script, "index.html")).read()
    with open(os.path.join(no_script, "index.html"), "w") as f:
        f.write(page[:page.index("<script>")] + page[page.index("</script>") + 9:])

    profile = tempfile.mkdtemp(prefix="quatview-chromium-")
    started = time.time()
    b = Browser(profile)
    print("chromium started in %.1f s" % (time.time() - started))
    try:
        b.open(os.path.join(folder, "index.html"))
        n = check_images(b, cases)
        check_order(b)
        check_views(b)
        check_frames(b)
        check_images(b, cases)
        expect(not b.errors(), "the page reported errors: %s" % b.errors())
        print("%d images loaded, the failure first, j/k, slider and flicker work, frames step" % n)
        b.key("2")  # the screenshot to look at: the failed case's slider
        shot = b.call("Page.captureScreenshot", format="png")
        import base64
        with open(os.path.join(out, "report.png"), "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        for twin, check in ((broken_images, lambda: check_images(b, cases)), (no_script, lambda: check_views(b)),
                            (no_script, lambda: check_frames(b))):
            b.open(os.path.join(twin, "index.html"))
            try:
                check()
            except CheckFailed as e:
                print("twin reported:", e)
            else:
                raise CheckFailed("the check passed on the deliberately broken %s" % twin)
    finally:
        b.close()
        shutil.rmtree(profile, ignore_errors=True)
    return 0


if __name__ == "__main__":
    try:
        parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
        parser.add_argument("tool", help="suite_report_tool (tests/report)")
        parser.add_argument("out", help="the folder to write into")
        args = parser.parse_args()
        sys.exit(main(args.tool, args.out))
    except CheckFailed as e:
        print("FAILED:", e)
        sys.exit(1)
