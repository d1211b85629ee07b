"""The offscreen backends (docs/TESTING.md, "Backends"): OSMesa and EGL on the same llvmpipe draw the same
bytes, a view 1 degree off is told apart, verify works on EGL, and a missing EGL is one clear line.

    check_backends.py CHECK --quatview BINARY --work DIR [--models DIR]

CHECK is one of: same-pixels-default, same-pixels-pbr, same-pixels-coordinates, twin-differs, verify-egl,
egl-unavailable, auto-without-egl, libraries-on-demand. Exit 0 when the check holds, 1 when it does not."""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pbr"))
import models  # noqa: E402  (tests/pbr/models.py: the PBR test models)

# libglvnd finds no EGL vendor library: what a machine without Mesa's libegl-mesa0 looks like.
NO_EGL = {"__EGL_VENDOR_LIBRARY_FILENAMES": "/nonexistent/egl_vendor.json"}
OFF = ["--axis-angle", "0.3,1,0.2,1"]  # the render tests' "a little off" twin
SYSTEM_ERROR = 3


class Failed(Exception):
    pass


def run(args, env_extra=None):
    env = dict(os.environ)
    env.pop("DISPLAY", None)  # offscreen backends never need one
    env.pop("QUATVIEW_TEST_BACKEND", None)  # each check names its backends itself
    env.update(env_extra or {})
    return subprocess.run(args, capture_output=True, text=True, env=env)


def render(quatview, backend, model, out, extra=(), env_extra=None):
    args = [quatview, "render"] + ([model] if model else []) + ["-o", out, "--backend", backend] + list(extra)
    result = run(args, env_extra)
    if result.returncode != 0:
        raise Failed(f"{' '.join(args)}: exit {result.returncode}: {result.stderr.strip()}")
    return out


