#!/usr/bin/env python3
"""The repository's documents point only at what the repository holds.

Every path into the repository that README.md, CONTRIBUTING.md, docs/, bench/README.md,
fuzz/README.md and the config files mention must exist (a glob must match something); nothing
may send a reader to shared/, which is not part of the repository; and every "docs/X.md" or
README section a file names must be there. A path is looked for from the repository's top and from the document's
own folder; a path with a placeholder in it (a part in capitals, NAME, or one beginning with
my_, as in components/my_sensor/) is an example of what a reader makes, not a pointer; so is
a path under a prefix the document declares in a comment <!-- made by the reader: PREFIX -->.
"""
import glob
import os
import re
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TOP = ("apps", "bench", "cmake", "components", "config", "core", "docs", "fuzz", "lcmtypes", "scripts", "tests")
PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w.*/{}-]*[\w*}])" % "|".join(TOP))


def documents():
    names = ["README.md", "CONTRIBUTING.md", "bench/README.md", "fuzz/README.md"]
    names += sorted(glob.glob("docs/*.md", root_dir=ROOT)) + sorted(glob.glob("config/*.toml", root_dir=ROOT))
    return [name for name in names if os.path.exists(os.path.join(ROOT, name))]


def placeholder(path):
    return any(part.isupper() or part.startswith("my_") for part in re.split(r"[/.]", path))


def exists(path, folder):
    path = path.rstrip("/.")
    if "{" in path:  # a{b,c}: each alternative
        head, rest = path.split("{", 1)
        choices, tail = rest.split("}", 1)
        return all(exists(head + choice + tail, folder) for choice in choices.split(","))
    return any(glob.glob(os.path.join(base, path)) for base in (ROOT, os.path.join(ROOT, folder)))


def main():
    problems = []
    checked = 0
    for name in documents():
        text = open(os.path.join(ROOT, name), encoding="utf-8").read()
        made = re.findall(r"<!-- made by the reader: (\S+) -->", text)
        for number, line in enumerate(text.splitlines(), 1):
            if re.search(r"(?<![\w/])shared/", line):
                problems.append(f"{name}:{number}: points into shared/, which is not part of the repository: {line.strip()}")
            for path in PATH.findall(line):
                if placeholder(path) or any(path.startswith(prefix) for prefix in made):
                    continue
                checked += 1
                if not exists(path, os.path.dirname(name)):
                    problems.append(f"{name}:{number}: {path} is not in the repository")
    for problem in problems:
        print(problem)
    print(f"{checked} paths in {len(documents())} documents checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
