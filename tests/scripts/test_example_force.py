#!/usr/bin/env python3
"""The summary force a C++ example prints is the la_N series of its result file: runs the example,
reads its line "peak contact force (la_N, output rows): X N" and compares X with the largest
la_N of links/<contact> in the file it wrote (to the 0.1 N it is printed with).

    test_example_force.py EXAMPLE CONTACT OUTPUT.h5 [ARGS...]
"""
import re
import subprocess
import sys

import h5py
import numpy as np

exe, contact, h5, args = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
out = subprocess.run([exe, h5] + args, capture_output=True, text=True)
sys.stdout.write(out.stdout)
assert out.returncode == 0, f"{exe} exit {out.returncode}:\n{out.stderr}"
m = re.search(r"peak contact force \(la_N, output rows\): ([0-9.eE+-]+) N", out.stdout)
assert m, "no 'peak contact force' line in the output"
printed = float(m.group(1))
with h5py.File(h5, "r") as f:
    d = f[f"links/{contact}/data"]
    labels = [s.decode() if isinstance(s, bytes) else str(s) for s in d.attrs["Column Label"]]
    col = next(i for i, s in enumerate(labels) if s.startswith("la_N"))
    la_N = np.asarray(d[:, col])
peak = float(la_N.max())
print(f"printed {printed} N, file max la_N {peak:.3f} N over {la_N.size} rows")
assert peak > 1.0, "the example has no contact force at all"
assert abs(printed - peak) <= 0.051, f"printed {printed} N, file max {peak} N"
