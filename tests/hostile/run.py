#!/usr/bin/env python3
"""Runs hostile-input cases: run.py --list | run.py QUATVIEW NAME... (exit 1 when a case fails).

QUATVIEW_SANITIZED=1 in the environment (the ASan+UBSan pass) lifts the address-space limit and the RSS
check (ASan reserves terabytes of address space) and allows more time."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hostile  # noqa: E402


def main() -> int:
    cases = hostile.all_cases()
    if sys.argv[1:] == ["--list"]:
        print(";".join(cases))
        return 0
    quatview, names = os.path.abspath(sys.argv[1]), sys.argv[2:]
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
