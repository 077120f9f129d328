#!/usr/bin/python3
"""Tests of scripts/plot.py, scripts/compare.py and scripts/plot_campbell.py on real rubsim
result files (CTest scripts_plot_compare).

    /usr/bin/python3 test_plots.py SCRIPTS_DIR RING_A.h5 RING_B.h5 RUB_U.h5 RUB_C.h5 MODAL.h5 OUT

RING_A.h5 and RING_B.h5 are two runs of examples/disk_in_ring.yaml (contact `rub`, a planar disk
in a ring); RUB_U.h5 and RUB_C.h5 short runs (to 1.45 s, the load at 1.0 s) of
examples/rig12_500rpm_uncontrolled.yaml and its controlled twin (a rub scenario: an FE rotor, the
ring on its mount or on the active auxiliary bearing, the cascade controller); MODAL.h5 the output
of `rubsim modal examples/rig12.yaml` (with its CSV table next to it). Checks:
  - every --what gives a PNG of the expected pixel size (read from the PNG header) on both kinds
    of file, alone and with the other run overlaid, several in one figure, --relative,
    --versus speed, --t-range, --colors; campbell from the HDF5 file and the CSV table;
  - the rotor centre that plot.py finds for a rub scenario is the physical one: its world
    position minus observers/rotor_phase (relative to the ring) is the mounted ring's centre
    (objects/ring q[0], q[1]); on the controlled run it equals the rotor displacement sensors
    (observers/sensors, ideal: no noise, no latency);
  - errors exit 1 and name the file and the group or column;
  - compare.py's numbers equal those computed here with h5py + numpy, independently of
    plot.py's readers: the split time at the controller's first active row, peak and mean forces,
    peak deflections (from the sensors and the ring), contact fractions, the rub state per window
    and the reductions.
Exit status 0 when every check passes, 1 otherwise. A missing python3-h5py, python3-matplotlib or
python3-numpy is a FAILURE (install them with scripts/setup), not a skip.
"""
import contextlib
import io
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check, check_png  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402

LA_N = "la_N (average force over the output interval) [N]"
# disk_in_ring has no observers/rub_state: its disk's spin angle turns back (the run summary
# says "not classified"); rubstate is checked there as an error below.
WHATS_RING = ("orbit", "force", "deflection", "phase", "ring", "energy", "solver")
WHATS_RUB = ("orbit", "force", "deflection", "phase", "ring", "rubstate", "energy", "solver")
STATES = ["no contact", "partial rub", "synchronous full annular rub", "backward whirl",
          "unclassified"]

if len(sys.argv) != 8:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
scripts, ring_a, ring_b, rub_u, rub_c, modal, out = sys.argv[1:]
os.makedirs(out, exist_ok=True)


sys.path.insert(0, scripts)
import compare  # noqa: E402
import plot as plot_module  # noqa: E402
import plot_campbell  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
MAINS = {"plot.py": plot_module.main, "compare.py": compare.main,
         "plot_campbell.py": plot_campbell.main}


def run(script, *args):
    """The script's main() in this process (matplotlib imported once: fast), stdout and stderr
    captured; run_process() runs the program itself."""
    so, se = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(so), contextlib.redirect_stderr(se):
        try:
            rc = MAINS[script]([str(x) for x in args])
        except SystemExit as e:  # argparse errors
            rc = e.code
    plt.close("all")
    return rc, so.getvalue(), se.getvalue()


def run_process(script, *args):
    return h.run([h.PYTHON, os.path.join(scripts, script)] + list(args))


def plot(name, *args, size=(1000, 700), process=False):
    """plot.py with the arguments, to OUT/name.png; checks exit 0 and the PNG size."""
    png = os.path.join(out, name + ".png")
    if os.path.exists(png):
        os.remove(png)
    rc, so, se = (run_process if process else run)("plot.py", *(list(args) + ["-o", png]))
    if check(rc == 0, "plot.py %s exits 0 (%s)" % (" ".join(str(x) for x in args), se.strip())):
        check_png(png, size, name)
    return png


def table(f, group):
    d = f[group + "/data"]
    labels = [x.decode() if isinstance(x, bytes) else str(x) for x in d.attrs["Column Label"]]
    return labels, d[()]


