#!/usr/bin/env python3
"""What `cmake --install` makes, checked as a user would meet it (docs/TESTING.md, "Packaging").

  check_packaging.py CHECK --build BUILD_DIR --source SOURCE_DIR --work DIR

CHECK is one of:
  install      install into DESTDIR/usr, move the tree elsewhere, and run the moved binary: --help,
               render of the default model (found under share/, not in the source tree), info, man -l
  completion   the generated completions, driven in bash, fish (complete -C) and zsh (its line editor in
               a pseudo-terminal), offer each command's flags, a flag's fixed values and the files of the
               right kind (none for a number); zsh -n and fish -n accept the zsh and fish scripts
  desktop      desktop-file-validate accepts the .desktop file; update-mime-database maps *.gltf and
               *.glb (and a .glb by its magic) to the glTF MIME types
  thumbnailer  the installed .thumbnailer's Exec line, run as a file manager runs it, on every sample
               model: a SIZE x SIZE RGBA PNG, transparent corners, the model opaque; a time limit ends
               a slow one with exit 3 and no output
Exit 0 when the check holds, 1 with the reason when it does not.
"""
import argparse
import os
import shutil
import struct
import subprocess
import sys
import zlib

REPO_MODELS = ("assets/quatview_axes.gltf",)


class CheckFailed(Exception):
    pass


def run(argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, **kw)


def install(build, work):
    """cmake --install into work/stage/usr (DESTDIR), then moved to work/moved/usr; returns that prefix."""
    stage = os.path.join(work, "stage")
    moved = os.path.join(work, "moved")
    shutil.rmtree(stage, ignore_errors=True)
    shutil.rmtree(moved, ignore_errors=True)
    env = dict(os.environ, DESTDIR=stage)
    r = run(["cmake", "--install", build, "--prefix", "/usr"], env=env)
    if r.returncode != 0:
        raise CheckFailed("cmake --install failed:\n" + r.stdout + r.stderr)
    os.rename(stage, moved)  # relocatable: nothing may remember where it was installed
    return os.path.join(moved, "usr")


