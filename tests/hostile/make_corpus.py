#!/usr/bin/env python3
"""Writes every hostile case's files (and a CASE.txt with its command and expectation) into OUT/NAME/,
for looking at them or feeding them to other tools: make_corpus.py OUT [NAME...]. The tests generate the
same files into a fresh sandbox per run (tests/hostile/hostile.py); FIFOs and symlinks are made by each
case's setup and are not written here."""
import argparse
import os
import pathlib
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hostile  # noqa: E402

cases = hostile.all_cases()
parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("out", type=pathlib.Path)
parser.add_argument("names", nargs="*", metavar="NAME", help="default: every case")
args = parser.parse_args()
for name in args.names:
    if name not in cases:
        parser.error(f"no case {name!r}")
out = args.out
for name in args.names or cases:
    case = cases[name]
    folder = out / name
    folder.mkdir(parents=True, exist_ok=True)
    hostile.write_files(folder, case.files)
    (folder / "CASE.txt").write_text(f"quatview {' '.join(case.args)}\nexit {case.exit}\nstderr ~ {case.stderr}\n")
    print(folder)
