#!/usr/bin/python3
"""Tests of scripts/plot.py and scripts/compare.py on real rubsim result files (CTest).

    /usr/bin/python3 test_plots.py SCRIPTS_DIR A.h5 B.h5 OUT_DIR

A.h5 and B.h5 are two runs of examples/disk_in_ring.yaml (contact `rub`). Checks: every --what
gives a PNG of the expected pixel size (read from the PNG header), an overlay works, errors exit
1 and name the file and group, and compare.py's numbers equal those computed here with
h5py + numpy. Exit status 0 when every check passes, 1 otherwise. A missing python3-h5py,
python3-matplotlib or python3-numpy is a FAILURE (install them with scripts/setup), not a skip.
"""
import json
import os
import re
import struct
import subprocess
import sys

missing = []
for module, package in (("numpy", "python3-numpy"), ("h5py", "python3-h5py"),
                        ("matplotlib", "python3-matplotlib")):
    try:
        __import__(module)
    except ImportError as e:
        missing.append("%s (Debian package %s): %s" % (module, package, e))
if missing:
    print("FAIL: %s cannot import %s. Install them with scripts/setup."
          % (sys.executable, "; ".join(missing)), file=sys.stderr)
    sys.exit(1)

import h5py  # noqa: E402
import numpy as np  # noqa: E402

PYTHON = "/usr/bin/python3"
WHATS = ("orbit", "force", "deflection", "phase", "ring", "energy", "solver")
LA_N = "la_N (average force La_N/dt) [N]"

failures = []


def check(cond, what):
    print("%s: %s" % ("ok  " if cond else "FAIL", what))
    if not cond:
        failures.append(what)
    return cond