def close(a, b, tol=1e-12):
    return a is not None and b is not None and abs(a - b) <= tol * max(1.0, abs(b))


# 1. every figure on the disk-in-ring files (default size 1000 x 700), an overlay, body columns
for what in WHATS_RING:
    plot("ring_" + what, ring_a, "--what", what, "--contact", "rub")
plot("ring_force_overlay", ring_a, "--what", "force", "--overlay", ring_b,
     "--labels", "dt 1e-4,dt 5e-5", "--size", "800,500", size=(800, 500))
plot("ring_orbit_columns", ring_a, "--what", "orbit", "--body", "disk", "--columns", "x,y [m]",
     "--ring", "ring")

# 2. every figure on the rub scenarios: alone, overlaid, and all in one figure
for what in WHATS_RUB:
    plot("rub_u_" + what, rub_u, "--what", what)
    plot("rub_overlay_" + what, rub_u, "--what", what, "--overlay", rub_c,
         "--labels", "uncontrolled,controlled", "--size", "900,600", size=(900, 600))
plot("rub_c_orbit_relative", rub_c, "--what", "orbit", "--relative", "--t-range", "1.0,1.2")
plot("rub_u_force_speed", rub_u, "--what", "force", "--versus", "speed")
plot("rub_u_orbit_program", rub_u, "--what", "orbit", process=True)
plot("rub_all", rub_u, "--what", "orbit,force,deflection,phase,rubstate,ring", "--overlay", rub_c,
     "--labels", "uncontrolled,controlled", "--title", "12 mm rig, 500 rpm", "--size",
     "1500,900", "--colors", "64", size=(1500, 900))
plot("rub_c_node", rub_c, "--what", "deflection", "--node", "15")

# 3. Campbell diagrams: plot.py --what campbell (HDF5, CSV, two files), plot_campbell.py
modal_csv = os.path.splitext(modal)[0] + ".csv"
plot("campbell_h5", modal, "--what", "campbell")
plot("campbell_csv", modal_csv, "--what", "campbell", "--size", "800,600", size=(800, 600))
plot("campbell_two", modal, "--what", "campbell", "--overlay", modal_csv, "--labels", "h5,csv")
prefix = os.path.join(out, "pc")
rc, so, se = run_process("plot_campbell.py", modal, "-o", prefix)
if check(rc == 0, "plot_campbell.py exits 0 (%s)" % se.strip()):
    check_png(prefix + "_campbell.png", (960, 720), "plot_campbell campbell")
    check_png(prefix + "_shapes.png", (960, 600), "plot_campbell shapes")
with h5py.File(modal, "r") as f:
    crit = list(f["modal/critical/data"][()][:, 1])
from_csv = plot_campbell.read_campbell(modal_csv)["critical"]
# The file's critical speeds are root-found on the tracks (rotor/modal.h), the CSV's crossings are
# linear between the grid speeds: they agree to the interpolation error (regression bound 1e-4
# relative; measured at most 2.5e-5, the 9623 rpm crossing of the rig12 example's grid).
check(len(from_csv) == len(crit) and all(abs(a - b) <= 1e-4 * b for a, b in zip(from_csv, crit)),
      "critical speeds from the CSV crossings %s = those of the HDF5 file %s to 1e-4"
      % (from_csv, crit))

# 4. the rotor centre found for the rub scenarios is the physical one
for path, ring in ((rub_u, "objects/ring"), (rub_c, None)):
    with h5py.File(path, "r") as f:
        o = plot_module.rotor_node_orbit(f)
        _, ph = table(f, "observers/rotor_phase")
        rel = ph[:, 1:3]
        check(np.array_equal(o.rel, rel), "%s: relative orbit is observers/rotor_phase x, y" % path)
        if ring:
            lab, rg = table(f, ring)
            err = np.max(np.abs(o.world - rel - rg[:, [lab.index("q[0] [-]"),
                                                      lab.index("q[1] [-]")]]))
            check(err < 1e-15, "%s: world - relative = the mounted ring's centre (%.3g m)"
                  % (path, err))
        else:
            lab, sn = table(f, "observers/sensors")
            world = sn[:, [lab.index("sensors/rotor y [m]"), lab.index("sensors/rotor z [m]")]]
            ring_s = sn[:, [lab.index("sensors/ring y [m]"), lab.index("sensors/ring z [m]")]]
            err = np.max(np.abs(o.world - world))
            check(err < 1e-15, "%s: world orbit = the rotor displacement sensors (%.3g m)"
                  % (path, err))
            err = np.max(np.abs((o.ring - o.ring[0]) - ring_s))
            check(err < 1e-15, "%s: ring centre displacement = the ring sensors (%.3g m)"
                  % (path, err))