def read_png(path):
    """(width, height, colour type, rows of RGBA bytes) of an 8-bit RGBA PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise CheckFailed("%s is not a PNG" % path)
    pos, idat, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", data[pos + 8:pos + 8 + length])
        elif kind == b"IDAT":
            idat.append(data[pos + 8:pos + 8 + length])
        pos += 12 + length
    width, height, depth, colour = header[:4]
    if depth != 8 or colour != 6:
        raise CheckFailed("%s: %d-bit colour type %d, not 8-bit RGBA" % (path, depth, colour))
    raw, stride, rows, prev = zlib.decompress(b"".join(idat)), width * 4, [], bytearray(width * 4)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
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
        rows.append(bytes(line))
        prev = line
    return width, height, rows


def check_install(args):
    prefix = install(args.build, args.work)
    binary = os.path.join(prefix, "bin", "quatview")
    expected = ["bin/quatview", "lib/quatview/quatview-window.so", "share/quatview/quatview_axes.gltf", "share/man/man1/quatview.1",
                "share/bash-completion/completions/quatview", "share/zsh/vendor-completions/_quatview",
                "share/fish/vendor_completions.d/quatview.fish", "share/applications/quatview.desktop",
                "share/mime/packages/quatview.xml", "share/thumbnailers/quatview.thumbnailer",
                "share/icons/hicolor/256x256/apps/quatview.png", "share/doc/quatview/copyright",
                "share/doc/quatview/LICENSE", "share/doc/quatview/CLI.md", "share/doc/quatview/TESTING.md",
                "share/doc/quatview/CI.md"]
    missing = [f for f in expected if not os.path.isfile(os.path.join(prefix, f))]
    if missing:
        raise CheckFailed("not installed: " + ", ".join(missing))
    r = run([binary, "--help"])
    if r.returncode != 0 or "quatview render" not in r.stdout:
        raise CheckFailed("installed quatview --help failed: " + r.stderr)
    # The default model comes from the moved tree's share/, not from the source tree.
    r = run([binary, "info", "--json"])
    model = os.path.join(prefix, "share", "quatview", "quatview_axes.gltf")
    if r.returncode != 0 or os.path.realpath(model) not in r.stdout and "../share/quatview" not in r.stdout:
        raise CheckFailed("info of the default model did not read %s:\n%s%s" % (model, r.stdout[:300], r.stderr))
    out = os.path.join(args.work, "installed.png")
    r = run([binary, "render", "-o", out, "--size", "64x64"], env={k: v for k, v in os.environ.items()
                                                                   if k != "DISPLAY"})
    if r.returncode != 0 or not os.path.isfile(out):
        raise CheckFailed("installed render failed: " + r.stderr)
    # `view` finds its window module in the moved tree: without a display it fails on the display, not on
    # a missing module (exit 3 naming where it looked).
    r = run([binary, "view"], env={k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")})
    if "quatview-window" in r.stderr or "display" not in r.stderr.lower():
        raise CheckFailed("installed view did not reach its window: exit %d, %s" % (r.returncode, r.stderr))
    r = run(["man", "-l", os.path.join(prefix, "share/man/man1/quatview.1")], env=dict(os.environ, MANPAGER="cat",
                                                                                    PAGER="cat", COLUMNS="100"))
    for word in ("SYNOPSIS", "thumbnail", "--time-limit", "EXIT STATUS", "left drag"):
        if word not in r.stdout.replace("\u2010", "-"):
            raise CheckFailed("man -l quatview.1 does not show %r:\n%s" % (word, r.stdout[:500] + r.stderr))
    print("installed and moved: %d files present, --help, info, render, view's module and man -l work"
          % len(expected))


def bash_complete(script, words, cwd=None):
    """COMPREPLY for the command line `words` (the last one being completed), as bash computes it."""
    line = " ".join(words)
    program = ("source %s\nCOMP_WORDS=(%s)\nCOMP_CWORD=%d\nCOMP_LINE=%s\n_quatview 2>/dev/null\n"
               "printf '%%s\\n' \"${COMPREPLY[@]}\"\n"
               % (script, " ".join("'%s'" % w for w in words), len(words) - 1, "'%s'" % line))
    r = run(["bash", "-c", program], cwd=cwd)
    if r.returncode != 0:
        raise CheckFailed("the bash completion failed for %r: %s" % (line, r.stderr))
    return [w for w in r.stdout.split("\n") if w]


def fish_complete(script, words, cwd):
    """What fish offers for the command line `words` (the last one being completed): `complete -C`."""
    line = " ".join(words)
    r = run(["fish", "--no-config", "-c", "source %s; complete -C %s" % (script, shell_quote(line))], cwd=cwd)
    if r.returncode != 0:
        raise CheckFailed("the fish completion failed for %r: %s" % (line, r.stderr))
    return [w.split("\t")[0] for w in r.stdout.split("\n") if w]


# zsh completes only in its line editor: an interactive zsh in a pseudo-terminal (zpty) is given the line
# and a Tab, with compadd wrapped to print every match between two NUL lines.
ZSH_DRIVER = r"""
zmodload zsh/zpty
zpty z zsh -f -i
zpty -w z 'PROMPT=; fpath=(%(fpath)s $fpath); autoload -U compinit; compinit -u -D'
zpty -w z 'bindkey "^I" complete-word; null-line () { echo -E - $'"'"'\0'"'"' }'
zpty -w z 'compprefuncs=( null-line ); comppostfuncs=( null-line exit )'
zpty -w z 'zstyle ":completion:*" list-grouped false; zstyle ":completion:*" insert-tab false'
zpty -w z 'compadd () { if [[ ${@[1,(i)(-|--)]} == *-(O|A|D)\ * ]]; then builtin compadd "$@"; return $?; fi; typeset -a hits; builtin compadd -A hits "$@"; (( $#hits )) || return 1; for h in $hits; do echo -E - "MATCH:$h"; done; builtin compadd "$@" }'
zpty -w z 'cd %(cwd)s'
zpty -w z %(line)s$'\t'
integer seen=0
while zpty -r z chunk; do
  print -rn -- "$chunk"
  [[ $chunk == *$'\0'*$'\0'* ]] && break
done
"""


def shell_quote(text):
    return "'" + text.replace("'", "'\\''") + "'"


def zsh_complete(script_dir, words, cwd):
    """What zsh's completion system offers for `words` (the last one being completed)."""
    line = " ".join(words)
    program = ZSH_DRIVER % {"fpath": shell_quote(script_dir), "cwd": shell_quote(cwd), "line": shell_quote(line)}
    try:
        r = run(["zsh", "-f", "-c", program], timeout=20)
    except subprocess.TimeoutExpired:
        raise CheckFailed("the zsh completion did not answer for %r" % line)
    parts = r.stdout.split("\0")  # the matches are printed between the two NUL lines
    if len(parts) < 3:
        raise CheckFailed("the zsh completion printed no matches for %r: %r" % (line, r.stdout[-400:]))
    return [l.split("MATCH:", 1)[1].strip("\r") for l in parts[1].split("\n") if l.startswith("MATCH:")]


