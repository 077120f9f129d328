#!/usr/bin/python3
"""`rubsim animate` files read back and rendered by ParaView (CTest scripts_animate_paraview).

    /usr/bin/python3 test_animate_paraview.py RUBSIM RUB_U.h5 HAMMER_C.h5 OUT

ParaView's own XDMF reader (Debian paraview, python3-paraview; tests/scripts/pv_dump.py run by
pvpython under xvfb-run) reads the animation of the short 12 mm rig runs (Craig-Bampton rotor on
its mounted ring; full FE rotor on the active auxiliary bearing). Checks:
  - ParaView finds one time step per result row;
  - the full rotor's nodes as ParaView reads them are (S q[5i], S q[5i+1], z) of the result's row;
  - the reduced rotor's node at the contact is S x (observers/rotor_phase + the ring's q[0], q[1]);
  - the contact's la_N as ParaView reads it is the result's la_N at the row;
  - one frame rendered offscreen is a PNG of 400 x 300 pixels of which more than 0.5 % differ from
    the background.
Without pvpython or xvfb-run (scripts/setup installs them when it can) the test prints SKIPPED
and exits 77 (CTest: skipped); every other failure exits 1.
"""
import os
import re
import shutil
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import check_helpers as h  # noqa: E402
from check_helpers import check  # noqa: E402

h.require_modules()

import h5py  # noqa: E402
import numpy as np  # noqa: E402

if len(sys.argv) != 5:
    print(__doc__, file=sys.stderr)
    sys.exit(2)
rubsim, rub_u, hammer_c, out = sys.argv[1:]
os.makedirs(out, exist_ok=True)
missing = [p for p, pkg in (("pvpython", "python3-paraview"), ("xvfb-run", "xvfb"))
           if shutil.which(p) is None]
if missing:
    print("SKIPPED: %s not installed (Debian packages paraview, python3-paraview, xvfb; "
          "scripts/setup installs them when it can)" % ", ".join(missing))
    sys.exit(77)
PV_DUMP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pv_dump.py")


def series(path, group):
    with h5py.File(path, "r") as f:
        d = f[group]["data"]
        return np.asarray(d[()], dtype=float), [x.decode() if isinstance(x, bytes) else x
                                                 for x in d.attrs["Column Label"]]


def paraview_read(result, name, steps, extra=()):
    xdmf = os.path.abspath(os.path.join(out, name + ".xdmf"))
    code, so, se = h.run([rubsim, "animate", result, "-o", xdmf, "-q"] + list(extra))
    check(code == 0, "%s: rubsim animate exits 0 (%s)" % (name, se.strip()))
    npz, png = os.path.join(out, name + ".npz"), os.path.join(out, name + ".png")
    argv = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", "pvpython", PV_DUMP, xdmf, npz, png,
            ",".join(str(s) for s in steps)]
    code, so, se = h.run(argv)
    # Killed by a signal while creating its window (Xvfb's GLX not ready under load): up to three
    # more tries, each counted in the output; a read or render error (exit 1) is not retried.
    for attempt in range(2, 5):
        if code in (0, 1):
            break
        print("note: pvpython exited %d (%s); try %d of 4"
              % (code, se.strip().splitlines()[-1:], attempt))
        time.sleep(2.0)
        code, so, se = h.run(argv)
    if not check(code == 0 and os.path.isfile(npz), "%s: pvpython reads and renders it (%s)"
                 % (name, so.strip().splitlines()[-1] if code == 0 else (so + se).strip()[-600:])):
        return None, None, None
    z = np.load(npz)
    blocks = {}
    for key in z.files:
        if key == "times":
            continue
        step, block, array = key.split("/", 1)[0], key.split("/", 1)[1].rsplit("/", 1)[0], key.rsplit("/", 1)[1]
        blocks.setdefault(int(step), {}).setdefault(re.sub(r"\[\d+\]$", "", block), {})[array] = z[key]
    return z["times"], blocks, png


def check_image(png, name):
    from PIL import Image
    with Image.open(png) as im:
        a = np.asarray(im.convert("RGB"), dtype=int)
    background = a[0, 0]
    frac = float(np.mean(np.any(a != background, axis=2)))
    check(a.shape[:2] == (300, 400) and frac > 0.005,
          "%s: the rendered frame is 400 x 300 with %.2f %% of its pixels drawn" % (name, 100 * frac))


# Full FE rotor on the active auxiliary bearing.
rot, labels = series(hammer_c, "objects/rotor")
nq = sum(1 for x in labels if re.match(r"node\d+ (u_x|u_y|beta_x|beta_y|theta_z) \[", x))
times, blocks, png = paraview_read(hammer_c, "hammer_c", (0, 20, 40))
if times is not None:
    check(len(times) == len(rot) and np.allclose(times, rot[:, 0], rtol=0, atol=1e-12),
          "hammer_c: ParaView finds %d time steps, the result's rows (%d)" % (len(times), len(rot)))
    worst = 0.0
    for step in (0, 20, 40):
        p = blocks[step]["rotor"]["points"]
        q = rot[step, 1:1 + nq]
        worst = max(worst, float(np.max(np.abs(p[:, 0] - 100.0 * q[0::5]))),
                    float(np.max(np.abs(p[:, 1] - 100.0 * q[1::5]))))
    check(worst < 1e-15, "hammer_c: ParaView's rotor points are 100 x the result's u_x, u_y "
          "columns (worst %.2g m)" % worst)
    check_image(png, "hammer_c")

# Craig-Bampton rotor on its mounted ring, from the load on.
ph, _ = series(rub_u, "observers/rotor_phase")
ringq, _ = series(rub_u, "objects/ring")
lk, lk_labels = series(rub_u, "links/rub")
i_la = [i for i, x in enumerate(lk_labels) if x.startswith("la_N")][0]
rows = np.flatnonzero(ph[:, 0] >= 1.2)
times, blocks, png = paraview_read(rub_u, "rub_u", (0, 100), ["--t-range", "1.2,1.45"])
if times is not None:
    worst_node, worst_la = 0.0, 0.0
    for step in (0, 100):
        k = rows[step]
        p = blocks[step]["rotor"]["points"]
        centre = ph[k, 1:3] + ringq[k, 1:3]
        worst_node = max(worst_node, float(np.min(np.max(np.abs(p[:, :2] / 100.0 - centre), axis=1))))
        worst_la = max(worst_la, abs(float(blocks[step]["rub contact"]["la_N [N]"][0]) - lk[k, i_la]))
    check(len(times) == len(rows), "rub_u: %d time steps in 1.2..1.45 s (%d rows)" % (len(times), len(rows)))
    check(worst_node < 1e-12, "rub_u: ParaView's node at the contact is 100 x the rotor centre "
          "(observers/rotor_phase + ring) (worst %.2g m)" % worst_node)
    check(worst_la < 1e-9, "rub_u: ParaView's la_N is the result's (worst %.2g N)" % worst_la)
    check_image(png, "rub_u")

sys.exit(h.finish())
