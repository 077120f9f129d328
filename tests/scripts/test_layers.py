#!/usr/bin/env python3
"""scripts/check_layers.py on the source tree (clean), and on scratch copies with a deliberate
violation each: an engine file including an element header (a higher layer), a kernel including
another kernel folder of its own layer, an element including the engine's private stages.h.

    test_layers.py SCRIPTS_DIR SOURCE_ROOT
"""
import os
import shutil
import subprocess
import sys
import tempfile

scripts, root = sys.argv[1], sys.argv[2]
checker = os.path.join(scripts, "check_layers.py")
FOLDERS = ["base", "contacts", "controller", "rotor", "engine", "elements", "app", "examples"]


def run(tree):
    p = subprocess.run([sys.executable, checker, tree], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


rc, out = run(root)
assert rc == 0, f"the source tree breaks the layer order:\n{out}"

cases = [
    ("engine/step.cpp", '#include "elements/elements.h"', "elements/ is layer 3, not below engine/"),
    ("contacts/prox.cpp", '#include "controller/pid.h"', "controller/ is layer 1, not below contacts/"),
    ("rotor/modal.cpp", '#include "rotor/model/drive.h"', "rotor/model/ is layer 4, not below rotor/"),
    ("elements/elements.cpp", '#include "engine/stages.h"', "a private header of engine/"),
]
for path, line, expected in cases:
    with tempfile.TemporaryDirectory() as tmp:
        for folder in FOLDERS:
            shutil.copytree(os.path.join(root, folder), os.path.join(tmp, folder))
        target = os.path.join(tmp, path)
        with open(target, encoding="utf-8") as f:
            text = f.read()
        with open(target, "w", encoding="utf-8") as f:
            f.write(line + "\n" + text)
        rc, out = run(tmp)
        assert rc == 1, f"{path} with {line}: checker exit {rc}, expected 1:\n{out}"
        assert f"{path}:1: {line}" in out and expected in out, f"{path}: message:\n{out}"
        print(f"refused as expected: {path}: {line}")
print("layers: the tree is clean and each violation is reported")