def png_size(path):
    """(width, height) from the PNG signature and IHDR chunk."""
    with open(path, "rb") as fh:
        head = fh.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def run(script, *args):
    p = subprocess.run([PYTHON, os.path.join(scripts, script)] + [str(x) for x in args],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    return p.returncode, p.stdout, p.stderr


def check_png(path, size, what):
    ok = check(os.path.isfile(path) and os.path.getsize(path) > 0, "%s: %s exists, non-empty"
               % (what, path))
    if ok:
        got = png_size(path)
        check(got == size, "%s: PNG is %s pixels (expected %s)" % (what, got, size))


def independent(path, t_split):
    """The compare.py numbers, computed here from the file with h5py + numpy."""
    with h5py.File(path, "r") as f:
        d = f["links/rub/data"]
        labels = [x.decode() if isinstance(x, bytes) else str(x) for x in d.attrs["Column Label"]]
        data = d[()]
        model = f.attrs["rubsim model"]
        model = model.decode() if isinstance(model, bytes) else str(model)
    r1 = float(re.search(r"radius1:\s*([0-9.eE+-]+)", model).group(1))
    r2 = float(re.search(r"radius2:\s*([0-9.eE+-]+)", model).group(1))
    t = data[:, labels.index("time")]
    la = data[:, labels.index(LA_N)]
    g = data[:, labels.index("g_N [m]")]
    active = data[:, labels.index("active [-]")]
    out = {}
    for name, m in (("all", np.ones_like(t, dtype=bool)), ("before", t < t_split),
                    ("after", t >= t_split)):
        out[name] = {"peak_force_N": la[m].max(), "mean_force_N": la[m].mean(),
                     "peak_deflection_m": ((r2 - r1) - g[m]).max(),
                     "contact_fraction": np.count_nonzero(active[m] > 0.5) / m.sum(),
                     "rows": int(m.sum())}
    return out


def close(a, b):
    return a is not None and abs(a - b) <= 1e-12 * max(1.0, abs(b))


if len(sys.argv) != 5:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
scripts, file_a, file_b, out = sys.argv[1:]
os.makedirs(out, exist_ok=True)

# 1. every figure, default size 1000 x 700
for what in WHATS:
    png = os.path.join(out, "ring_%s.png" % what)
    if os.path.exists(png):
        os.remove(png)
    rc, so, se = run("plot.py", file_a, "--what", what, "--contact", "rub", "-o", png)
    if check(rc == 0, "plot.py --what %s exits 0 (%s)" % (what, se.strip())):
        check_png(png, (1000, 700), what)

# 2. overlay of two runs, a chosen size, explicit body columns by label
png = os.path.join(out, "ring_force_overlay.png")
rc, so, se = run("plot.py", file_a, "--what", "force", "--overlay", file_b,
                 "--labels", "dt 1e-4,dt 5e-5", "--size", "800,500", "-o", png)
if check(rc == 0, "plot.py force --overlay exits 0 (%s)" % se.strip()):
    check_png(png, (800, 500), "overlay")
png = os.path.join(out, "ring_orbit_columns.png")
rc, so, se = run("plot.py", file_a, "--what", "orbit", "--body", "disk", "--columns", "x,y [m]",
                 "--ring", "ring", "-o", png)
if check(rc == 0, "plot.py orbit --body disk --columns x,'y [m]' exits 0 (%s)" % se.strip()):
    check_png(png, (1000, 700), "orbit --columns")

# 3. clear errors: exit 1, naming the file and the group / column
rc, so, se = run("plot.py", file_a, "--what", "force", "--contact", "nope",
                 "-o", os.path.join(out, "x.png"))
check(rc == 1 and file_a in se and "links/nope" in se,
      "missing contact: exit 1 naming file and group (rc %d: %s)" % (rc, se.strip()))
rc, so, se = run("plot.py", file_a, "--what", "orbit", "--body", "disk", "--columns", "x,nope",
                 "-o", os.path.join(out, "x.png"))
check(rc == 1 and file_a in se and "objects/disk" in se and "nope" in se,
      "missing column: exit 1 naming file, group and column (rc %d: %s)" % (rc, se.strip()))
rc, so, se = run("compare.py", file_a, os.path.join(out, "missing.h5"), "--contact", "rub")
check(rc == 1 and "missing.h5" in se, "compare.py missing file: exit 1 (rc %d: %s)"
      % (rc, se.strip()))

# 4. compare.py's numbers against an independent computation
t_split = 0.3
rc, so, se = run("compare.py", file_a, file_b, "--contact", "rub", "--t-split", t_split,
                 "--json")
if check(rc == 0, "compare.py --json exits 0 (%s)" % se.strip()):
    res = json.loads(so)
    for key, path in (("A", file_a), ("B", file_b)):
        ref = independent(path, t_split)
        for w, vals in ref.items():
            for name, v in vals.items():
                got = res[key]["windows"][w][name]
                check(close(got, v), "compare %s %s %s = %r (independent %r)"
                      % (key, w, name, got, v))
        check(close(res[key]["clearance_m"], 0.01), "compare %s clearance from the scenario"
              % key)
    ra, rb = independent(file_a, t_split), independent(file_b, t_split)
    for w in ("all", "before", "after"):
        for name in ("peak_force_N", "mean_force_N", "contact_fraction"):
            expect = 100.0 * (ra[w][name] - rb[w][name]) / ra[w][name]
            got = res["reduction_percent"][w][name]
            check(got is not None and abs(got - expect) <= 1e-9 * max(1.0, abs(expect)),
                  "reduction %s %s = %r %% (independent %r)" % (w, name, got, expect))
rc, so, se = run("compare.py", file_a, file_b, "--contact", "rub", "--t-split", t_split)
check(rc == 0 and "peak force" in so and "reduction B vs A" in so and "%.4g N"
      % independent(file_a, t_split)["all"]["peak_force_N"] in so,
      "compare.py prints the table with the peak force of A")
print(so)

if failures:
    print("%d check(s) FAILED" % len(failures), file=sys.stderr)
    sys.exit(1)
print("all checks passed")
