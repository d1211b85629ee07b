"""`-o -` and a model from `-`, through real pipes (docs/CLI.md, "Standard input and output").

usage: stdio_test.py QUATVIEW MODELS_DIR OUTPUT_DIR
Each check runs a shell pipeline as a user would type it and compares the bytes that came through the
pipe with the same render written to a file.
"""
import argparse
import base64
import json
import os
import shlex
import subprocess
import sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("quatview", help="the quatview binary")
parser.add_argument("models", help="the folder of generated test models")
parser.add_argument("out", help="the folder to write into")
args = parser.parse_args()
quatview, models, out = args.quatview, args.models, os.path.join(args.out, "stdio")
os.makedirs(out, exist_ok=True)
failures = []


def shell(command):
    """Runs `command` in sh; returns (exit code, stdout bytes, stderr text)."""
    done = subprocess.run(["sh", "-c", command], capture_output=True, timeout=120)
    return done.returncode, done.stdout, done.stderr.decode(errors="replace")


def check(name, condition, detail=""):
    if not condition:
        failures.append(f"{name}: {detail}")
    print(("ok   " if condition else "FAIL ") + name)


def render_file(args, name, written=None):
    """The reference: the same render written to a file (`written`: the file it makes, for a pattern)."""
    path = os.path.join(out, name)
    code, _, err = shell(f"{q} render {args} -o {shlex.quote(path)}")
    if code != 0:
        raise SystemExit(f"reference render failed ({code}): {err}")
    return open(os.path.join(out, written or name), "rb").read()


q = shlex.quote(quatview)
glb = shlex.quote(os.path.join(models, "letter_f.glb"))

# A .glb through both pipes: the same bytes as the file render, nothing else on stdout.
reference = render_file(f"{glb} --size 96x64", "glb.png")
code, data, err = shell(f"cat {glb} | {q} render - -o - --size 96x64")
check("glb piped in and out", code == 0 and data == reference and err == "",
      f"exit {code}, {len(data)} bytes vs {len(reference)}, stderr {err!r}")

# --verbose says what it did on stderr; stdout is still exactly the PNG.
code, data, err = shell(f"cat {glb} | {q} render - -o - --size 96x64 --verbose")
check("verbose keeps stdout the PNG", code == 0 and data == reference, f"exit {code}, {len(data)} bytes")
check("verbose names standard input", "quatview: loaded - (standard input): 1 nodes" in err, err)

# Output only, the model from a file; the same as a literal `> x.png`.
x = os.path.join(out, "redirected.png")
code, _, err = shell(f"{q} render {glb} --size 96x64 -o - > {shlex.quote(x)}")
check("redirected to a file", code == 0 and open(x, "rb").read() == reference, err)

# A truncated stream: exit 2, one line naming standard input, nothing on stdout.
code, data, err = shell(f"head -c 500 {glb} | {q} render - -o -")
check("truncated stream", code == 2 and data == b"" and err.count("\n") == 1 and
      err.startswith("quatview: error: - (standard input): glb header: declares ") and "(truncated)" in err,
      f"exit {code}, {len(data)} bytes, {err!r}")

# The file budget holds for standard input too.
code, _, err = shell(f"cat {glb} | {q} info - --limit file-bytes=1000")
check("stdin over the file budget", code == 2 and
      err == "quatview: error: - (standard input): has more than 1000 bytes, the limit (--limit file-bytes)\n", err)

# A write that fails is the system's: exit 3, and the one line says where.
code, _, err = shell(f"{q} render --size 16x16 -o - > /dev/full")
check("write error", code == 3 and err == "quatview: error: standard output: cannot write: No space left on device\n",
      f"exit {code}, {err!r}")

# A .gltf on stdin: its .bin has no folder to come from ...
gltf = os.path.join(models, "hierarchy_textured.gltf")
code, data, err = shell(f"cat {shlex.quote(gltf)} | {q} render - -o -")
check("gltf with a relative URI refused", code == 2 and data == b"" and
      "- (standard input): buffers[0].uri: \"hierarchy_textured.bin\" names a file, and a model read from standard "
      "input has no folder" in err, err)

# ... and with every file embedded as a data: URI it renders as the file does.
document = json.load(open(gltf))
for array in ("buffers", "images"):
    for item in document.get(array, []):
        if "uri" in item:
            payload = open(os.path.join(models, item["uri"]), "rb").read()
            item["uri"] = "data:application/octet-stream;base64," + base64.b64encode(payload).decode()
embedded = os.path.join(out, "embedded.gltf")
json.dump(document, open(embedded, "w"))
reference = render_file(f"{gltf} --size 80x80", "gltf.png")
code, data, err = shell(f"cat {shlex.quote(embedded)} | {q} render - -o - --size 80x80")
check("self-contained gltf piped", code == 0 and data == reference, f"exit {code}, {err!r}")

# A sequence of one frame goes to stdout; one of three is refused before any work.
reference = render_file("--turntable 1 --size 64x64 --axis-angle 0,1,0,20", "turn_%d.png", "turn_0.png")
code, data, err = shell(f"{q} render --turntable 1 --size 64x64 --axis-angle 0,1,0,20 -o -")
check("one-frame sequence", code == 0 and data == reference, err)
code, data, err = shell(f"{q} render --turntable 3 -o -")
check("three-frame sequence refused", code == 2 and data == b"" and
      "-o: - (standard output) takes one image, and this sequence has 3 frames" in err, err)

# The float pass through stdout: a 16-bit coordinates PNG, as to a file.
reference = render_file("--shading coordinates --bits 16 --size 64x64", "coordinates16.png")
code, data, err = shell(f"{q} render --shading coordinates --bits 16 --size 64x64 -o - | cat")
check("16-bit coordinates piped", code == 0 and data == reference, err)

# Standard input where it cannot be: the window, and a batch's model.
code, _, err = shell(f"{q} view - < /dev/null")
check("view refuses -", code == 2 and "MODEL: - (standard input): the window reads its model from a file" in err, err)

print("\n".join(failures) if failures else "all passed")
sys.exit(1 if failures else 0)
