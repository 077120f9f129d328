#!/usr/bin/python3
"""Test of scripts/plot_regime_map.py on a real sweep summary (CTest app_plot_regime_map).

    /usr/bin/python3 test_regime_map.py SCRIPTS_DIR SUMMARY.h5 OUT_DIR

SUMMARY.h5 is the summary of examples/studies/disk_in_ring.sweep.yaml (mu x e, 2 x 2 cases, the
single-valued t_end). Checks: the default map, --size, two files side by side with --labels,
--state dominant and --log-force give non-empty PNGs of the expected pixel size (read from the
PNG header); a missing file, an unknown parameter and a third varying parameter without --fix
exit 1 with a message naming the file or the parameter. Exit status 0 when every check passes.
A missing python3-h5py, python3-matplotlib or python3-numpy is a FAILURE (scripts/setup).
"""
import contextlib
import io
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check, check_png  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, sys.argv[1])
import plot_regime_map  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def run_process(*args):
    """The script as a program (once: the command line itself)."""
    return h.run([h.PYTHON, os.path.join(scripts, "plot_regime_map.py")] + list(args))


def run(*args):
    """The script's main() in this process (matplotlib imported once: fast)."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        try:
            rc = plot_regime_map.main([str(x) for x in args])
        except SystemExit as e:  # argparse errors
            rc = e.code
    plt.close("all")
    return rc, "", err.getvalue()


scripts, summary, out = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)

# The summary itself: one element per case, the states and codes.
with h5py.File(summary, "r") as f:
    g = f["summary"]
    check(list(g["case"][()]) == [0, 1, 2, 3], "summary lists cases 0..3 once, in order")
    check(len(g["final_state_code"][()]) == 4 and np.all(g["final_state_code"][()] >= 0),
          "summary has a rub state per case")
    check([x.decode() if isinstance(x, bytes) else x for x in f.attrs["parameters"]] ==
          ["mu", "e", "t_end"], "summary names the swept parameters")

rc, _, err = run_process(summary, "-o", os.path.join(out, "map.png"))
check(rc == 0, "default map (the program) exits 0 (%s)" % err.strip())
check_png(os.path.join(out, "map.png"), (1200, 500), "default map")

rc, _, err = run(summary, "--size", "900,400", "--state", "dominant", "--log-force",
                 "-o", os.path.join(out, "map_small.png"))
check(rc == 0, "--size/--state/--log-force exits 0 (%s)" % err.strip())
check_png(os.path.join(out, "map_small.png"), (900, 400), "--size 900,400")

rc, _, err = run(summary, summary, "--labels", "uncontrolled,controlled", "--size", "1200,900",
                 "--x", "e", "--y", "mu", "-o", os.path.join(out, "map_two.png"))
check(rc == 0, "two files side by side exit 0 (%s)" % err.strip())
check_png(os.path.join(out, "map_two.png"), (1200, 900), "two files")

rc, _, err = run(os.path.join(out, "nothere.h5"), "-o", os.path.join(out, "x.png"))
check(rc == 1 and "nothere.h5: no such file" in err, "missing file: exit 1 naming it (%s)" % err.strip())
rc, _, err = run(summary, "--x", "speed", "-o", os.path.join(out, "x.png"))
check(rc == 1 and "no swept parameter 'speed'" in err, "unknown parameter: exit 1 (%s)" % err.strip())

# A summary with three varying parameters needs --fix for the third.
three = os.path.join(out, "three.h5")
shutil.copy(summary, three)
with h5py.File(three, "r+") as f:
    t = f["summary/t_end"]
    t[...] = np.array([0.4, 0.5, 0.4, 0.5])
rc, _, err = run(three, "-o", os.path.join(out, "x.png"))
check(rc == 1 and "--fix t_end=VALUE" in err, "third varying parameter: exit 1 asking for --fix (%s)" % err.strip())
rc, _, err = run(three, "--fix", "t_end=0.4", "-o", os.path.join(out, "map_fixed.png"))
check(rc == 0, "--fix t_end=0.4 exits 0 (%s)" % err.strip())
check_png(os.path.join(out, "map_fixed.png"), (1200, 500), "--fix")

sys.exit(h.finish())
