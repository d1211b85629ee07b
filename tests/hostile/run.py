#!/usr/bin/env python3
"""Runs hostile-input cases: run.py --list | run.py QUATVIEW NAME... (exit 1 when a case fails).

QUATVIEW_SANITIZED=1 in the environment (the ASan+UBSan pass) lifts the address-space limit and the RSS
check (ASan reserves terabytes of address space) and allows more time."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hostile  # noqa: E402


def main() -> int:
    cases = hostile.all_cases()
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--list", action="store_true", help="print the cases' names, separated by ';'")
    parser.add_argument("quatview", nargs="?", help="the quatview binary")
    parser.add_argument("names", nargs="*", metavar="NAME", help="the cases to run (--list names them)")
    args = parser.parse_args()
    if args.list:
        print(";".join(cases))
        return 0
    if not args.quatview:
        parser.error("the quatview binary is needed")
    quatview, names = os.path.abspath(args.quatview), args.names
    sanitized = os.environ.get("QUATVIEW_SANITIZED") == "1"
    failed = False
    for name in names:
        problems = hostile.run_case(cases[name], quatview, sanitized)
        for p in problems:
            print(f"FAIL hostile.{name}: {p}")
        failed = failed or bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
