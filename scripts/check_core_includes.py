#!/usr/bin/env python3
"""The cores are ROS-free: no source of a package's `<pkg>_core` library, and no project header
it includes (followed transitively), includes a ROS, message or nodelet header. On Debian the ROS
headers are in /usr/include, so a compiler would not catch it; this reads the includes.

Usage: check_core_includes.py [RESULTS_DIR]
Prints each offending include chain and `N cores checked, N with ROS includes`; with RESULTS_DIR
it also writes a JUnit file there (one test case per core), which `scripts/run-tests` counts.
Exit status 1 when a core includes ROS."""
import os
import re
import sys

import junit_result

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
# Headers of ROS itself and of message, tf, plugin and conversion packages.
ROS_HEADER = re.compile(
    r"^(ros|rosbag|nodelet|pluginlib|tf2_ros|tf2_eigen|tf2_geometry_msgs|tf2|image_transport|cv_bridge|"
    r"pcl_conversions|pcl_ros|rviz|message_filters|dynamic_reconfigure|[a-z0-9_]+_msgs|[a-z0-9_]+_srvs)/")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
CORE = re.compile(r"add_library\(\s*\$\{PROJECT_NAME\}_core\b([^)]*)\)", re.S)


def core_sources(package_dir):
    """The source files of the package's core library, from its CMakeLists.txt."""
    with open(os.path.join(package_dir, "CMakeLists.txt")) as f:
        text = re.sub(r"#[^\n]*", "", f.read())
    m = CORE.search(text)
    if not m:
        return []
    return [os.path.join(package_dir, s) for s in m.group(1).split() if s.endswith((".cpp", ".cc", ".c"))]


def resolve(name, including_file, include_dirs):
    """The project file an include names, or None (a system or third-party header)."""
    for d in [os.path.dirname(including_file)] + include_dirs:
        path = os.path.normpath(os.path.join(d, name))
        if os.path.isfile(path):
            return path
    return None


def ros_chains(source, include_dirs):
    """Every chain source -> ... -> a ROS header, depth first, each project file read once."""
    chains, seen, stack = [], set(), [(source, [os.path.relpath(source, ROOT)])]
    while stack:
        path, chain = stack.pop()
        if path in seen:
            continue
        seen.add(path)
        with open(path, errors="replace") as f:
            includes = INCLUDE.findall(f.read())
        for name in includes:
            if ROS_HEADER.match(name):
                chains.append(chain + [name])
                continue
            found = resolve(name, path, include_dirs)
            if found:
                stack.append((found, chain + [os.path.relpath(found, ROOT)]))
    return chains


def main():
    results_dir = sys.argv[1] if len(sys.argv) > 1 else None
    src = os.path.join(ROOT, "src")
    packages = sorted(d for d in os.listdir(src) if os.path.isfile(os.path.join(src, d, "CMakeLists.txt")))
    include_dirs = [os.path.join(src, p, "include") for p in packages]
    cases, bad = [], 0
    for p in packages:
        sources = core_sources(os.path.join(src, p))
        if not sources:
            continue
        chains = []
        for s in sources:
            if not os.path.isfile(s):
                chains.append([os.path.relpath(s, ROOT), "(listed in CMakeLists.txt, missing)"])
                continue
            chains += ros_chains(s, include_dirs)
        for c in chains:
            print(f"{p}_core includes ROS: " + " -> ".join(c))
        bad += 1 if chains else 0
        cases.append((p, chains))
    print(f"{len(cases)} cores checked, {bad} with ROS includes")
    if results_dir:
        junit_result.write(results_dir, "core_includes",
                           [(f"{p}_core_is_ros_free", "; ".join(" -> ".join(c) for c in chains) or None)
                            for p, chains in cases])
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
