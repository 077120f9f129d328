#!/usr/bin/python3
"""Test of `rubsim plot` and `rubsim compare` (app/script_commands.h; CTest app_script_commands).

    /usr/bin/python3 test_script_commands.py RUBSIM SCRIPTS_DIR RUB_U.h5 RUB_C.h5 MODAL.h5 OUT

RUB_U.h5 and RUB_C.h5 are the short runs of examples/rig12_500rpm_uncontrolled.yaml and its
controlled twin, MODAL.h5 the output of `rubsim modal examples/rig12.yaml` (tests/scripts). Checks:
  - `rubsim plot` writes the same PNG, byte for byte, as scripts/plot.py with the same arguments
    (every --what, an overlay, the Campbell diagram) and `rubsim compare` prints the same table
    and JSON as scripts/compare.py;
  - the arguments reach the script unchanged (`--help` is the script's, an error of the script
    keeps its message and exit code 1);
  - a missing interpreter (RUBSIM_PYTHON=/nonexistent) and an interpreter without the modules
    (python3 -S: no dist-packages) are reported with exit code 1 and a message naming what to
    install.
Exit status 0 when every check passes. A missing python3-h5py, python3-matplotlib or
python3-numpy is a FAILURE (scripts/setup).
"""
import os
import stat
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check, check_png  # noqa: E402

h.require_modules()

if len(sys.argv) != 7:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
rubsim, scripts, rub_u, rub_c, modal, out = sys.argv[1:]
os.makedirs(out, exist_ok=True)


def script(name, *args):
    return h.run([h.PYTHON, os.path.join(scripts, name)] + list(args))


def same_png(name, *args):
    """`rubsim plot ARGS -o A.png` and `plot.py ARGS -o B.png`: exit 0, equal bytes."""
    a, b = os.path.join(out, name + "_rubsim.png"), os.path.join(out, name + "_script.png")
    for p in (a, b):
        if os.path.exists(p):
            os.remove(p)
    rc1, so1, se1 = h.run([rubsim, "plot"] + list(args) + ["-o", a])
    rc2, so2, se2 = script("plot.py", *(list(args) + ["-o", b]))
    if check(rc1 == 0 and rc2 == 0, "%s: rubsim plot and plot.py exit 0 (%s %s)"
             % (name, se1.strip(), se2.strip())):
        check_png(a, h.png_size(b) or (0, 0), name + " (rubsim plot)")
        with open(a, "rb") as fa, open(b, "rb") as fb:
            check(fa.read() == fb.read(), "%s: the PNGs are the same bytes" % name)


for what in ("orbit", "force", "deflection", "phase", "ring", "rubstate"):
    same_png("plot_" + what, rub_u, "--what", what, "--size", "640,480")
same_png("plot_overlay", rub_u, "--what", "force,deflection", "--overlay", rub_c, "--labels",
         "uncontrolled,controlled", "--size", "900,400", "--colors", "32")
same_png("plot_campbell", modal, "--what", "campbell", "--size", "640,480")

# compare: the same text and JSON
for extra in ([], ["--json"], ["--t-load", "1.0"]):
    rc1, so1, se1 = h.run([rubsim, "compare", rub_u, rub_c] + extra)
    rc2, so2, se2 = script("compare.py", rub_u, rub_c, *extra)
    check(rc1 == 0 and rc2 == 0 and so1 == so2 and so1.strip() != "",
          "rubsim compare %s prints what compare.py prints (rc %d/%d, %s)"
          % (" ".join(extra), rc1, rc2, se1.strip()))

# the arguments pass through: the script's help, the script's errors and exit codes
rc, so, se = h.run([rubsim, "plot", "--help"])
check(rc == 0 and "usage: plot.py" in so and "--what" in so,
      "rubsim plot --help is plot.py's help (rc %d)" % rc)
rc, so, se = h.run([rubsim, "compare", "--help"])
check(rc == 0 and "usage: compare.py" in so, "rubsim compare --help is compare.py's (rc %d)" % rc)
missing = os.path.join(out, "nothere.h5")
rc, so, se = h.run([rubsim, "plot", missing, "--what", "force", "-o", os.path.join(out, "x.png")])
check(rc == 1 and "plot.py: error: %s: no such file" % missing in se,
      "rubsim plot of a missing file: exit 1 with plot.py's message (rc %d: %s)" % (rc, se.strip()))
rc, so, se = h.run([rubsim, "compare", rub_u, missing])
check(rc == 1 and "compare.py: error" in se and "nothere.h5" in se,
      "rubsim compare of a missing file: exit 1 with compare.py's message (rc %d: %s)"
      % (rc, se.strip()))
rc, so, se = h.run([rubsim, "plot", rub_u, "--what", "nope", "-o", os.path.join(out, "x.png")])
check(rc == 2 and "unknown figure nope" in se,
      "rubsim plot --what nope: argparse's exit 2 and message (rc %d: %s)" % (rc, se.strip()))

# a missing interpreter, an interpreter without the modules
rc, so, se = h.run([rubsim, "plot", rub_u, "--what", "force", "-o", os.path.join(out, "x.png")],
                   env={"RUBSIM_PYTHON": "/nonexistent/python3"})
check(rc == 1 and "rubsim: error:" in se and "/nonexistent/python3" in se and "python3-h5py" in se,
      "missing interpreter: exit 1 naming it and the packages (rc %d: %s)" % (rc, se.strip()))
bare = os.path.join(out, "python3-without-modules")
with open(bare, "w") as fh:
    fh.write("#!/bin/sh\nexec %s -S \"$@\"\n" % h.PYTHON)  # -S: no site, no dist-packages
os.chmod(bare, os.stat(bare).st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)
for sub, args in (("plot", [rub_u, "--what", "force", "-o", os.path.join(out, "x.png")]),
                  ("compare", [rub_u, rub_c])):
    rc, so, se = h.run([rubsim, sub] + args, env={"RUBSIM_PYTHON": bare})
    check(rc == 1 and "module" in se and "missing" in se and "python3-" in se
          and "Traceback" not in se,
          "rubsim %s without the modules: exit 1, a message naming the package (rc %d: %s)"
          % (sub, rc, se.strip()))

sys.exit(h.finish())
