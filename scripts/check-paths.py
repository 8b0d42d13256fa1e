#!/usr/bin/env python3
"""Fails when a shipped file names a path outside the repository.

usage: scripts/check-paths.py [ROOT]

Looks in data/, docs/, scripts/, examples/, README.md and the CMake files for machine paths
(absolute paths into the top-level folders work, root, home, mnt and srv) and for relative paths ("../...") that leave the
repository when resolved from the file that holds them. External robots and meshes are named
by package:// URIs (docs/robot-description.md, "The package search path"). Prints one line per
offending place and exits 1 if there is any.
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
FOLDERS = ("data", "docs", "scripts", "examples")
FILES = ("README.md", "CMakeLists.txt")
TEXT = (".yaml", ".yml", ".md", ".py", ".sh", ".txt", ".urdf", ".srdf", ".xml", ".cmake", ".cpp", ".hpp", ".json")
MACHINE = re.compile(r"(?<![\w.])/(work|root|home|mnt|srv)/")
RELATIVE = re.compile(r"(?<![\w/.])((?:\.\./)+)([\w.\-/]*)")


def files():
    for name in FILES:
        yield os.path.join(ROOT, name)
    for folder in FOLDERS:
        for base, dirs, names in os.walk(os.path.join(ROOT, folder)):
            dirs[:] = [d for d in dirs if d != "__pycache__"]
            for n in names:
                if n.endswith(TEXT) or n == "CMakeLists.txt":
                    yield os.path.join(base, n)


def main():
    bad = 0
    for path in files():
        if not os.path.isfile(path):
            continue
        rel = os.path.relpath(path, ROOT)
        with open(path, encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                for m in MACHINE.finditer(line):
                    print(f"{rel}:{number}: machine path '{line[m.start():].split()[0]}'")
                    bad += 1
                for m in RELATIVE.finditer(line):
                    target = os.path.normpath(os.path.join(os.path.dirname(path), m.group(1)))
                    if os.path.commonpath([target, ROOT]) != ROOT:
                        print(f"{rel}:{number}: '{m.group(0)}' leaves the repository")
                        bad += 1
    if bad:
        print(f"check-paths: {bad} path(s) outside the repository (use package:// URIs)")
        return 1
    print("check-paths: no shipped file names a path outside the repository")
    return 0


if __name__ == "__main__":
    sys.exit(main())
