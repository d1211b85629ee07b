#!/usr/bin/env python3
"""Check `quatview validate` and `quatview info` against the Khronos glTF-Validator's record.

    python3 tests/validation/compare_quatview.py QUATVIEW_BINARY [options] [FILE ...]

For every file of tests/data/validation (or the FILE names given) it runs

    QUATVIEW validate FILE --json      (expected output, one JSON object on stdout:
        {"file": PATH, "errors": N, "warnings": M,
         "issues": [{"severity": "error"|"warning", "code": "STRING",
                     "pointer": "/json/pointer", "message": "text"}]})
    QUATVIEW info FILE

and compares with tests/data/validation/expected.json (the validator's verdict, recorded by
check_expected.py; the validator itself is not needed here). A file agrees when:

 (a) Verdict. The validator reports an error  <=>  `validate` exits 1 and its JSON has at least
     one issue of severity "error". For a file the validator calls valid (no errors; warnings
     allowed), `validate` must exit 0 with no issue of severity "error": quatview may warn, never
     refuse. In both cases "errors" and "warnings" must equal the counts of the issues listed.
 (b) Pointers. Every distinct JSON pointer P of a validator error must be matched by the pointer
     Q of at least one quatview issue of severity "error". Pointers are compared as RFC 6901
     token lists (split at "/", then "~1" -> "/" and "~0" -> "~"); Q matches P when one list is
     a prefix of the other, i.e. Q equals P, Q is an ancestor of P (Q="/accessors/1" matches
     P="/accessors/1/byteOffset") or Q is a descendant of P (Q="/nodes/0/matrix/3" matches
     P="/nodes/0/matrix"). Prefixes are whole tokens: "/nodes/1" does not match "/nodes/10".
     One exception: a quatview pointer for the whole document ("" or "/") matches only a
     validator pointer for the whole document. The validator gives no pointer (recorded as "")
     for GLB container errors and "/" for the root; both are the whole document, so any
     quatview error pointer matches them. Warnings are not compared (shown in the table only).
 (c) Loading. A file the validator calls valid is loaded by `quatview info FILE` with exit 0.
     For a file with validator errors `info` may refuse it (exit 2) or, where the error does not
     change what is drawn, load it with warnings (exit 0); the table shows which, as "loads"
     or "refused".
 Always: no run may crash (exit other than 0-3, or a signal) or hang (--timeout, default 30 s).

 (d) Codes. For the validator codes in SAME_CODES below, each validator error of such a code must be
     matched by a quatview error of the same code at a matching pointer (as in (b)).
 Follow-on errors (FOLLOW_ON below): a validator error caused by another error of the file, which
 quatview does not repeat, is exempt from (b); each is listed with why.
 Exceptions (QUATVIEW_REFUSES below): a file the validator calls valid that quatview refuses on
 purpose, with the one code it must report instead. `validate` must exit 1 with an error of that
 code and `info` must exit 2: the specification's own rule outranks the validator's silence there.

The script prints one row per file and exits 1 on any disagreement, 0 when all agree.

--info-only skips `validate` and checks only the loader: (c), no crash or hang, and counts the
files whose validator errors `info` still loads. This gives a baseline for a loader that has no
`validate --json` yet: it "agrees" with the validator on a file when it loads a valid file and
refuses (exit 2) an invalid one.
"""

import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(REPO, "tests", "data", "validation")
EXPECTED = os.path.join(DATA, "expected.json")


# Valid to the validator, refused by quatview on purpose (docs/CLI.md, "What quatview refuses").
QUATVIEW_REFUSES = {
    # The validator does not check these extensions' data (UNSUPPORTED_EXTENSION, info); quatview decodes
    # it, and these files' "compressed" data is not a real stream, so the decoders refuse it.
    "extension_required_draco.gltf": "QUATVIEW_DRACO_DECODE",
    "extension_required_meshopt.gltf": "QUATVIEW_MESHOPT_DECODE",
    # A .gltf buffer without uri whose bytes a bufferView reads: the data exists nowhere.
    "buffer_without_uri_read_in_gltf.gltf": "BUFFER_MISSING_GLB_DATA",
}

# Validator errors that follow from another error of the same file and that quatview does not repeat:
# the validator reads a count written as a string ("3") as 0 and then finds every index out of range;
# quatview stops at the type error, which it reports at the same accessor.
FOLLOW_ON = {
    "json_string_for_number.gltf": {"/meshes/0/primitives/0/indices"},
}


