#!/usr/bin/env python3
"""maps/ holds exactly what scripts/make-maps.py writes, byte for byte.

Runs the script into a temporary folder and compares: a shipped map edited by hand, or a
change to the script committed without its output, fails here with the file's name.
"""
import filecmp
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
SHIPPED = os.path.join(ROOT, "maps")


def main():
    with tempfile.TemporaryDirectory() as written:
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "make-maps.py"), written], check=True)
        expected, shipped = sorted(os.listdir(written)), sorted(os.listdir(SHIPPED))
        if expected != shipped:
            print(f"maps/ holds {shipped}, make-maps.py writes {expected}: run scripts/make-maps.py and commit maps/")
            return 1
        differing = [name for name in expected
                     if not filecmp.cmp(os.path.join(written, name), os.path.join(SHIPPED, name), shallow=False)]
        if differing:
            print("not what make-maps.py writes: " + ", ".join("maps/" + name for name in differing) +
                  ": change the script, not the map, then run scripts/make-maps.py and commit both")
            return 1
    print(f"maps/: {len(expected)} files, as make-maps.py writes them")
    return 0


if __name__ == "__main__":
    sys.exit(main())