def same_bytes(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def compare_exact(quatview, a, b):
    """quatview compare with no tolerance at all: exit 0 same pixels, 1 different."""
    return run([quatview, "compare", a, b, "--tolerance", "0", "--max-fraction", "0"]).returncode


def same_pixels(quatview, work, name, model, extra):
    osmesa = render(quatview, "osmesa", model, os.path.join(work, f"{name}.osmesa.png"), extra)
    egl = render(quatview, "egl", model, os.path.join(work, f"{name}.egl.png"), extra)
    if not same_bytes(osmesa, egl):
        code = compare_exact(quatview, osmesa, egl)
        raise Failed(f"{osmesa} and {egl} differ (compare --tolerance 0 exits {code})")
    print(f"{name}: osmesa and egl wrote the same {os.path.getsize(osmesa)} bytes")


GL_LIBRARIES = re.compile(r"^lib(OSMesa|EGL|EGL_mesa|LLVM-[0-9.]+)\.so")


def loaded_gl_libraries(args):
    """The OpenGL libraries a run of quatview maps, from the dynamic loader's own trace (LD_DEBUG=files)."""
    result = run(args, {"LD_DEBUG": "files"})
    if result.returncode != 0:
        raise Failed(f"{' '.join(args)}: exit {result.returncode}")
    names = set(re.findall(r"\bfile=(\S+) \[", result.stderr))
    return sorted(n for n in names if GL_LIBRARIES.match(os.path.basename(n)))


def libraries_on_demand(quatview, work):
    """libOSMesa (and its LLVM) and libEGL are opened when a context is made: not in the executable's
    DT_NEEDED, not mapped by the commands that draw nothing; mapped by render (so the check can fail)."""
    needed = subprocess.run(["readelf", "-d", quatview], capture_output=True, text=True, check=True).stdout
    needed = re.findall(r"\(NEEDED\).*\[(.+)\]", needed)
    if not needed or any(GL_LIBRARIES.match(n) for n in needed):
        raise Failed(f"the executable's DT_NEEDED: {needed}")
    model = pbr_model(work)
    for args in (["--version"], ["info", model], ["validate", model]):
        if loaded := loaded_gl_libraries([quatview] + args):
            raise Failed(f"quatview {' '.join(args)} loaded {loaded}")
    for backend, library in (("osmesa", "libOSMesa"), ("egl", "libEGL")):
        out = os.path.join(work, f"on-demand.{backend}.png")
        loaded = loaded_gl_libraries([quatview, "render", "--backend", backend, "--size", "16x16", "-o", out])
        if not any(os.path.basename(n).startswith(library + ".so") for n in loaded):
            raise Failed(f"render --backend {backend} did not load {library} (the trace cannot be read?): {loaded}")
    print(f"the executable needs {needed}; info, validate and --version load no GL library; render does")


def pbr_model(work):
    path = os.path.join(work, "textured_lit_sphere.gltf")
    models.textured_lit_sphere(path)
    return path


def check(name, quatview, work, models_dir):
    if name == "same-pixels-default":  # the bundled model, studio light, 4x MSAA resolved, sRGB PNG
        same_pixels(quatview, work, "default", None, ["--axis-angle", "1,1,0,30"])
    elif name == "same-pixels-pbr":  # textures, a punctual light, image light, PBR Neutral
        same_pixels(quatview, work, "pbr", pbr_model(work), ["--axis-angle", "0,1,0,40", "--size", "320x240"])
    elif name == "same-pixels-coordinates":  # the float measuring pass, read back as a 16-bit PNG
        same_pixels(quatview, work, "coordinates", os.path.join(models_dir, "hierarchy_textured.gltf"),
                    ["--shading", "coordinates", "--bits", "16", "--axis-angle", "1,2,3,77"])
    elif name == "twin-differs":  # the byte comparison can fail: EGL 1 degree off is not OSMesa's picture
        osmesa = render(quatview, "osmesa", None, os.path.join(work, "twin.osmesa.png"))
        egl = render(quatview, "egl", None, os.path.join(work, "twin.egl.png"), OFF)
        code = compare_exact(quatview, osmesa, egl)
        if same_bytes(osmesa, egl) or code != 1:
            raise Failed(f"a view 1 degree off was not told apart (compare exits {code})")
        print("twin: 1 degree off differs")
    elif name == "verify-egl":
        result = run([quatview, "verify", "--backend", "egl", "--axis-angle", "1,2,3,77"])
        if result.returncode != 0 or not result.stdout.startswith("backend: egl "):
            raise Failed(f"verify --backend egl: exit {result.returncode}: {result.stdout}{result.stderr}")
        print(result.stdout.strip())
    elif name == "egl-unavailable":
        out = os.path.join(work, "never.png")
        if os.path.exists(out):
            os.remove(out)
        result = run([quatview, "render", "-o", out, "--backend", "egl"], NO_EGL)
        lines = result.stderr.splitlines()
        if result.returncode != SYSTEM_ERROR or len(lines) != 1 or "EGL" not in lines[0] or os.path.exists(out):
            raise Failed(f"expected exit 3, one line naming EGL and no file; got exit {result.returncode}: "
                         f"{result.stderr!r}")
        print(lines[0])
    elif name == "auto-without-egl":  # auto needs no EGL at all: OSMesa draws, the same bytes as asked for
        osmesa = render(quatview, "osmesa", None, os.path.join(work, "auto.osmesa.png"))
        auto = render(quatview, "auto", None, os.path.join(work, "auto.auto.png"), env_extra=NO_EGL)
        if not same_bytes(osmesa, auto):
            raise Failed("--backend auto without EGL did not draw what --backend osmesa draws")
        result = run([quatview, "verify", "--axis-angle", "0,1,0,30"], NO_EGL)
        if result.returncode != 0 or not result.stdout.startswith("backend: osmesa "):
            raise Failed(f"verify without EGL: exit {result.returncode}: {result.stdout}{result.stderr}")
        print("auto without EGL: " + result.stdout.splitlines()[0])
    elif name == "libraries-on-demand":
        libraries_on_demand(quatview, work)
    else:
        raise SystemExit(__doc__)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("check")
    parser.add_argument("--quatview", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--models", default="")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    try:
        check(args.check, args.quatview, args.work, args.models)
    except Failed as e:
        print(f"{args.check}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
