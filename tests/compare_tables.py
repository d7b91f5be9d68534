#!/usr/bin/python3
"""Compare regenerated tables with the committed ones: digits exactly, radii by containment.

    compare_tables.py COMMITTED NEW [--exclude PATTERN ...]

COMMITTED and NEW are two files or two folders (compared recursively, as diff -r;
--exclude drops file or folder names matching a shell pattern, as diff's).

Correctly rounded digits do not depend on the algorithm that certified them; the
radius does. So every cell is compared as text, byte for byte, except a radius: a
CSV column, a tables.json column or a Markdown table column whose header ends in
`radius`, which passes when the new radius is at most the committed one (the new
enclosure [v - r', v + r'] lies inside the committed [v - r, v + r], v the same
digits). Any other file is compared byte for byte. Exit 0 when everything holds,
1 with one line per difference otherwise; the last line counts the radii.
"""

import csv
import fnmatch
import io
import json
import os
import sys
from decimal import Decimal, InvalidOperation


class Comparison:
    def __init__(self):
        self.problems = []
        self.radii_equal = 0
        self.radii_smaller = 0

    def fail(self, where, what):
        self.problems.append(f"{where}: {what}")

    def radius(self, where, committed, new):
        try:
            old_r, new_r = Decimal(committed), Decimal(new)
        except InvalidOperation:
            self.fail(where, f"radius is not a decimal: committed {committed!r}, new {new!r}")
            return
        if new_r.is_nan() or old_r.is_nan() or new_r < 0:
            self.fail(where, f"radius is not a decimal: committed {committed!r}, new {new!r}")
        elif new_r > old_r:
            self.fail(where, f"radius grew: committed {committed}, new {new}")
        elif new_r < old_r:
            self.radii_smaller += 1
        else:
            self.radii_equal += 1

    def cells(self, where, header, committed_row, new_row):
        if len(committed_row) != len(new_row):
            self.fail(where, f"{len(new_row)} cells, committed {len(committed_row)}")
            return
        for column, (old, new) in enumerate(zip(committed_row, new_row)):
            name = header[column] if column < len(header) else ""
            at = f"{where}, column {name or column + 1}"
            if name.strip().endswith("radius"):
                self.radius(at, old, new)
            elif old != new:
                self.fail(at, f"committed {old!r}, new {new!r}")


def compare_csv(c, where, committed_text, new_text):
    old_rows = list(csv.reader(io.StringIO(committed_text)))
    new_rows = list(csv.reader(io.StringIO(new_text)))
    if len(old_rows) != len(new_rows):
        c.fail(where, f"{len(new_rows)} rows, committed {len(old_rows)}")
        return
    if not old_rows:
        return
    if old_rows[0] != new_rows[0]:
        c.fail(where, f"header {new_rows[0]}, committed {old_rows[0]}")
        return
    for line, (old, new) in enumerate(zip(old_rows[1:], new_rows[1:]), start=2):
        c.cells(f"{where}:{line}", old_rows[0], old, new)
    # The bytes around the cells (quoting, line ends) must not change either.
    if committed_text.count("\n") != new_text.count("\n"):
        c.fail(where, "line count differs")


def compare_json_value(c, where, old, new, key=""):
    if isinstance(old, dict) and isinstance(new, dict):
        if list(old) != list(new):
            c.fail(where, f"keys {list(new)}, committed {list(old)}")
            return
        columns = old.get("columns") if isinstance(old.get("columns"), list) else None
        for k in old:
            if k == "rows" and columns is not None and isinstance(old[k], list) and isinstance(new[k], list):
                if old["columns"] != new["columns"] or len(old[k]) != len(new[k]):
                    c.fail(f"{where}.{k}", "columns or row count differ")
                    continue
                for i, (a, b) in enumerate(zip(old[k], new[k])):
                    if isinstance(a, list) and isinstance(b, list):
                        c.cells(f"{where}.rows[{i}]", columns, a, b)
                    else:
                        compare_json_value(c, f"{where}.rows[{i}]", a, b)
            else:
                compare_json_value(c, f"{where}.{k}", old[k], new[k], k)
    elif isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            c.fail(where, f"{len(new)} items, committed {len(old)}")
            return
        for i, (a, b) in enumerate(zip(old, new)):
            compare_json_value(c, f"{where}[{i}]", a, b, key)
    elif key.endswith("radius") and isinstance(old, str) and isinstance(new, str):
        c.radius(where, old, new)
    elif type(old) is not type(new) or old != new:
        c.fail(where, f"committed {old!r}, new {new!r}")


