#!/usr/bin/python3
"""Tests of controller/tools/tracking_circle (the tracking runs of [T 2.6.1] to HDF5) and of
scripts/plot.py --what tracking (CTest scripts_tracking).

    /usr/bin/python3 test_tracking.py TRACKING_CIRCLE SCRIPTS_DIR OUT

Runs the tool short (to 0.2 s, statistics over the last 0.1 s = 5 periods of the 50 Hz circle)
into OUT, then checks with h5py + numpy, independently of plot.py's readers:
  - each of the four files has a row per controller sample (T_c = 2e-4 s) from 0 to t_end, the
    ring target of the controller is the circle of 0.4 mm at 50 Hz, e60 / e61 are the targets
    x60_d / x61_d minus the measured actuator coordinates (observers/sensors), the actuator
    forces are F = k_i,lin i (links/actuators against controllers/cascade), and the
    disturbance (links/ring load) is there with 50 N exactly in the *_disturbed files;
  - the rms and peak errors per actuator and the peak forces computed from the file equal the
    numbers the program prints (its `[tracking-exact]` lines, to 1e-12), sample count included;
  - the physics of [T Figs. 2.13, 2.17], as the Catch2 test checks it: FL's rms errors of the
    two actuators are nearly equal (ratio within 1 +- 0.5), the PID's on actuator 61 is more
    than twice its error on 60, and FL's largest below half the PID's smallest;
  - plot.py --what tracking draws a PNG of the asked size and prints, from the files, the same
    `[tracking]` lines as the program;
  - errors exit 1 and name the quantity (the tool's --window) or the file and group (plot.py).
Exit status 0 when every check passes, 1 otherwise. A missing python3-h5py, python3-matplotlib
or python3-numpy is a FAILURE (install them with scripts/setup), not a skip.
"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check, check_png  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402

if len(sys.argv) != 4:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
tool, scripts, out = sys.argv[1:]
os.makedirs(out, exist_ok=True)

T_END, WINDOW, T_C = 0.2, 0.1, 2e-4
R, F_HZ, F_DIST = 0.4e-3, 50.0, 50.0
FILES = ("fl.h5", "pid.h5", "fl_disturbed.h5", "pid_disturbed.h5")
NAMES = ("FL, no disturbance", "PID, no disturbance", "FL, 50 N rotating disturbance",
         "PID, 50 N rotating disturbance")


def close(a, b, tol=1e-12):
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


def table(f, group):
    d = f[group + "/data"]
    labels = [x.decode() if isinstance(x, bytes) else str(x) for x in d.attrs["Column Label"]]
    return {lab.split(" [")[0]: d[:, i] for i, lab in enumerate(labels)}


# 1. the program, short
rc, so, se = h.run([tool, "-o", out, "--t-end", T_END, "--window", WINDOW])
if not check(rc == 0, "tracking_circle exits 0 (%s)" % se.strip()):
    sys.exit(h.finish())
printed = [ln for ln in so.splitlines() if ln.startswith("[tracking] ")]
exact = {}
for ln in so.splitlines():
    if ln.startswith("[tracking-exact] "):
        parts = ln.split()
        exact[parts[1]] = [float(x) for x in parts[2:8]] + [int(parts[8])]
check(len(printed) == 4 and [ln[11:45].strip() for ln in printed] == list(NAMES),
      "the program prints the test's four [tracking] lines in order (%s)" % printed)
check(sorted(exact) == sorted(FILES), "a [tracking-exact] line per file (%s)" % sorted(exact))

# 2. the files against the printed numbers and against the physics
stats = {}
for name in FILES:
    path = os.path.join(out, name)
    if not check(os.path.isfile(path), "%s exists" % path):
        continue
    with h5py.File(path, "r") as f:
        c = table(f, "controllers/cascade")
        sen = table(f, "observers/sensors")
        act = table(f, "links/actuators")
        disturbed = "links/ring load" in f
        dist = table(f, "links/ring load") if disturbed else None
        desc = f.attrs.get("rubsim model", b"")
        desc = desc.decode() if isinstance(desc, bytes) else str(desc)
    t = c["time"]
    rows = int(round(T_END / T_C)) + 1
    check(len(t) == rows and np.allclose(t, T_C * np.arange(rows), atol=1e-12, rtol=0),
          "%s: a row per sample, t = k T_c from 0 to %g s (%d rows, expected %d)"
          % (name, T_END, len(t), rows))
    check(np.array_equal(sen["time"], t) and np.array_equal(act["time"], t),
          "%s: sensors and actuators have the controller's rows" % name)
    s = t > 0.0  # the row at t = 0 precedes the first sample
    radius = np.hypot(c["r_a,d y"][s], c["r_a,d z"][s])
    phase = np.arctan2(c["r_a,d z"][s], c["r_a,d y"][s])
    check(np.allclose(radius, R, rtol=1e-12, atol=0)
          and np.allclose(np.cos(phase), np.cos(2 * np.pi * F_HZ * t[s]), atol=1e-9),
          "%s: ring target r_a,d is the circle of 0.4 mm at 50 Hz" % name)
    e_from_x = np.column_stack((c["x60_d"] - sen["x60"], c["x61_d"] - sen["x61"]))[s]
    e = np.column_stack((c["e60"], c["e61"]))[s]
    check(np.allclose(e, e_from_x, rtol=0, atol=1e-15),
          "%s: e = x_d - x (controllers/cascade against observers/sensors), max diff %.3g m"
          % (name, np.max(np.abs(e - e_from_x))))
    i = np.column_stack((c["i60"], c["i61"]))[s]
    F = np.column_stack((act["F60"], act["F61"]))[s]
    k_i = F[np.abs(i) > 1e-3] / i[np.abs(i) > 1e-3]
    check(k_i.size > 0 and np.allclose(k_i, k_i.flat[0], rtol=1e-12),
          "%s: F = k_i,lin i, one k_i,lin (%.6g N/A)" % (name, k_i.flat[0] if k_i.size else 0))
    want = name.endswith("_disturbed.h5")
    ok = disturbed == want
    if ok and want:
        amp = np.hypot(dist["F_y"], dist["F_z"])
        ok = np.allclose(amp, F_DIST, rtol=1e-12)
    check(ok, "%s: %s" % (name, "the 50 N rotating disturbance" if want else "no disturbance"))
    check("statistics window [s]: %g" % WINDOW in desc and "tracking:" in desc,
          "%s: the run's description is stored (rubsim model)" % name)
    # (TR3) of tests/controller/tracking.h
    w = (t >= T_END - WINDOW - 1e-12) & s
    ew, Fw = e[w[s]], F[w[s]]
    got = list(np.sqrt(np.mean(ew ** 2, axis=0))) + list(np.max(np.abs(ew), axis=0)) \
        + list(np.max(np.abs(Fw), axis=0)) + [int(w.sum())]
    stats[name] = got
    if name in exact:
        p = exact[name]
        same = all(close(a, b) for a, b in zip(got[:6], p[:6])) and got[6] == p[6]
        check(same, "%s: rms, peak error and peak force from the file equal the printed ones "
                    "(file %s, printed %s)" % (name, got, p))

if all(n in stats for n in FILES):
    fl, pid = stats["fl.h5"], stats["pid.h5"]
    check(0.5 <= fl[0] / fl[1] <= 1.5,
          "FL: rms errors nearly equal on both actuators (e60 / e61 = %.3f) [T Fig. 2.17]"
          % (fl[0] / fl[1]))
    check(pid[1] > 2.0 * pid[0],
          "PID: rms error on 61 more than twice that on 60 (%.1f um against %.1f um) [T Fig. 2.13]"
          % (1e6 * pid[1], 1e6 * pid[0]))
    check(max(fl[:2]) < 0.5 * min(pid[:2]),
          "FL's largest rms error below half the PID's smallest (%.1f um, %.1f um)"
          % (1e6 * max(fl[:2]), 1e6 * min(pid[:2])))
    fl_d, pid_d = stats["fl_disturbed.h5"], stats["pid_disturbed.h5"]
    check(fl_d[1] < pid_d[1] and pid_d[1] > pid_d[0],
          "with the disturbance: FL better than the PID on 61, the PID worse on 61 than on 60")

# 3. plot.py --what tracking: the figure and the same lines, read from the files
png = os.path.join(out, "tracking.png")
if os.path.exists(png):
    os.remove(png)
f = [os.path.join(out, n) for n in FILES]
rc, so, se = h.run([h.PYTHON, os.path.join(scripts, "plot.py"), f[0], "--what", "tracking",
                    "--overlay", f[1], "--disturbed", f[2] + "," + f[3], "--labels", "FL,PID",
                    "--size", "1600,800", "--colors", "32", "-o", png])
if check(rc == 0, "plot.py --what tracking exits 0 (%s)" % se.strip()):
    check_png(png, (1600, 800), "tracking")
    plotted = [ln for ln in so.splitlines() if ln.startswith("[tracking] ")]
    check(sorted(plotted) == sorted(printed),
          "plot.py prints the program's [tracking] lines from the files (%s)" % plotted)
# the window from the files' description, one row only
png1 = os.path.join(out, "tracking_one.png")
rc, so, se = h.run([h.PYTHON, os.path.join(scripts, "plot.py"), f[0], "--what", "tracking",
                    "--overlay", f[1], "--labels", "FL,PID", "-o", png1])
if check(rc == 0, "plot.py --what tracking, one row, exits 0 (%s)" % se.strip()):
    check_png(png1, (1000, 700), "tracking, one row")
    check(sorted(ln for ln in so.splitlines() if ln.startswith("[tracking] "))
          == sorted(printed[:2]), "one row: the window is the run's own (0.1 s)")

# 4. errors
rc, so, se = h.run([tool, "-o", out, "--t-end", 0.1, "--window", 0.1])
check(rc == 1 and "--window" in se, "tool: a window reaching t = 0 exits 1 naming --window (%s)"
      % se.strip())
empty = os.path.join(out, "empty.h5")
with h5py.File(empty, "w") as fh:
    fh.create_group("links")
rc, so, se = h.run([h.PYTHON, os.path.join(scripts, "plot.py"), empty, "--what", "tracking",
                    "-o", os.path.join(out, "x.png")])
check(rc == 1 and empty in se and re.search(r"controllers/cascade", se) is not None,
      "plot.py --what tracking on a file without a controller: exit 1 naming file and group (%s)"
      % se.strip())
rc, so, se = h.run([h.PYTHON, os.path.join(scripts, "plot.py"), f[0], "--what", "tracking,orbit",
                    "-o", os.path.join(out, "x.png")])
check(rc == 1 and "alone" in se, "tracking with another figure: exit 1 (%s)" % se.strip())

sys.exit(h.finish())