def check_completion(args):
    share = os.path.join(args.build, "share")
    bash = os.path.join(share, "bash-completion/completions/quatview")
    cases = [
        (["quatview", "ren"], {"render"}, set()),
        (["quatview", "render", "--ton"], {"--tonemap"}, {"--size"}),
        (["quatview", "render", "--tonemap", ""], {"pbr-neutral", "aces", "none"}, {"--size"}),
        (["quatview", "render", "--background", "n"], {"none"}, set()),
        (["quatview", "thumbnail", "--time"], {"--time-limit"}, set()),
        (["quatview", "compare", "--t"], {"--tolerance"}, {"--tonemap"}),  # compare has no --tonemap
        (["quatview", "--no-h"], {"--no-hud"}, set()),                      # no command: the viewer's flags
    ]
    for words, wanted, unwanted in cases:
        offered = set(bash_complete(bash, words))
        if not wanted <= offered or offered & unwanted:
            raise CheckFailed("bash completion of %r offered %s; wanted %s and none of %s"
                              % (" ".join(words), sorted(offered), sorted(wanted), sorted(unwanted)))
    checked = len(cases)
    for shell, path in (("zsh", "zsh/vendor-completions/_quatview"), ("fish", "fish/vendor_completions.d/quatview.fish")):
        r = run([shell, "-n", os.path.join(share, path)])
        if r.returncode != 0:
            raise CheckFailed("%s -n %s: %s" % (shell, path, r.stderr))
    # Every shell, run for real in a folder of files of each kind: the values of a fixed set, the files a
    # flag or an operand names (models, PNGs, any file), and nothing for a number.
    folder = os.path.join(args.work, "completion")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(os.path.join(folder, "sub"))
    for name in ("a.gltf", "b.png", "c.txt", "sky.hdr"):
        open(os.path.join(folder, name), "w").close()
    by_value = [
        (["quatview", "render", "--shading", ""], {"lit", "base-color", "coordinates"}, {"a.gltf"}),
        (["quatview", "render", "--up", ""], {"+Z", "-Y"}, {"a.gltf"}),
        (["quatview", "render", "--projection", ""], {"perspective", "ortho"}, {"a.gltf"}),
        (["quatview", "render", "--backend", ""], {"osmesa", "egl", "auto"}, {"a.gltf"}),
        (["quatview", "render", "--tonemap", ""], {"pbr-neutral", "aces", "none"}, {"a.gltf"}),
        (["quatview", "info", "--limit", ""], {"vertices=", "image-bytes="}, {"a.gltf"}),
        (["quatview", "animate", "a.gltf", "--times", ""], set(), {"a.gltf", "b.png", "c.txt"}),
        (["quatview", "render", "--environment", ""], {"sky.hdr", "none"}, {"a.gltf", "b.png"}),
        (["quatview", "compare", ""], {"b.png"}, {"a.gltf", "c.txt"}),
        (["quatview", "render", ""], {"a.gltf"}, {"b.png", "c.txt"}),
        (["quatview", "thumbnail", "a.gltf", ""], {"c.txt", "b.png"}, set()),
        (["quatview", "help", ""], {"render", "view", "info"}, {"help", "a.gltf"}),  # help is no topic of help
    ]
    zsh_dir = os.path.join(share, "zsh/vendor-completions")
    fish = os.path.join(share, "fish/vendor_completions.d/quatview.fish")
    for shell, complete in (("bash", lambda w: bash_complete(bash, w, folder)),
                            ("fish", lambda w: fish_complete(fish, w, folder)),
                            ("zsh", lambda w: zsh_complete(zsh_dir, w, folder))):
        for words, wanted, unwanted in by_value:
            offered = {o.rstrip("/") for o in complete(words)}
            if not wanted <= offered or offered & unwanted:
                raise CheckFailed("%s completion of %r offered %s; wanted %s and none of %s"
                                  % (shell, " ".join(words), sorted(offered), sorted(wanted), sorted(unwanted)))
            checked += 1
    print("completion: %d cases in bash, fish and zsh, and the zsh and fish scripts' syntax hold" % checked)


