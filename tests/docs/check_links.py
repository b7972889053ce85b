#!/usr/bin/env python3
"""The repository's documents point only at what the repository holds.

Every path into the repository that README.md, CONTRIBUTING.md, docs/, bench/README.md,
fuzz/README.md and the config files mention must exist (a glob must match something); nothing
may send a reader to shared/, which is not part of the repository. A path is looked for from the
repository's top and from the document's own folder; a path with a placeholder in it (a part in
capitals, NAME, or one beginning with my_, as in components/my_sensor/) is an example of what a
reader makes, not a pointer; so is a path under a prefix the document declares in a comment
<!-- made by the reader: PREFIX -->.

Every Markdown link of those documents, [text](target) or ![picture](target), must resolve as a
reader's browser resolves it: the target from the document's own folder, and its #section (into
the same document or another one) a heading there, named as GitHub names it. And the front door
stays short: with --front-door, README.md has at most 200 lines, and docs/README.md links every
page of docs/.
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


README_MOST_LINES = 200
FENCE = re.compile(r"^\s*(```|~~~)")
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def outside_code(text):
    """(line number, line) of the lines outside fenced code blocks, inline code taken out."""
    fenced = False
    for number, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield number, re.sub(r"`+[^`]*`+", "", line)


def slug(heading):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading).strip().lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path):
    """Every #section of a Markdown file: its headings' slugs, a repeated one with -1, -2, ..."""
    seen, found = {}, set()
    fenced = False
    for line in open(path, encoding="utf-8").read().splitlines():
        if FENCE.match(line):
            fenced = not fenced
            continue
        heading = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if fenced or not heading:
            continue
        base = slug(heading.group(1))
        count = seen.get(base, 0)
        seen[base] = count + 1
        found.add(base if count == 0 else f"{base}-{count}")
    return found


def link_problems(name, text):
    """The links of one Markdown document that lead nowhere, or to a section that is not there."""
    problems = []
    folder = os.path.dirname(os.path.join(ROOT, name))
    for number, line in outside_code(text):
        for target in LINK.findall(line):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
                continue
            path, _, section = target.partition("#")
            where = os.path.normpath(os.path.join(folder, path)) if path else os.path.join(ROOT, name)
            if not os.path.exists(where):
                problems.append(f"{name}:{number}: the link {target} leads to {os.path.relpath(where, ROOT)}, which is not there")
            elif section and where.endswith(".md") and section not in anchors(where):
                problems.append(f"{name}:{number}: the link {target}: {os.path.relpath(where, ROOT)} has no section #{section}")
    return problems


def front_door_problems():
    """README.md stays short, and docs/README.md lists every page of docs/."""
    problems = []
    lines = len(open(os.path.join(ROOT, "README.md"), encoding="utf-8").read().splitlines())
    if lines > README_MOST_LINES:
        problems.append(f"README.md has {lines} lines, more than {README_MOST_LINES}: move the detail to a page of docs/")
    index = os.path.join(ROOT, "docs", "README.md")
    if not os.path.exists(index):
        return problems + ["docs/README.md, the index of docs/, is not there"]
    linked = {os.path.normpath(os.path.join(ROOT, "docs", target.partition("#")[0]))
              for _, line in outside_code(open(index, encoding="utf-8").read()) for target in LINK.findall(line)}
    for page in sorted(glob.glob("docs/*.md", root_dir=ROOT)):
        if page != "docs/README.md" and os.path.join(ROOT, page) not in linked:
            problems.append(f"docs/README.md does not list {page}: add a line with a link to it")
    return problems


def report(problems, summary):
    """Prints each problem and the summary; the exit status: 1 when there is a problem."""
    for problem in problems:
        print(problem)
    print(f"{summary}, {len(problems)} problems")
    return 1 if problems else 0


def main():
    if sys.argv[1:] == ["--front-door"]:  # its own ctest: "docs: the front door is short and indexed"
        return report(front_door_problems(), "README.md and docs/README.md checked")
    problems = []
    checked = 0
    links = 0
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
        if name.endswith(".md"):
            links += sum(len(LINK.findall(line)) for _, line in outside_code(text))
            problems += link_problems(name, text)
    return report(problems, f"{checked} paths and {links} links in {len(documents())} documents checked")


if __name__ == "__main__":
    sys.exit(main())
