#!/usr/bin/env python3
"""Every config key is listed once: no key twice in one table of keys.

The tables of keys are those of the documents (check_links.py's) whose first header cell is "key"
(one row per key or per few keys: docs/configuration.md's, docs/control-panel.md's, ...) and
any "| table | keys |" summary (one row per table, its keys in the second cell).
Two sections may each have a key of the same name (`start_x`, `seed`): each has its own table
or row. What is in parentheses (values, notes, links) is not a key.
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_links import ROOT, documents  # noqa: E402  the same documents
import config_keys  # noqa: E402

CODE = re.compile(r"`([^`]+)`")


def tables(text):
    """Each table as a list of rows, each a list of cells (the header first, the rule left out)."""
    table = []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
            if not all(re.fullmatch(r":?-+:?", cell) for cell in cells):
                table.append(cells)
        elif table:
            yield table
            table = []


def keys(cell):
    while True:  # the innermost parentheses first, until none are left
        stripped = re.sub(r"\([^()]*\)", "", cell)
        if stripped == cell:
            return CODE.findall(cell)
        cell = stripped


def problems(name, text):
    found = []
    for table in tables(text):
        header = [cell.lower() for cell in table[0]]
        if header[0] == "key":
            groups = [("the table under '| " + " | ".join(table[0]) + " |'", [k for row in table[1:] for k in keys(row[0])])]
        elif header[:2] == ["table", "keys"]:
            groups = [(f"the row of {row[0]}", keys(row[1])) for row in table[1:] if len(row) > 1]
        else:
            continue
        for where, listed in groups:
            twice = sorted({k for k in listed if listed.count(k) > 1})
            if twice:
                found.append(f"{name}: {where} lists {', '.join('`' + k + '`' for k in twice)} more than once; "
                             "keep one row per key (a key two sections share goes in each section's own table)")
    return found


def main():
    names = [name for name in documents() if name.endswith(".md")]
    found = []
    for name in names:
        with open(os.path.join(ROOT, name), encoding="utf-8") as file:
            found += problems(name, file.read())
    found += config_keys.problems(names)  # every key the code reads has its one home, docs/configuration.md
    for problem in found:
        print(problem)
    print(f"{len(names)} documents, {'every key once, in its home' if not found else f'{len(found)} problems'}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
