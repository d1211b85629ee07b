#!/usr/bin/env python3
"""A sequence killed by a real signal: no temporary is left and every finished frame is intact.

signal_test.py QUATVIEW SIGNAL (TERM or INT). Starts `quatview render --turntable` in a fresh folder, waits
until a few frames are written, sends the signal while later frames are being written, and checks that
the process died of it, that no ".NAME.XXXXXX" temporary remains, and that every frame is a complete PNG
(every chunk's CRC, IEND last) that quatview itself reads back."""
import argparse
import os
import pathlib
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib


def complete_png(path: pathlib.Path) -> bool:
    data = path.read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return False
    pos, last = 8, b""
    while pos + 12 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = data[pos + 8 + length:pos + 12 + length]
        if len(body) != length or len(crc) != 4 or struct.unpack(">I", crc)[0] != zlib.crc32(kind + body) & 0xFFFFFFFF:
            return False
        pos, last = pos + 12 + length, kind
    return last == b"IEND" and pos == len(data)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("which", choices=["TERM", "INT"], help="the signal to send")
    args = parser.parse_args()
    quatview, which = args.quatview, args.which
    sig = {"TERM": signal.SIGTERM, "INT": signal.SIGINT}[which]
    with tempfile.TemporaryDirectory(prefix="signal-") as tmp:
        folder = pathlib.Path(tmp)
        process = subprocess.Popen([quatview, "render", "--turntable", "1000", "--size", "320x240", "-o",
                                    str(folder / "f_%04d.png")], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        deadline = time.monotonic() + 60
        while len(list(folder.glob("f_*.png"))) < 4 and process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        if process.poll() is not None:
            print(f"quatview ended before the signal: {process.returncode} {process.stderr.read()!r}")
            return 1
        process.send_signal(sig)
        code = process.wait(timeout=30)
        problems = []
        if code != -sig:
            problems.append(f"exit {code}, expected death by SIG{which} ({-sig})")
        names = sorted(os.listdir(folder))
        temporaries = [n for n in names if n.startswith(".")]
        frames = [n for n in names if n.startswith("f_")]
        if temporaries:
            problems.append(f"temporaries left: {temporaries}")
        if len(frames) >= 1000:
            problems.append("the sequence finished before the signal")
        for name in frames:
            if not complete_png(folder / name):
                problems.append(f"{name} is not a complete PNG")
        expected = [f"f_{k:04d}.png" for k in range(len(frames))]
        if frames != expected:
            problems.append(f"frames are not 0..{len(frames) - 1}: {frames}")
        last = str(folder / frames[-1])
        check = subprocess.run([quatview, "compare", last, last], capture_output=True)
        if check.returncode != 0:
            problems.append(f"quatview cannot read {frames[-1]} back: {check.stderr!r}")
        print(f"SIG{which} after {len(frames)} frames: exit {code}, {len(temporaries)} temporaries")
        for p in problems:
            print("FAIL: " + p)
        return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
