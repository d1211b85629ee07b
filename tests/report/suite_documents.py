"""Results documents of `quatview test` (src/suite/suite_report.h) made for the report tests, with
small PNGs whose colours say which image is which (expected blue, actual red, diff yellow), and a PNG
reader for Chromium's screenshots."""
import json
import os
import struct
import zlib

# The message of the failing case: what a metric might say, plus everything HTML and XML must escape.
HOSTILE_MESSAGE = 'ssim 0.981 < 0.99 & "quoted" \'single\' ]]> <script>alert(1)</script> <img src=x onerror=alert(2)>\u0001end'
HOSTILE_SUITE = 'suite <&> "x".json'
COLOURS = {"expected": (40, 90, 220), "actual": (220, 40, 40), "diff": (240, 220, 30)}


def png_bytes(width, height, rgb):
    """An 8-bit RGB PNG of one colour with a 2-pixel black frame (so its size shows on the page)."""
    rows = b""
    for y in range(height):
        row = bytearray()
        for x in range(width):
            edge = x < 2 or y < 2 or x >= width - 2 or y >= height - 2
            row += bytes((0, 0, 0)) if edge else bytes(rgb)
        rows += b"\x00" + bytes(row)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def read_png(data):
    """(width, height, channels, rows as lists of ints) of an 8-bit RGB or RGBA PNG (Chromium's screenshots)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, (depth, colour, interlace)
            n = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * n, [], [0] * (width * n)
    for y in range(height):
        f, line = raw[y * (stride + 1)], list(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - n] if i >= n else 0
            b, c = prev[i], (prev[i - n] if i >= n else 0)
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, n, rows


def case(name, verdict, value=None, threshold=0.99, message="", images=("expected", "actual", "diff"), seconds=0.25):
    c = {"name": name, "model": "models/%s.gltf" % name, "verdict": verdict, "metric": "ssim",
         "threshold": threshold, "message": message, "seconds": seconds,
         "images": {key: "cases/%s/%s.png" % (name, key) for key in images}}
    if value is not None:
        c["value"] = value
    return c


# A sequence case's actual frames, each its own colour, so a screenshot tells which frame is shown.
FRAME_ACTUAL = [(220, 40, 40), (40, 190, 70), (230, 120, 20), (150, 40, 200)]


def sequence_case(name, shown=2):
    """A failing sequence case of len(FRAME_ACTUAL) frames, the first failing frame `shown` (frames
    before it equal their baselines: no diff)."""
    count = len(FRAME_ACTUAL)
    frames = []
    for k in range(count):
        keys = ("expected", "actual", "diff") if k >= shown else ("expected", "actual")
        frames.append({key: "cases/%s/frames/%04d-%s.png" % (name, k, key) for key in keys})
    values = [0.0 if k < shown else 0.02 * (k + 1) for k in range(count)]
    c = case(name, "fail", values[shown], threshold=0.01, message="frame %d of %d differs" % (shown, count))
    c.update({"metric": "pixel", "images": dict(frames[shown]), "frames": count, "frame": shown,
              "failed_frames": count - shown, "worst_frame": count - 1, "worst_value": values[-1],
              "frame_values": values, "frame_images": frames})
    return c


def image_colour(path, key):
    """The colour write_document gives an image: its key's, a sequence's actual frames their own."""
    if key == "actual" and "/frames/" in path:
        return FRAME_ACTUAL[int(os.path.basename(path)[:4])]
    return COLOURS[key]


def standard_cases():
    """One case of each verdict, listed passes first (the page must put the failure first)."""
    return [
        case("a_pass", "pass", 0.9991),
        case("b_pass", "pass", 0.9995, seconds=0.5),
        case("c_new", "new", message="no baseline: cases/c_new/actual.png is the rendered image", images=("actual",)),
        case("d_error", "error", message='models/d_error.gltf: /meshes/0: "bad" <mesh> & more', images=()),
        case("z_fail", "fail", 0.981, message=HOSTILE_MESSAGE),
    ]


def write_document(folder, cases, suite=HOSTILE_SUITE, shard=(1, 1), image_size=(96, 64)):
    """folder/results.json and each case's images; returns the document's path."""
    os.makedirs(folder, exist_ok=True)
    for c in cases:
        for images in [c.get("images", {})] + c.get("frame_images", []):
            for key, path in images.items():
                os.makedirs(os.path.dirname(os.path.join(folder, path)), exist_ok=True)
                with open(os.path.join(folder, path), "wb") as f:
                    f.write(png_bytes(image_size[0], image_size[1], image_colour(path, key)))
    counts = {v: sum(c["verdict"] == v for c in cases) for v in ("pass", "fail", "new", "error")}
    doc = {"quatview_test": 1, "suite": suite, "shard": {"index": shard[0], "total": shard[1]}, "cases": cases,
           "summary": {"cases": len(cases), "passed": counts["pass"], "failed": counts["fail"], "new": counts["new"],
                       "errors": counts["error"], "seconds": sum(c["seconds"] for c in cases)}}
    path = os.path.join(folder, "results.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
    return path