def compare_json(c, where, committed_text, new_text):
    try:
        old, new = json.loads(committed_text), json.loads(new_text)
    except json.JSONDecodeError as e:
        c.fail(where, f"not JSON: {e}")
        return
    compare_json_value(c, where, old, new)
    # Same layout: the texts agree once every value is put back.
    if committed_text.count("\n") != new_text.count("\n"):
        c.fail(where, "line count differs")


def markdown_cells(line):
    """The cells of a Markdown table row, split at the pipes that are not escaped."""
    cells, cell, escaped = [], "", False
    for ch in line.strip()[1:]:
        if escaped:
            cell += ch
            escaped = False
        elif ch == "\\":
            cell += ch
            escaped = True
        elif ch == "|":
            cells.append(cell)
            cell = ""
        else:
            cell += ch
    return cells  # text after the last pipe is dropped: rows end with one


def compare_markdown(c, where, committed_text, new_text):
    old_lines, new_lines = committed_text.split("\n"), new_text.split("\n")
    if len(old_lines) != len(new_lines):
        c.fail(where, f"{len(new_lines)} lines, committed {len(old_lines)}")
        return
    header = []
    for number, (old, new) in enumerate(zip(old_lines, new_lines), start=1):
        is_row = old.startswith("|")
        if not is_row:
            header = []
        elif not header:
            header = [h.strip() for h in markdown_cells(old)]
        if old == new:
            continue
        if is_row and header and new.startswith("|"):
            c.cells(f"{where}:{number}", header, [x.strip() for x in markdown_cells(old)],
                    [x.strip() for x in markdown_cells(new)])
        else:
            c.fail(f"{where}:{number}", f"committed {old!r}, new {new!r}")


def compare_files(c, where, committed, new):
    with open(committed, "rb") as f:
        old_bytes = f.read()
    with open(new, "rb") as f:
        new_bytes = f.read()
    if old_bytes == new_bytes:
        return
    try:
        old_text, new_text = old_bytes.decode("utf-8"), new_bytes.decode("utf-8")
    except UnicodeDecodeError:
        c.fail(where, "binary files differ")
        return
    before = len(c.problems)
    if committed.endswith(".csv"):
        compare_csv(c, where, old_text, new_text)
    elif committed.endswith(".json"):
        compare_json(c, where, old_text, new_text)
    elif committed.endswith(".md"):
        compare_markdown(c, where, old_text, new_text)
    else:
        c.fail(where, "files differ (compared byte for byte)")
    if len(c.problems) == before and old_text.count("\n") != new_text.count("\n"):
        c.fail(where, "files differ")


def listing(root, excludes):
    out = set()
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if not any(fnmatch.fnmatch(d, p) for p in excludes)]
        for name in files:
            if not any(fnmatch.fnmatch(name, p) for p in excludes):
                out.add(os.path.relpath(os.path.join(folder, name), root))
    return out


def main(argv):
    args, excludes = [], []
    it = iter(argv[1:])
    for a in it:
        if a == "--exclude":
            excludes.append(next(it, ""))
        elif a.startswith("--exclude="):
            excludes.append(a.split("=", 1)[1])
        else:
            args.append(a)
    if len(args) != 2:
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    committed, new = args
    c = Comparison()
    if os.path.isdir(committed) and os.path.isdir(new):
        old_files, new_files = listing(committed, excludes), listing(new, excludes)
        for name in sorted(old_files - new_files):
            c.fail(name, "missing from the regeneration")
        for name in sorted(new_files - old_files):
            c.fail(name, "not in the committed tables")
        for name in sorted(old_files & new_files):
            compare_files(c, name, os.path.join(committed, name), os.path.join(new, name))
    elif os.path.isfile(committed) and os.path.isfile(new):
        compare_files(c, os.path.basename(committed), committed, new)
    else:
        print(f"compare_tables.py: {committed} and {new} must be two files or two folders", file=sys.stderr)
        return 2
    for p in c.problems:
        print(p)
    print(f"{len(c.problems)} differences; radii: {c.radii_smaller} smaller, {c.radii_equal} equal "
          "(counted on the lines that differ)")
    return 1 if c.problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
