#!/usr/bin/env python3
"""Code blocks of the docs taken from compiled examples. A block in a Markdown page written as

    <!-- code: examples/custom_rotor.cpp#definition -->
    ```cpp
    ...
    ```

must equal the region between `// [doc:definition]` and `// [/doc]` of that file (indentation
removed; in a Python file `# [doc:definition]` and `# [/doc]`). Checks every such block of the given pages, or rewrites them with --write.

    scripts/doc_code.py [--write] PAGE.md...     exit 0: all equal (or written); 1: a block differs
"""
import os
import re
import sys
import textwrap

MARK = re.compile(r"^<!-- code: ([^#\s]+)#([\w-]+) -->$")
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def region(path, name):
    """The dedented lines between // [doc:name] (Python: # [doc:name]) and the next // [/doc]
    (# [/doc]) of the file."""
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        lines = f.read().split("\n")
    c = "#" if path.endswith(".py") else "//"
    start = [i for i, l in enumerate(lines) if l.strip() == f"{c} [doc:{name}]"]
    if len(start) != 1:
        raise SystemExit(f"doc_code: {path}: {len(start)} markers '{c} [doc:{name}]', need 1")
    end = next((i for i in range(start[0] + 1, len(lines)) if lines[i].strip() == f"{c} [/doc]"),
               None)
    if end is None:
        raise SystemExit(f"doc_code: {path}: '{c} [doc:{name}]' has no '{c} [/doc]'")
    return textwrap.dedent("\n".join(lines[start[0] + 1:end])).split("\n")


def process(page, write):
    with open(page, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out, bad, i = [], 0, 0
    while i < len(lines):
        out.append(lines[i])
        m = MARK.match(lines[i].strip())
        if not m:
            i += 1
            continue
        if i + 1 >= len(lines) or not lines[i + 1].startswith("```"):
            raise SystemExit(f"doc_code: {page}:{i + 1}: the marker is not followed by a code block")
        end = next((k for k in range(i + 2, len(lines)) if lines[k].startswith("```")), None)
        if end is None:
            raise SystemExit(f"doc_code: {page}:{i + 2}: unterminated code block")
        want = region(m.group(1), m.group(2))
        have = lines[i + 2:end]
        if have != want:
            bad += 1
            print(f"{page}:{i + 1}: the block differs from {m.group(1)} [doc:{m.group(2)}]"
                  + ("" if write else " (scripts/doc_code.py --write updates it)"))
        out.append(lines[i + 1])
        out.extend(want)
        out.append(lines[end])
        i = end + 1
    if write and bad:
        with open(page, "w", encoding="utf-8") as f:
            f.write("\n".join(out))
    return bad


def main():
    args = sys.argv[1:]
    write = "--write" in args
    pages = [a for a in args if a != "--write"]
    if not pages:
        raise SystemExit(__doc__)
    bad = sum(process(p, write) for p in pages)
    if bad and not write:
        return 1
    print(f"doc_code: {'updated' if write and bad else 'checked'} {', '.join(pages)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