# 5. clear errors: exit 1, naming the file and the group / column
rc, so, se = run_process("plot.py", ring_a, "--what", "force", "--contact", "nope",
                 "-o", os.path.join(out, "x.png"))
check(rc == 1 and ring_a in se and "links/nope" in se,
      "missing contact: exit 1 naming file and group (rc %d: %s)" % (rc, se.strip()))
rc, so, se = run("plot.py", ring_a, "--what", "orbit", "--body", "disk", "--columns", "x,nope",
                 "-o", os.path.join(out, "x.png"))
check(rc == 1 and ring_a in se and "objects/disk" in se and "nope" in se,
      "missing column: exit 1 naming file, group and column (rc %d: %s)" % (rc, se.strip()))
rc, so, se = run("plot.py", rub_u, "--what", "orbit", "--node", "99",
                 "-o", os.path.join(out, "x.png"))
check(rc == 1 and rub_u in se and "--node 99" in se,
      "node out of range: exit 1 naming file and node (rc %d: %s)" % (rc, se.strip()))
rc, so, se = run("plot.py", modal, "--what", "rubstate", "-o", os.path.join(out, "x.png"))
check(rc == 1 and modal in se and "observers/rub_state" in se,
      "rubstate of a modal file: exit 1 naming file and group (rc %d: %s)" % (rc, se.strip()))
rc, so, se = run("plot.py", rub_u, "--what", "campbell", "-o", os.path.join(out, "x.png"))
check(rc == 1 and rub_u in se and "modal/campbell" in se,
      "campbell of a result file: exit 1 naming file and group (rc %d: %s)" % (rc, se.strip()))
# The disk-in-ring run's classification stops at row 900 (its planar spin angle turns back): the
# streamed observers/rub_state holds the revolutions before, and they plot.
rc, so, se = run("plot.py", ring_a, "--what", "rubstate", "-o", os.path.join(out, "x.png"))
check(rc == 0, "rubstate of the disk-in-ring run: the revolutions before its classification "
      "stopped (rc %d: %s)" % (rc, se.strip()))
rc, so, se = run("compare.py", ring_a, os.path.join(out, "missing.h5"), "--contact", "rub")
check(rc == 1 and "missing.h5" in se, "compare.py missing file: exit 1 (rc %d: %s)"
      % (rc, se.strip()))


# 6. compare.py's numbers against an independent computation
def independent_ring(path, t_split, relative):
    """disk_in_ring: deflection = |disk| (world) or clearance - g_N (relative)."""
    with h5py.File(path, "r") as f:
        lab, d = table(f, "links/rub")
        labd, disk = table(f, "objects/disk")
        model = f.attrs["rubsim model"]
        model = model.decode() if isinstance(model, bytes) else str(model)
    import re
    r1 = float(re.search(r"radius1:\s*([0-9.eE+-]+)", model).group(1))
    r2 = float(re.search(r"radius2:\s*([0-9.eE+-]+)", model).group(1))
    defl = ((r2 - r1) - d[:, lab.index("g_N [m]")] if relative else
            np.hypot(disk[:, labd.index("x [m]")], disk[:, labd.index("y [m]")]))
    return windows(d[:, 0], d[:, lab.index(LA_N)], defl, d[:, lab.index("active [-]")], t_split)


