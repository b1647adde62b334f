#!/usr/bin/env python3
"""Every argument of every launch and test file has a `doc=` (what `roslaunch --ros-args` shows).
An <arg> with `value=` is a constant, not an argument, and needs none.

Usage: check_launch_docs.py [RESULTS_DIR]
Prints each undocumented argument and `N files checked, N arguments without doc`; with
RESULTS_DIR it also writes a JUnit file there (one test case). Exit status 1 if any."""
import glob
import os
import sys
import xml.etree.ElementTree as ET

import junit_result

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


def files():
    pats = ["launch/*.launch", "test/*.test", "test/**/*.launch", "src/*/launch/*.launch", "src/*/test/*.test",
            "src/*/test/*.launch"]
    found = set()
    for p in pats:
        found.update(glob.glob(os.path.join(ROOT, p), recursive=True))
    return sorted(found)


def main():
    results_dir = sys.argv[1] if len(sys.argv) > 1 else None
    cases, missing = [], 0
    for path in files():
        rel = os.path.relpath(path, ROOT)
        try:
            args = ET.parse(path).getroot().iter("arg")
            bad = [a.get("name") for a in args if a.get("value") is None and not (a.get("doc") or "").strip()]
        except ET.ParseError as e:
            bad = [f"(unreadable: {e})"]
        for name in bad:
            print(f"{rel}: <arg name=\"{name}\"> has no doc=")
        missing += len(bad)
        cases.append((rel, bad))
    print(f"{len(cases)} files checked, {missing} arguments without doc")
    if results_dir:
        bad = [f"{rel}: {name}" for rel, names in cases for name in names]
        junit_result.write(results_dir, "launch_docs",
                           [("every_launch_argument_has_a_doc", ("no doc= on " + "; ".join(bad)) if bad else None)])
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
