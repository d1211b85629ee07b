#!/usr/bin/env python3
"""Check (or refresh) tests/data/validation/expected.json against the Khronos glTF-Validator.

    python3 tests/validation/check_expected.py            # rerun the validator, report differences
    python3 tests/validation/check_expected.py --update   # rewrite expected.json (review the diff!)

expected.json records, for every file in tests/data/validation, what the validator says:
its errors (severity 0) and warnings (severity 1) as {code, pointer, severity, message},
sorted by (severity, pointer, code, message), and, for reference only, the codes of its infos
and hints ("CODE POINTER" strings). Pointers are kept as the validator prints them, with two
normalisations: a missing pointer (GLB container issues) is recorded as "" (the whole file),
and the validator's "/" for the document root is recorded as "" (in RFC 6901 "/" would be the
member named "" of the root).

The validator is a development tool (npm install -g gltf-validator); CI does not have it. When it
is not installed this script says so and exits 0 without checking anything (exit 3 with
--require). Exit 1 when the validator disagrees with the record (or a file is missing from
it / the record lists a file that is gone), 0 when they agree.

It also checks the naming convention: a file whose name starts with "valid_" must be valid
(no errors) for the validator.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
DATA = os.path.join(REPO, "tests", "data", "validation")
EXPECTED = os.path.join(DATA, "expected.json")
RUNNER = os.path.join(HERE, "run_khronos_validator.js")

sys.path.insert(0, HERE)
import make_cases  # noqa: E402  (for the README table)


def case_files():
    return sorted(f for f in os.listdir(DATA) if f.endswith((".gltf", ".glb")))


def normalise_pointer(pointer):
    if pointer in (None, "/"):
        return ""
    return pointer


def record_of(report):
    """The expected.json entry for one validator report."""
    if "validatorFailure" in report:
        return {"valid": False, "validatorFailure": report["validatorFailure"], "messages": [], "infos": []}
    messages, infos = [], []
    for m in report["issues"]["messages"]:
        pointer = normalise_pointer(m.get("pointer"))
        if m["severity"] in (0, 1):
            messages.append({"code": m["code"], "pointer": pointer, "severity": m["severity"],
                             "message": m["message"]})
        else:
            infos.append("%s %s" % (m["code"], pointer))
    messages.sort(key=lambda m: (m["severity"], m["pointer"], m["code"], m["message"]))
    errors = sum(1 for m in messages if m["severity"] == 0)
    return {"valid": errors == 0, "errors": errors, "warnings": len(messages) - errors,
            "messages": messages, "infos": sorted(infos)}


def run_validator(files):
    """{file name: expected.json entry} from running the validator now, or None if unavailable."""
    if shutil.which("node") is None:
        return None, "node is not installed"
    proc = subprocess.run(["node", RUNNER] + files, cwd=DATA, capture_output=True, text=True)
    if proc.returncode not in (0,):
        if "not installed" in proc.stderr:
            return None, proc.stderr.strip()
        if not proc.stdout.strip():
            raise SystemExit("validator run failed:\n" + proc.stderr)
    reports = json.loads(proc.stdout)
    if len(files) == 1:
        reports = {files[0]: reports}
    version = None
    for rep in reports.values():
        version = rep.get("validatorVersion", version)
    return ({name: record_of(rep) for name, rep in reports.items()}, version), None


def load_expected():
    if not os.path.exists(EXPECTED):
        return None
    with open(EXPECTED, encoding="utf-8") as f:
        return json.load(f)


def write_expected(records, version):
    doc = {
        "about": ("What the Khronos glTF-Validator says about each file of tests/data/validation: "
                  "errors (severity 0) and warnings (severity 1); infos/hints as codes only. "
                  "Written by tests/validation/check_expected.py --update; see tests/validation/README.md."),
        "validator": "gltf-validator (npm) %s" % version,
        "files": {name: records[name] for name in sorted(records)},
    }
    with open(EXPECTED, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1, sort_keys=False)
        f.write("\n")


def describe(entry):
    if entry is None:
        return "(absent)"
    return make_cases.verdict_text(entry)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--update", action="store_true", help="rewrite expected.json from the validator")
    parser.add_argument("--require", action="store_true", help="exit 3 when the validator is not installed")
    args = parser.parse_args(argv)

    files = case_files()
    result, why = run_validator(files)
    if result is None:
        print("check_expected: the Khronos validator is not available (%s); nothing checked" % why)
        return 3 if args.require else 0
    records, version = result

    problems = []
    for name in files:
        if name.startswith("valid_") and not records[name]["valid"]:
            problems.append("%s: named valid_ but the validator reports errors: %s" % (name, describe(records[name])))

    if args.update:
        write_expected(records, version)
        make_cases.update_readme(make_cases.load_expected(DATA))
        print("check_expected: wrote %s (%d files, validator %s)" % (os.path.relpath(EXPECTED), len(records), version))
        for p in problems:
            print("  " + p)
        return 1 if problems else 0

    expected = load_expected()
    if expected is None:
        print("check_expected: %s does not exist; run with --update" % os.path.relpath(EXPECTED))
        return 1
    recorded = expected["files"]
    if expected.get("validator") != "gltf-validator (npm) %s" % version:
        print("note: recorded with %s, now running %s" % (expected.get("validator"), version))
    for name in sorted(set(files) | set(recorded)):
        now, then = records.get(name), recorded.get(name)
        if now is None:
            problems.append("%s: recorded in expected.json but the file is gone" % name)
        elif then is None:
            problems.append("%s: not recorded in expected.json (validator: %s)" % (name, describe(now)))
        elif now["messages"] != then["messages"] or now["valid"] != then["valid"]:
            problems.append("%s: recorded %s, validator now %s" % (name, describe(then), describe(now)))
            was = {json.dumps(m, sort_keys=True) for m in then["messages"]}
            new = {json.dumps(m, sort_keys=True) for m in now["messages"]}
            for m in sorted(was - new):
                problems.append("    - " + m)
            for m in sorted(new - was):
                problems.append("    + " + m)
    for p in problems:
        print(p)
    differing = len({p.split(":")[0] for p in problems if not p.startswith(" ")})
    print("check_expected: %d files, %d differ from the record" % (len(files), differing))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