def windows(t, la, defl, active, t_split):
    out = {}
    for name, m in (("all", np.ones_like(t, dtype=bool)), ("before", t < t_split),
                    ("after", t >= t_split)):
        out[name] = {"peak_force_N": la[m].max(), "mean_force_N": la[m].mean(),
                     "peak_deflection_m": defl[m].max(),
                     "contact_fraction": np.count_nonzero(active[m] > 0.5) / m.sum(),
                     "rows": int(m.sum())}
    return out


def independent_rub(path, t_split):
    """rub scenario: deflection from the ring centre + observers/rotor_phase (mounted ring) or
    the rotor sensors (active bearing); the rub state from observers/rub_state."""
    with h5py.File(path, "r") as f:
        lab, d = table(f, "links/rub")
        _, ph = table(f, "observers/rotor_phase")
        if "observers/sensors" in f:
            ls, sn = table(f, "observers/sensors")
            world = sn[:, [ls.index("sensors/rotor y [m]"), ls.index("sensors/rotor z [m]")]]
        else:
            lr, rg = table(f, "objects/ring")
            world = ph[:, 1:3] + rg[:, [lr.index("q[0] [-]"), lr.index("q[1] [-]")]]
        lt, rs = table(f, "observers/rub_state")
    defl = np.hypot(world[:, 0], world[:, 1])
    res = windows(d[:, 0], d[:, lab.index(LA_N)], defl, d[:, lab.index("active [-]")], t_split)
    ts, te, st = rs[:, 0], rs[:, lt.index("t_end [s]")], rs[:, lt.index("state [-]")]
    first = np.flatnonzero(rs[:, lt.index("contact fraction [-]")] > 0)[0]
    for name, m in (("all", np.arange(len(ts)) >= first), ("before", te <= t_split),
                    ("after", ts >= t_split)):
        idx = np.flatnonzero(m)
        states = [STATES[int(s)] for s in st[idx]]
        counts = {s: states.count(s) for s in STATES}
        top = max(counts.values())
        dominant = [s for s in reversed(states) if counts[s] == top][0]
        last = idx[-1]
        res[name]["rub_state"] = {"revolutions": len(idx), "counts": counts,
                                  "dominant_state": dominant, "last_state": states[-1],
                                  "last_whirl_ratio": rs[last, lt.index("whirl ratio [-]")]}
        res[name]["last_peak_force_N"] = rs[last, lt.index("peak force la_N [N]")]
        res[name]["last_mean_force_N"] = rs[last, lt.index("mean force la_N [N]")]
        rows = (d[:, 0] >= ts[last]) & (d[:, 0] < te[last])
        res[name]["last_peak_deflection_m"] = defl[rows].max()
    return res


def check_numbers(res, key, ref, what):
    for w, vals in ref.items():
        for name, v in vals.items():
            got = res[key]["windows"][w][name]
            if name == "rub_state":
                for k2, v2 in v.items():
                    g2 = got[k2]
                    ok = close(g2, v2) if isinstance(v2, float) else g2 == v2
                    check(ok, "%s %s %s rub state %s = %r (independent %r)"
                          % (what, key, w, k2, g2, v2))
                continue
            check(close(got, v), "%s %s %s %s = %r (independent %r)" % (what, key, w, name, got, v))


def check_reductions(res, ra, rb, names, what):
    for w in ("all", "before", "after"):
        for name in names:
            if ra[w][name] == 0:
                check(res["reduction_percent"][w][name] is None,
                      "%s reduction %s %s is n/a for A = 0" % (what, w, name))
                continue
            expect = 100.0 * (ra[w][name] - rb[w][name]) / ra[w][name]
            got = res["reduction_percent"][w][name]
            check(got is not None and abs(got - expect) <= 1e-9 * max(1.0, abs(expect)),
                  "%s reduction %s %s = %r %% (independent %r)" % (what, w, name, got, expect))


