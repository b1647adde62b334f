#!/usr/bin/env python3
"""Reads every JUnit XML result under a folder and prints one line per failure with where
to look, then exactly one line `N passed, N failed`. Exit status 1 on any failure or when no
test ran at all."""
import os
import sys
import xml.etree.ElementTree as ET


def first_lines(text, count=4, limit=600):
    lines = [l.strip() for l in (text or "").strip().splitlines() if l.strip()]
    return " | ".join(lines[:count])[:limit]


def summarize(results_dir, extra_failures):
    passed, failures = 0, list(extra_failures)
    for root, _, files in sorted(os.walk(results_dir)):
        for name in sorted(files):
            if not name.endswith(".xml"):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path)
            try:
                tree = ET.parse(path)
            except ET.ParseError as e:
                failures.append(f"{rel}: unreadable result file ({e})")
                continue
            cases = tree.getroot().iter("testcase")
            for case in cases:
                if case.get("status") == "notrun" or case.find("skipped") is not None:
                    continue
                bad = case.find("failure")
                if bad is None:
                    bad = case.find("error")
                label = f"{case.get('classname', '')}.{case.get('name', '')}".strip(".")
                if bad is None:
                    passed += 1
                else:
                    why = first_lines(bad.get("message")) or first_lines(bad.text)
                    failures.append(f"{label}: {why} (see {rel})")
    return passed, failures


def main():
    results_dir = sys.argv[1]
    extra = [line.strip() for line in sys.argv[2:] if line.strip()]
    passed, failures = summarize(results_dir, extra)
    for f in failures:
        print(f"FAILED {f}")
    print(f"{passed} passed, {len(failures)} failed")
    return 1 if failures or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
