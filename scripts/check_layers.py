#!/usr/bin/env python3
"""Checks the layer order of docs/decisions/0008-layers.md on the source tree: every quoted
#include of a library, app or example file names a header of its own folder or of a lower layer,
and the private headers are included only where they belong.

    scripts/check_layers.py [ROOT]      exit 0: clean; 1: violations, one line each
                                        (file:line: the include, its layer and the file's)
"""
import os
import re
import sys

# folder -> layer; a file belongs to the longest folder that prefixes its path. Folders of one
# layer do not include each other (the kernels are independent).
LAYERS = {
    "base": 0,
    "contacts": 1, "controller": 1, "rotor": 1,
    "engine": 2,
    "elements": 3,
    "rotor/model": 4,
    "app": 5,
    "examples": 6, "python": 6,
}
# Headers that only their own folder includes (not installed); tests/ may include them too.
PRIVATE = {
    "engine/stages.h": "engine",
    "app/scenario_yaml.h": "app",
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCES = (".h", ".cpp", ".h.in")


def folder_of(path):
    """The folder of LAYERS that owns `path` (relative, '/'-separated), or None."""
    best = None
    for folder in LAYERS:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def check(root):
    problems = []
    for top in sorted(LAYERS):
        if "/" in top:
            continue
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames.sort()
            for name in sorted(filenames):
                if not name.endswith(SOURCES):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, name), root).replace(os.sep, "/")
                own = folder_of(rel)
                with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        header = m.group(1)
                        target = folder_of(header)
                        if target is None:
                            continue  # a header beside the file or outside the layered folders
                        where = f"{rel}:{lineno}: #include \"{header}\""
                        if header in PRIVATE and PRIVATE[header] != own:
                            problems.append(f"{where}: a private header of {PRIVATE[header]}/, "
                                            f"included from {own}/")
                        elif target != own and LAYERS[target] >= LAYERS[own]:
                            problems.append(f"{where}: {target}/ is layer {LAYERS[target]}, "
                                            f"not below {own}/ (layer {LAYERS[own]})")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    problems = check(os.path.abspath(root))
    for p in problems:
        print(p)
    if problems:
        print(f"check_layers: {len(problems)} include(s) against the layer order "
              "(docs/decisions/0008-layers.md)", file=sys.stderr)
        return 1
    print("check_layers: every include follows the layer order")
    return 0


if __name__ == "__main__":
    sys.exit(main())
