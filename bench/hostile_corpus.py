#!/usr/bin/env python3
"""The hostile-input corpus as a benchmark: every case of tests/hostile run one after another, its wall
time and peak RSS against the goals (10 s, 1 GiB with the default budgets), as a Markdown table.

    python3 bench/hostile_corpus.py build/quatview [CASE ...]

Run it on an otherwise idle machine: the tests assert RSS and the exit code, and use time only to
detect hangs; this measures the time goal."""
import argparse
import os
import platform
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "hostile"))
import hostile  # noqa: E402


def main() -> int:
    cases = hostile.all_cases()
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("quatview", help="the binary to measure")
    parser.add_argument("names", nargs="*", metavar="CASE", help="default: every case")
    args = parser.parse_args()
    for name in args.names:
        if name not in cases:
            parser.error(f"no case {name!r}")
    quatview = os.path.abspath(args.quatview)
    names = args.names or list(cases)
    print(f"hostile corpus, {time.strftime('%Y-%m-%d')}, {platform.node()}, {os.cpu_count()} cores; "
          f"`python3 bench/hostile_corpus.py {args.quatview}`\n")
    print("| case | exit | wall s | peak RSS MiB | within goals |")
    print("| --- | --- | --- | --- | --- |")
    worst_time, worst_rss = ("", 0.0), ("", 0.0)
    for name in names:
        case = cases[name]
        measured: dict = {}
        problems = hostile.run_case(case, quatview, sanitized=False, measured=measured)
        ok = not problems and measured["seconds"] <= case.max_seconds and measured["rss_mib"] <= case.max_rss_mib
        print(f"| {name} | {measured.get('exit')} | {measured['seconds']:.2f} | {measured['rss_mib']:.0f} | "
              f"{'yes' if ok else 'NO'} |", file=sys.stderr if False else sys.stdout)
        worst_time = max(worst_time, (name, measured["seconds"]), key=lambda x: x[1])
        worst_rss = max(worst_rss, (name, measured["rss_mib"]), key=lambda x: x[1])
    print(f"\nslowest: {worst_time[0]} {worst_time[1]:.2f} s; largest: {worst_rss[0]} {worst_rss[1]:.0f} MiB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
