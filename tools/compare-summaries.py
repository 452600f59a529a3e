#!/usr/bin/env python3
"""Compares two summary.json files case by case (by name): pass, tolerance, reference, and every
metric and param that is not a timing (wall, cpu, memory, rates). Prints each difference and a
last line "N cases, M values compared, K differences". Used to show that a refactor leaves the
figures of the suites unchanged (docs/harness.md, 'Refactors and figures').

Usage: tools/compare-summaries.py BEFORE/summary.json AFTER/summary.json
"""
import json
import math
import sys

TIMING = ("wall", "cpu", "rss", "per_s", "seconds", "_s_per", "time_s", "steps_per", "cost", "pareto")


def is_timing(key):
    return any(t in key for t in TIMING)


def same(x, y):
    if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
        return True
    return x == y


def main(before_path, after_path):
    before_summary, after_summary = json.load(open(before_path)), json.load(open(after_path))
    before = {c["name"]: c for c in before_summary["cases"]}
    after = after_summary["cases"]
    # A single suite compared against a composite one ("quick"): cases of the other suites are not gone.
    whole = before_summary.get("suite") == after_summary.get("suite")
    differences = compared = 0
    for case in after:
        old = before.pop(case["name"], None)
        if old is None:
            print("new case:", case["name"])
            differences += 1
            continue
        for field in ("pass", "tolerance", "reference"):
            if not same(case.get(field), old.get(field)):
                print(case["name"], field, old.get(field), "->", case.get(field))
                differences += 1
        for group in ("metrics", "params"):
            for key in sorted(set(case.get(group, {})) | set(old.get(group, {}))):
                if is_timing(key):
                    continue
                compared += 1
                x, y = old.get(group, {}).get(key), case.get(group, {}).get(key)
                if not same(x, y):
                    print(case["name"], group, key, x, "->", y)
                    differences += 1
    for name in before if whole else []:
        print("case gone:", name)
        differences += 1
    print(f"{len(after)} cases, {compared} values compared, {differences} differences")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