# Rule (d): the validator's codes quatview reports by the same name (docs/CLI.md, "validate"): each such
# validator error needs a quatview error of that code at a matching pointer (rule (b)'s match).
SAME_CODES = {
    "TYPE_MISMATCH", "ACCESSOR_INDEX_OOB", "ACCESSOR_INVALID_FLOAT", "ACCESSOR_JOINTS_INDEX_DUPLICATE",
    "ACCESSOR_JOINTS_INDEX_OOB", "ACCESSOR_WEIGHTS_NEGATIVE", "ACCESSOR_WEIGHTS_NON_NORMALIZED",
    "NODE_SKIN_WITH_NON_SKINNED_MESH", "NODE_WEIGHTS_INVALID", "NODE_SKIN_NO_SCENE",
    "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT", "MESH_PRIMITIVE_INVALID_ATTRIBUTE",
    "MESH_PRIMITIVE_INDEXED_SEMANTIC_CONTINUITY", "MESH_PRIMITIVE_JOINTS_WEIGHTS_MISMATCH",
    "MESH_PRIMITIVE_MORPH_TARGET_NO_BASE_ACCESSOR", "MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS",
    "MESH_PRIMITIVE_NO_TANGENT_SPACE", "NON_REQUIRED_EXTENSION",
}


def pointer_tokens(pointer):
    """RFC 6901 tokens of a JSON pointer; "" and "/" (root, as the validator writes it) are []."""
    if pointer in ("", "/", None):
        return []
    if not pointer.startswith("/"):
        raise ValueError("not a JSON pointer: %r" % pointer)
    return [t.replace("~1", "/").replace("~0", "~") for t in pointer[1:].split("/")]


def pointer_matches(validator_pointer, quatview_pointer):
    """Rule (b): does quatview's pointer Q stand for the validator's pointer P?"""
    p, q = pointer_tokens(validator_pointer), pointer_tokens(quatview_pointer)
    if not q:
        return not p
    n = min(len(p), len(q))
    return p[:n] == q[:n]


def run(cmd, timeout):
    """(exit code or 'timeout' or 'signal N', stdout, stderr)."""
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return "timeout", "", ""
    if proc.returncode < 0:
        return "signal %d" % -proc.returncode, proc.stdout, proc.stderr
    return proc.returncode, proc.stdout, proc.stderr


def crashed(code):
    return not isinstance(code, int) or code not in (0, 1, 2, 3)


def check_validate(binary, path, entry, timeout):
    """(problems, summary text) for `quatview validate PATH --json`."""
    code, out, err = run([binary, "validate", path, "--json"], timeout)
    if crashed(code):
        return ["validate: %s" % code], "%s" % code
    try:
        report = json.loads(out)
        issues = report["issues"]
        errors = [i for i in issues if i["severity"] == "error"]
        warnings = [i for i in issues if i["severity"] == "warning"]
    except (ValueError, KeyError, TypeError):
        first = (err.strip().splitlines() or out.strip().splitlines() or ["no output"])[0]
        return ["validate: exit %s, no JSON report (%s)" % (code, first[:80])], "exit %s, no JSON" % code
    problems = []
    if report.get("errors") != len(errors) or report.get("warnings") != len(warnings):
        problems.append("validate: errors/warnings counts %s/%s but %d/%d issues listed"
                        % (report.get("errors"), report.get("warnings"), len(errors), len(warnings)))
    if any(i["severity"] not in ("error", "warning") for i in issues):
        problems.append("validate: an issue severity is neither error nor warning")
    if path.rsplit("/", 1)[-1] in QUATVIEW_REFUSES:
        wanted_code = QUATVIEW_REFUSES[path.rsplit("/", 1)[-1]]
        if code != 1 or wanted_code not in {i["code"] for i in errors}:
            problems.append("(exception) quatview must refuse it with %s; validate exits %s with %s"
                            % (wanted_code, code, ", ".join(sorted({i["code"] for i in errors})) or "no error"))
    elif entry["valid"]:
        if code != 0 or errors:
            problems.append("(a) the validator calls it valid; validate exits %s with %d error(s): %s"
                            % (code, len(errors), ", ".join(sorted({i["code"] for i in errors}))))
    else:
        if code != 1 or not errors:
            problems.append("(a) the validator reports errors; validate exits %s with %d error(s)" % (code, len(errors)))
        ours = [i.get("pointer", "") for i in errors]
        wanted = sorted({m["pointer"] for m in entry["messages"] if m["severity"] == 0})
        for p in wanted:
            if p in FOLLOW_ON.get(path.rsplit("/", 1)[-1], set()):
                continue
            if not any(pointer_matches(p, q) for q in ours):
                codes = sorted({m["code"] for m in entry["messages"] if m["severity"] == 0 and m["pointer"] == p})
                problems.append("(b) no quatview error at or around %s (%s); quatview's: %s"
                                % (p or '""', ", ".join(codes),
                                   ", ".join(sorted({q or '""' for q in ours})) or "none"))
        for m in entry["messages"]:
            if m["severity"] != 0 or m["code"] not in SAME_CODES or m["pointer"] in FOLLOW_ON.get(
                    path.rsplit("/", 1)[-1], set()):
                continue
            if not any(i["code"] == m["code"] and pointer_matches(m["pointer"], i.get("pointer", "")) for i in errors):
                problems.append("(d) no quatview %s error at or around %s" % (m["code"], m["pointer"] or '""'))
    summary = "exit %s, %dE %dW" % (code, len(errors), len(warnings))
    return problems, summary