def check_desktop(args):
    source = os.path.join(args.source, "packaging")
    r = run(["desktop-file-validate", os.path.join(source, "quatview.desktop")])
    if r.returncode != 0 or r.stdout.strip():
        raise CheckFailed("desktop-file-validate: " + r.stdout + r.stderr)
    mime = os.path.join(args.work, "mime")
    shutil.rmtree(mime, ignore_errors=True)
    os.makedirs(os.path.join(mime, "packages"))
    shutil.copyfile(os.path.join(source, "quatview-mime.xml"), os.path.join(mime, "packages", "quatview.xml"))
    r = run(["update-mime-database", mime])
    if r.returncode != 0:
        raise CheckFailed("update-mime-database: " + r.stderr)
    globs = open(os.path.join(mime, "globs2")).read()
    magic = open(os.path.join(mime, "magic"), "rb").read()
    for wanted in ("model/gltf+json:*.gltf", "model/gltf-binary:*.glb"):
        if wanted not in globs:
            raise CheckFailed("update-mime-database made no glob %s:\n%s" % (wanted, globs))
    if b"model/gltf-binary" not in magic or b"glTF" not in magic:
        raise CheckFailed("no magic rule for a .glb's 'glTF' header")
    print("desktop entry valid; *.gltf, *.glb and the glTF magic map to the glTF MIME types")


def thumbnailer_command(prefix, model, output, size):
    entry = open(os.path.join(prefix, "share/thumbnailers/quatview.thumbnailer")).read()
    exec_line = next(l for l in entry.splitlines() if l.startswith("Exec="))[len("Exec="):]
    words = [{"%i": model, "%o": output, "%s": str(size)}.get(w, w) for w in exec_line.split()]
    words[0] = os.path.join(prefix, "bin", words[0])
    return words


def check_thumbnailer(args):
    prefix = install(args.build, args.work)
    models = [os.path.join(args.source, m) for m in REPO_MODELS]
    models += sorted(os.path.join(args.models, f) for f in os.listdir(args.models)
                     if f.endswith((".gltf", ".glb")) and "animated" not in f)
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    for i, model in enumerate(models):
        out = os.path.join(args.work, "thumb%d.png" % i)
        size = (128, 256)[i % 2]
        r = run(thumbnailer_command(prefix, model, out, size), env=env, timeout=60)
        if r.returncode != 0:
            raise CheckFailed("thumbnail of %s failed (%d): %s" % (model, r.returncode, r.stderr))
        width, height, rows = read_png(out)
        if (width, height) != (size, size):
            raise CheckFailed("thumbnail of %s is %dx%d, not %dx%d" % (model, width, height, size, size))
        alpha = [row[x * 4 + 3] for row in rows for x in range(width)]
        corners = [rows[y][x * 4 + 3] for y in (0, height - 1) for x in (0, width - 1)]
        covered = sum(1 for a in alpha if a == 255) / len(alpha)
        if any(corners) or covered < 0.02:
            raise CheckFailed("thumbnail of %s: corner alpha %s, %.1f%% opaque (want transparent corners and "
                              "the model drawn)" % (model, corners, 100 * covered))
    # A time limit far below what the work takes ends it: exit 3, one line, no output file.
    slow = os.path.join(args.work, "slow.png")
    words = thumbnailer_command(prefix, models[0], slow, 1024) + ["--time-limit", "0.001"]
    r = run(words, env=env, timeout=60)
    if r.returncode != 3 or os.path.exists(slow) or "--time-limit" not in r.stderr:
        raise CheckFailed("a thumbnail over its time limit gave exit %d, output %s, stderr %r"
                          % (r.returncode, "present" if os.path.exists(slow) else "absent", r.stderr))
    print("thumbnailer: %d models drawn with transparent backgrounds; the time limit holds" % len(models))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("check", choices=["install", "completion", "desktop", "thumbnailer"])
    p.add_argument("--build", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--models", help="folder of generated test models (thumbnailer)")
    p.add_argument("--work", required=True)
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    try:
        {"install": check_install, "completion": check_completion, "desktop": check_desktop,
         "thumbnailer": check_thumbnailer}[args.check](args)
    except CheckFailed as e:
        print("check_packaging %s: FAILED: %s" % (args.check, e), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
