#!/usr/bin/env python3
"""PROGRAM --help shows the default of every option that takes a value (CLI11's "--runs INT=100").

Usage: help_shows_defaults.py PROGRAM [EXPECTED ...]: also each EXPECTED text must be in the help.
"""
import re
import subprocess
import sys

# "--runs INT:INT in [1 - 100000]=100": the name, the type (with a range check), "=" and the default.
OPTION = re.compile(r"^\s+(?:-\w,)?(--[\w-]+) ([A-Z]+(?::[A-Z]+ in \[[^\]]*\])?)(=\S*)?")


def main():
    program, expected = sys.argv[1], sys.argv[2:]
    text = subprocess.run([program, "--help"], capture_output=True, text=True, check=True).stdout
    options = [OPTION.match(line) for line in text.splitlines()]
    options = [match for match in options if match]
    missing = [match[1] for match in options if not match[3]]
    absent = [e for e in expected if e not in text]
    if not options:
        print(f"{program} --help lists no option with a value:\n{text}")
        return 1
    if missing or absent:
        print(f"{program} --help shows no default for {', '.join(missing) or '-'}; "
              f"lacks {', '.join(absent) or '-'} (CLI11: app.option_defaults()->always_capture_default()):\n{text}")
        return 1
    print(f"{program} --help: the default of each of its {len(options)} options with a value: "
          f"{', '.join(m[1] + ' ' + m[2] + m[3] for m in options)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
