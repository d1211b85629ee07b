"""--json for compare and verify: one JSON object on stdout with the text output's fields by name, numbers
as numbers, and the same exit code as the text form.

usage: json_test.py QUATVIEW REFERENCES_DIR OUTPUT_DIR
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("quatview", help="the quatview binary")
parser.add_argument("refs", help="the folder of reference files")
parser.add_argument("out", help="the folder to write into")
args = parser.parse_args()
quatview, refs, out = args.quatview, args.refs, args.out
failures = []


def check(name, condition, detail=""):
    if not condition:
        failures.append(f"{name}: {detail}")
    print(("ok   " if condition else "FAIL ") + name)


def run(*args):
    done = subprocess.run([quatview, *args], capture_output=True, text=True, timeout=120)
    return done.returncode, done.stdout, done.stderr


def both(name, args):
    """The text and the JSON form of one command: (exit codes equal, text, parsed JSON)."""
    code, text, err = run(*args)
    json_code, json_text, json_err = run(*args, "--json")
    try:
        document = json.loads(json_text)
    except json.JSONDecodeError as e:
        check(f"{name}: stdout is one JSON object", False, f"{e}: {json_text!r}")
        return code, text, {}
    check(f"{name}: stdout is one JSON object", isinstance(document, dict))
    check(f"{name}: same exit code", code == json_code, f"text {code}, json {json_code}: {err} {json_err}")
    return code, text, document


def number(pattern, text):
    return float(re.search(pattern, text).group(1))


a, b = os.path.join(refs, "axes_identity.png"), os.path.join(refs, "axes_yaw_90.png")
diff = os.path.join(out, "json_diff.png")
for name, args, code_wanted in [("compare differ", ["compare", a, b, "--diff", diff], 1),
                                ("compare match", ["compare", a, a], 0)]:
    code, text, j = both(name, args)
    check(f"{name}: exit {code_wanted}", code == code_wanted, str(code))
    numbers = ["differingPixels", "totalPixels", "differingFraction", "tolerance", "maxFraction",
               "maxChannelDifference", "rmse"]
    check(f"{name}: numbers are numbers", all(isinstance(j.get(k), (int, float)) for k in numbers), str(j))
    check(f"{name}: fields agree with the text",
          j["differingPixels"] == number(r"differing pixels: (\d+)", text) and
          j["totalPixels"] == number(r" of (\d+)", text) and
          j["tolerance"] == number(r"over tolerance (\d+)", text) and
          j["maxChannelDifference"] == number(r"max channel difference: (\d+)", text) and
          abs(j["rmse"] - number(r"RMSE: ([\d.]+)", text)) <= 0.005 and
          j["result"] == re.search(r"result: (\w+)", text).group(1), f"{j}\n{text}")
    if "inf" in text:
        check(f"{name}: psnr null when identical", j["psnr"] is None, str(j["psnr"]))
    else:
        check(f"{name}: psnr", abs(j["psnr"] - number(r"PSNR: ([\d.]+)", text)) <= 0.05, str(j["psnr"]))
    check(f"{name}: diffImage only with --diff", ("diffImage" in j) == ("--diff" in args), str(j))

for name, args, code_wanted in [("verify match", ["verify", "--axis-angle", "0.2,1,0.4,133", "--size", "128x128"], 0),
                                ("verify differ", ["verify", "--axis-angle", "0,1,0,30", "--size", "128x128",
                                                   "--max-error-deg", "0"], 1)]:
    code, text, j = both(name, args)
    check(f"{name}: exit {code_wanted}", code == code_wanted, str(code))
    requested = [float(v) for v in re.search(r"requested: (\S+)", text).group(1).split(",")]
    recovered = [float(v) for v in re.search(r"recovered: (\S+)", text).group(1).split(",")]
    axis_angle = [float(v) for v in re.search(r"recovered axis-angle: (\S+) deg", text).group(1).split(",")]
    check(f"{name}: quaternions as [w, x, y, z]",
          all(math.isclose(x, y, abs_tol=1e-5) for x, y in zip(j["requested"], requested)) and
          all(math.isclose(x, y, abs_tol=1e-5) for x, y in zip(j["recovered"], recovered)) and
          len(j["requested"]) == 4 and len(j["recovered"]) == 4, f"{j}\n{text}")
    check(f"{name}: axis-angle", all(math.isclose(x, y, abs_tol=1e-5) for x, y in
                                     zip(j["recoveredAxisAngle"]["axis"] + [j["recoveredAxisAngle"]["degrees"]],
                                         axis_angle)), str(j["recoveredAxisAngle"]))
    check(f"{name}: the rest by name",
          j["pixels"] == number(r"pixels: (\d+)", text) and
          math.isclose(j["errorDegrees"], number(r"error: ([\d.]+) deg", text), abs_tol=1e-6) and
          j["allowedDegrees"] == number(r"allowed ([\d.e-]+)\)", text) and
          isinstance(j["rmsResidual"], float) and isinstance(j["conditioning"], float) and
          j["backend"] == re.search(r"backend: (.*)", text).group(1) and
          j["result"] == re.search(r"result: (\w+)", text).group(1), f"{j}\n{text}")

print("\n".join(failures) if failures else "all passed")
sys.exit(1 if failures else 0)