def check_info(binary, path, entry, timeout):
    """(problems, summary text, loads?) for `quatview info PATH`."""
    code, _out, err = run([binary, "info", path], timeout)
    if crashed(code):
        return ["info: %s" % code], str(code), None
    problems = []
    if path.rsplit("/", 1)[-1] in QUATVIEW_REFUSES:
        if code != 2:
            problems.append("(exception) quatview must refuse it; info exits %s" % code)
        return problems, "refused (%s)" % code if code else "loads", code == 0
    if entry["valid"] and code != 0:
        reason = (err.strip().splitlines() or [""])[-1]
        problems.append("(c) the validator calls it valid; info exits %s: %s" % (code, reason[-120:]))
    if code == 0:
        return problems, "loads", True
    return problems, "refused (%s)" % code, False


def verdict_cell(entry):
    if entry["valid"]:
        return "valid" + (" (%dW)" % entry["warnings"] if entry["warnings"] else "")
    return ",".join(sorted({m["code"] for m in entry["messages"] if m["severity"] == 0}))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("quatview", help="the quatview binary")
    parser.add_argument("files", nargs="*", help="file names in tests/data/validation (default: all recorded)")
    parser.add_argument("--timeout", type=float, default=30.0, help="seconds per run (default 30)")
    parser.add_argument("--info-only", action="store_true", help="check only `quatview info` (loader baseline)")
    args = parser.parse_args(argv)

    with open(EXPECTED, encoding="utf-8") as f:
        expected = json.load(f)["files"]
    names = args.files or sorted(expected)
    binary = os.path.abspath(args.quatview)

    rows, failed, loads_invalid, baseline_agree = [], [], [], 0
    for name in names:
        entry = expected.get(name)
        if entry is None:
            print("%s: not in expected.json" % name)
            failed.append(name)
            continue
        path = os.path.join(DATA, name)
        problems = []
        vsummary = "-"
        if not args.info_only:
            p, vsummary = check_validate(binary, path, entry, args.timeout)
            problems += p
        p, isummary, loads = check_info(binary, path, entry, args.timeout)
        problems += p
        if loads and not entry["valid"]:
            loads_invalid.append(name)
        if loads is not None and loads == entry["valid"] and not p:
            baseline_agree += 1
        if problems:
            failed.append(name)
        rows.append((name, verdict_cell(entry), vsummary, isummary, "ok" if not problems else "FAIL", problems))

    w = [max(len(r[i]) for r in rows + [("file", "validator", "validate", "info", "")]) for i in range(4)]
    header = ("file", "validator", "validate --json", "info", "")
    print("  ".join(h.ljust(w[i]) for i, h in enumerate(header[:4])) + "  result")
    for r in rows:
        print("  ".join(r[i].ljust(w[i]) for i in range(4)) + "  " + r[4])
        for p in r[5]:
            print("    " + p)
    print()
    n_valid = sum(1 for n in names if n in expected and expected[n]["valid"])
    print("validator: %d valid, %d with errors" % (n_valid, len(names) - n_valid))
    print("loader baseline (info loads <=> validator valid): %d of %d agree; %d invalid file(s) load: %s"
          % (baseline_agree, len(names), len(loads_invalid), ", ".join(loads_invalid) or "none"))
    print("compare_quatview: %d passed, %d failed" % (len(names) - len(failed), len(failed)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
