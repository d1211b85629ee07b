#!/usr/bin/env python3
"""Write the fuzzer's seed corpus into OUTDIR (outside the repository, e.g. /tmp/quatview-fuzz-corpus).

  python3 tests/fuzz/make_corpus.py OUTDIR

Seeds: tests/data/*.gl*, assets/quatview_axes.gltf and the models of
`assets/generate_models.py all` (except bench_100k.glb: 2.4 MB and 100k triangles make every
execution slow and would raise libFuzzer's -max_len to 2.4 MB). The fuzzer loads each input from an
otherwise empty directory, so a model that refers to side files (hierarchy_textured.gltf: .bin and
.png) is also written self-contained: once with data URIs, once with the image in a bufferView, and
once as a .glb with buffer and image in the BIN chunk.
"""
import argparse
import base64
import glob
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def data_uri(mime, data):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode("ascii"))


def pad4(data, byte=b"\0"):
    return data + byte * (-len(data) % 4)


def glb(document, blob):
    text = pad4(json.dumps(document, separators=(",", ":")).encode(), b" ")
    blob = pad4(blob)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out", help="the corpus folder")
    out = parser.parse_args().out
    os.makedirs(out, exist_ok=True)
    seeds = sorted(glob.glob(os.path.join(ROOT, "tests", "data", "*.gl*")))
    seeds.append(os.path.join(ROOT, "assets", "quatview_axes.gltf"))
    with tempfile.TemporaryDirectory() as models:
        subprocess.run([sys.executable, os.path.join(ROOT, "assets", "generate_models.py"), "all", models], check=True)
        for name in sorted(os.listdir(models)):
            if name.endswith((".gltf", ".glb")) and name != "bench_100k.glb":
                seeds.append(os.path.join(models, name))
        for seed in seeds:
            shutil.copy(seed, os.path.join(out, os.path.basename(seed)))

        with open(os.path.join(models, "hierarchy_textured.gltf")) as f:
            document = json.load(f)
        with open(os.path.join(models, document["buffers"][0]["uri"]), "rb") as f:
            blob = f.read()
        with open(os.path.join(models, document["images"][0]["uri"]), "rb") as f:
            png = f.read()

        embedded = json.loads(json.dumps(document))
        embedded["buffers"][0]["uri"] = data_uri("application/octet-stream", blob)
        embedded["images"][0]["uri"] = data_uri("image/png", png)
        with open(os.path.join(out, "hierarchy_textured_data_uris.gltf"), "w") as f:
            json.dump(embedded, f, separators=(",", ":"))

        # The image in a bufferView at the end of the buffer.
        in_view = json.loads(json.dumps(document))
        combined = pad4(blob) + png
        in_view["bufferViews"].append({"buffer": 0, "byteOffset": len(pad4(blob)), "byteLength": len(png)})
        in_view["images"][0] = {"bufferView": len(in_view["bufferViews"]) - 1, "mimeType": "image/png"}
        in_view["buffers"][0] = {"byteLength": len(combined), "uri": data_uri("application/octet-stream", combined)}
        with open(os.path.join(out, "hierarchy_textured_image_in_view.gltf"), "w") as f:
            json.dump(in_view, f, separators=(",", ":"))

        binary = json.loads(json.dumps(in_view))
        binary["buffers"][0] = {"byteLength": len(combined)}
        with open(os.path.join(out, "hierarchy_textured.glb"), "wb") as f:
            f.write(glb(binary, combined))
    print("%d seeds in %s" % (len(os.listdir(out)), out))


if __name__ == "__main__":
    main()