# 6a. disk in ring, an explicit split; world (default) and --relative deflection
t_split = 0.3
for relative in (False, True):
    extra = ["--relative"] if relative else []
    rc, so, se = run("compare.py", ring_a, ring_b, "--contact", "rub", "--t-split", t_split,
                     "--json", *extra)
    what = "ring%s" % (" --relative" if relative else "")
    if check(rc == 0, "compare.py %s --json exits 0 (%s)" % (what, se.strip())):
        res = json.loads(so)
        check(res["t_split_s"] == t_split and res["split_from"] == "--t-split",
              "%s: split from --t-split" % what)
        ra, rb = independent_ring(ring_a, t_split, relative), independent_ring(ring_b, t_split,
                                                                               relative)
        check_numbers(res, "A", ra, what)
        check_numbers(res, "B", rb, what)
        check(close(res["A"]["clearance_m"], 0.01), "%s: clearance from the scenario" % what)
        check_reductions(res, ra, rb, ("peak_force_N", "mean_force_N", "peak_deflection_m",
                                       "contact_fraction"), what)
rc, so, se = run("compare.py", ring_a, ring_b, "--contact", "rub", "--t-split", t_split)
check(rc == 0 and "peak force" in so and "reduction B vs A" in so and "%.4g N"
      % independent_ring(ring_a, t_split, False)["all"]["peak_force_N"] in so,
      "compare.py prints the table with the peak force of A")

# 6b. rub scenarios: the split at the controller's activation, found in the controlled file
with h5py.File(rub_c, "r") as f:
    lab, cd = table(f, "controllers/cascade")
    t_on = float(cd[np.flatnonzero(cd[:, lab.index("active [-]")] > 0.5)[0], 0])
rc, so, se = run("compare.py", rub_u, rub_c, "--json")
if check(rc == 0, "compare.py rub --json exits 0 (%s)" % se.strip()):
    res = json.loads(so)
    check(res["t_split_s"] == t_on and "cascade" in res["split_from"],
          "split at the cascade's activation %r s (got %r, %s)"
          % (t_on, res["t_split_s"], res["split_from"]))
    check(res["B"]["controller_on_s"] == t_on and res["A"]["controller_on_s"] is None,
          "controller on-time in B only")
    ru, rcn = independent_rub(rub_u, t_on), independent_rub(rub_c, t_on)
    check_numbers(res, "A", ru, "rub")
    check_numbers(res, "B", rcn, "rub")
    check(close(res["A"]["clearance_m"], 3e-4), "rub clearance 0.3 mm from the file")
    check_reductions(res, ru, rcn, ("peak_force_N", "mean_force_N", "peak_deflection_m",
                                    "contact_fraction", "last_peak_force_N",
                                    "last_mean_force_N", "last_peak_deflection_m"), "rub")
    check(res["A"]["windows"]["after"]["rub_state"]["last_state"] == "backward whirl",
          "uncontrolled ends in backward whirl (the physics of this case)")
# the Markdown table (docs/validation/numbers.md): the window after the split, the same numbers
md = os.path.join(out, "rub_compare.md")
rc, so, se = run("compare.py", rub_u, rub_c, "--markdown", md)
if check(rc == 0 and os.path.isfile(md), "compare.py --markdown exits 0 (%s)" % se.strip()):
    with open(md) as fh:
        text = fh.read()
    ru, rcn = independent_rub(rub_u, t_on), independent_rub(rub_c, t_on)
    row = "| peak force | %.4g N | %.4g N | %.1f %% |" % (
        ru["after"]["peak_force_N"], rcn["after"]["peak_force_N"],
        100.0 * (ru["after"]["peak_force_N"] - rcn["after"]["peak_force_N"])
        / ru["after"]["peak_force_N"])
    check(row in text and ("split at %.4g s" % t_on) in text,
          "Markdown table has the after-window peak forces and the split: %s" % row)
# one file and --t-load: a single column, the split from the option
rc, so, se = run("compare.py", rub_u, "--t-load", "1.0", "--json")
if check(rc == 0, "compare.py one file --t-load exits 0 (%s)" % se.strip()):
    res = json.loads(so)
    check(res["t_split_s"] == 1.0 and "--t-load" in res["split_from"] and "B" not in res,
          "one file: split from --t-load, no B")
    check_numbers(res, "A", independent_rub(rub_u, 1.0), "rub --t-load")
rc, so, se = run_process("compare.py", rub_u, rub_c)
check(rc == 0 and "dominant state" in so and "backward whirl" in so and "last rev. state" in so,
      "compare.py prints the rub states (%s)" % se.strip())
print(so)

sys.exit(h.finish())
